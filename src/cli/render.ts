import { parseArgs } from 'node:util';
import { TONEMAPS, type Tonemap } from '../engine/present/tonemap';
import { SCENES } from '../scenes/index';
import { ensureBuilt } from './ensure-build';
import { imageToPng, openHarness, writePng } from './harness-driver';

// npm run render -- --scene <name> --out <file.png> --size 1280x720 [camera and look options]
// Renders a named scene in headless Chromium (WebGPU on SwiftShader) and writes a PNG.

const USAGE = `usage: npm run render -- --scene <name> --out <file.png> [--size WxH]
  [--tonemap ${TONEMAPS.join('|')}] [--exposure N] [--look robot | --look '{"edl":{"enabled":true}}']
  [--lat DEG --lng DEG --range M --heading DEG --tilt DEG] [--param key=value ...]
scenes: ${Object.keys(SCENES).join(', ')}`;

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: {
      scene: { type: 'string', default: 'globe' },
      out: { type: 'string' },
      size: { type: 'string', default: '1280x720' },
      tonemap: { type: 'string' },
      exposure: { type: 'string' },
      look: { type: 'string' },
      lat: { type: 'string' }, lng: { type: 'string' }, range: { type: 'string' },
      heading: { type: 'string' }, tilt: { type: 'string' },
      param: { type: 'string', multiple: true },
      help: { type: 'boolean' },
    },
  });
  if (values.help || !values.out) {
    console.log(USAGE);
    process.exit(values.help ? 0 : 2);
  }
  const size = /^(\d+)x(\d+)$/.exec(values.size!);
  if (!size) throw new Error(`--size must look like 1280x720, got '${values.size}'`);
  if (!SCENES[values.scene!]) throw new Error(`unknown scene '${values.scene}'\n${USAGE}`);
  if (values.tonemap && !TONEMAPS.includes(values.tonemap as Tonemap)) throw new Error(`unknown tonemap '${values.tonemap}'`);
  const params: Record<string, string> = {};
  for (const k of ['lat', 'lng', 'range', 'heading', 'tilt'] as const) if (values[k] !== undefined) params[k] = values[k]!;
  for (const kv of values.param ?? []) {
    const i = kv.indexOf('=');
    if (i <= 0) throw new Error(`--param wants key=value, got '${kv}'`);
    params[kv.slice(0, i)] = kv.slice(i + 1);
  }
  const dist = ensureBuilt();
  const session = await openHarness({ dist });
  try {
    const t0 = performance.now();
    const img = await session.call('render', {
      scene: values.scene!, params, width: Number(size[1]), height: Number(size[2]),
      ...(values.tonemap ? { tonemap: values.tonemap as Tonemap } : {}),
      ...(values.exposure ? { exposure: Number(values.exposure) } : {}),
      ...(values.look ? { look: values.look === 'robot' ? 'robot' as const : JSON.parse(values.look) } : {}),
    });
    writePng(values.out, imageToPng(img));
    for (const e of img.errors) console.error(`[worldframe] ${e}`);
    console.log(`wrote ${values.out} (${img.width}×${img.height}, scene ${values.scene}, ${((performance.now() - t0) / 1000).toFixed(1)} s)`);
  } finally {
    await session.close();
  }
}

main().catch((err) => {
  console.error(`render failed: ${err instanceof Error ? err.message : err}`);
  process.exit(1);
});
