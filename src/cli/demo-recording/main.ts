// `npm run build:demo-recording [-- --input F.osm.pbf] [--out DIR] [--duration S] [--seed N]`
// Writes the demo recording: a rover driving ~40 s through central Helsinki, as MCAP in ROS 2
// (CDR) and Foxglove (protobuf) encodings, with its URDF package.

import { fileURLToPath } from 'node:url';
import { dirname, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { DEFAULT_DURATION_S, DEFAULT_SEED, generateRecording } from './generate.js';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../../..');
const DEFAULT_INPUT = resolve(repo, 'assets/osm/helsinki.osm.pbf');
const DEFAULT_OUT = resolve(repo, 'assets/generated/demo-recording');

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: {
      input: { type: 'string', default: DEFAULT_INPUT },
      out: { type: 'string', default: DEFAULT_OUT },
      duration: { type: 'string', default: String(DEFAULT_DURATION_S) },
      seed: { type: 'string', default: String(DEFAULT_SEED) },
    },
  });
  const durationS = Number(values.duration), seed = Number(values.seed);
  if (!(durationS >= 1 && durationS <= 600)) throw new Error(`--duration must be 1..600 seconds, got "${values.duration}"`);
  if (!Number.isInteger(seed) || seed < 0) throw new Error(`--seed must be a non-negative integer, got "${values.seed}"`);

  const r = await generateRecording({ input: values.input!, outDir: values.out!, durationS, seed });
  const c = r.content, m = r.millis;
  const points = c.lidar.reduce((n, s) => n + s.value.count, 0), rays = c.lidar.reduce((n, s) => n + s.value.rays, 0);
  console.log(`Helsinki demo drive -> ${values.out}`);
  console.log(`  route ${c.motion.driveLength.toFixed(1)} m over ${c.route.points.length} OSM nodes (${[...new Set(c.route.names)].join(', ')}), at rest after ${c.motion.driveTime.toFixed(2)} s`);
  console.log(`  lidar ${c.lidar.length} sweeps, ${points} points of ${rays} rays (${((100 * points) / rays).toFixed(1)} % hit); ${c.depth.length} depth frames; map ${c.occupancy.width} x ${c.occupancy.height} cells`);
  for (const f of r.files) console.log(`  ${f.path}: ${(f.bytes / 1e6).toFixed(2)} MB${f.messages ? `, ${f.messages} messages` : ''}`);
  console.log(`  ${(m.total / 1000).toFixed(1)} s (OSM ${(m.world / 1000).toFixed(1)}, simulation ${(m.simulate / 1000).toFixed(1)}, CDR file ${(m.cdr / 1000).toFixed(1)}, protobuf file ${(m.protobuf / 1000).toFixed(1)})`);
}

main().catch((e: unknown) => {
  console.error(e instanceof Error ? e.message : e);
  process.exit(1);
});
