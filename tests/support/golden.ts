import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';

// Golden-image comparison: pixelmatch with a per-pixel colour threshold plus a budget of
// differing pixels (SwiftShader builds differ in the last bit of edges). A failure writes the
// actual, expected and diff images under test-results/render/. A missing golden fails too:
// set UPDATE_GOLDENS=1 to write it, then look at it before committing it.

export const GOLDEN_DIR = path.resolve(import.meta.dirname, '../render/goldens');
export const RESULTS_DIR = path.resolve(import.meta.dirname, '../../test-results/render');

export interface GoldenResult {
  ok: boolean;
  differing: number;
  fraction: number;
  message: string;
}

export function compareWithGolden(name: string, actual: PNG, opts: { threshold?: number; maxFraction?: number } = {}): GoldenResult {
  const goldenPath = path.join(GOLDEN_DIR, `${name}.png`);
  const write = (suffix: string, png: PNG) => {
    mkdirSync(RESULTS_DIR, { recursive: true });
    const file = path.join(RESULTS_DIR, `${name}.${suffix}.png`);
    writeFileSync(file, PNG.sync.write(png));
    return file;
  };
  if (!existsSync(goldenPath) || process.env.UPDATE_GOLDENS === '1') {
    if (process.env.UPDATE_GOLDENS === '1') {
      mkdirSync(GOLDEN_DIR, { recursive: true });
      writeFileSync(goldenPath, PNG.sync.write(actual));
      return { ok: true, differing: 0, fraction: 0, message: `wrote golden ${goldenPath} (look at it before committing)` };
    }
    const file = write('actual', actual);
    return { ok: false, differing: -1, fraction: 1, message: `no golden ${goldenPath}; actual written to ${file}` };
  }
  const expected = PNG.sync.read(readFileSync(goldenPath));
  if (expected.width !== actual.width || expected.height !== actual.height) {
    const file = write('actual', actual);
    return { ok: false, differing: -1, fraction: 1, message: `size ${actual.width}×${actual.height} ≠ golden ${expected.width}×${expected.height}; actual: ${file}` };
  }
  const diff = new PNG({ width: actual.width, height: actual.height });
  const differing = pixelmatch(actual.data, expected.data, diff.data, actual.width, actual.height, { threshold: opts.threshold ?? 0.1 });
  const fraction = differing / (actual.width * actual.height);
  const ok = fraction <= (opts.maxFraction ?? 0.002);
  if (!ok) {
    const files = [write('actual', actual), write('expected', expected), write('diff', diff)];
    return { ok, differing, fraction, message: `${differing} pixels (${(fraction * 100).toFixed(3)}%) differ from ${name}.png; see ${files.join(', ')}` };
  }
  return { ok, differing, fraction, message: `${differing} pixels differ` };
}
