// Small PNG helpers for screenshot assertions.

import { PNG } from 'pngjs';

/**
 * Fraction of pixels whose colour differs from the first pixel's by more than
 * `tolerance` in any channel (0 = a uniformly blank image).
 */
export function fractionDifferentFromFirstPixel(png: Buffer | PNG, tolerance = 2): number {
  const img = Buffer.isBuffer(png) ? PNG.sync.read(png) : png;
  const { data, width, height } = img;
  const n = width * height;
  if (n === 0) return 0;
  const r0 = data[0], g0 = data[1], b0 = data[2], a0 = data[3];
  let differing = 0;
  for (let i = 0; i < n * 4; i += 4) {
    if (
      Math.abs(data[i] - r0) > tolerance ||
      Math.abs(data[i + 1] - g0) > tolerance ||
      Math.abs(data[i + 2] - b0) > tolerance ||
      Math.abs(data[i + 3] - a0) > tolerance
    ) {
      differing++;
    }
  }
  return differing / n;
}
