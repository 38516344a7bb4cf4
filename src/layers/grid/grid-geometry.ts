// A square ground grid in a local frame (x east, y north, z up), as coloured line segments.

export interface GridOptions {
  /** Half the side length, metres. */
  halfSize: number;
  /** Distance between minor lines, metres. */
  spacing: number;
  /** Every n-th line is a major line. */
  majorEvery: number;
  minorColor: readonly [number, number, number];
  majorColor: readonly [number, number, number];
}

export interface LineSet {
  /** xyz per vertex; every two vertices form one segment. */
  positions: Float32Array;
  /** Linear rgb per vertex. */
  colors: Float32Array;
}

export const DEFAULT_GRID: GridOptions = {
  halfSize: 50,
  spacing: 1,
  majorEvery: 10,
  minorColor: [0.16, 0.17, 0.19],
  majorColor: [0.42, 0.44, 0.48],
};

/**
 * Each grid line is cut into one segment per cell: a long line that passes under the eye has
 * an end behind the camera, and such lines were seen to vanish whole (SwiftShader's clipper);
 * short segments clip cleanly everywhere.
 */
export function gridLines(opts: Partial<GridOptions> = {}): LineSet {
  const o = { ...DEFAULT_GRID, ...opts };
  if (!(o.spacing > 0) || !(o.halfSize > 0)) throw new Error('grid: spacing and halfSize must be positive');
  const n = Math.floor(o.halfSize / o.spacing);
  const lines = 2 * (2 * n + 1) * 2 * n;
  if (lines * 2 > 4_000_000) throw new Error(`grid: ${lines} segments is too many (raise spacing)`);
  const positions = new Float32Array(lines * 6);
  const colors = new Float32Array(lines * 6);
  let k = 0;
  const seg = (x0: number, y0: number, x1: number, y1: number, c: readonly number[]) => {
    positions.set([x0, y0, 0, x1, y1, 0], k * 6);
    colors.set([c[0], c[1], c[2], c[0], c[1], c[2]], k * 6);
    k++;
  };
  for (let i = -n; i <= n; i++) {
    const c = i % o.majorEvery === 0 ? o.majorColor : o.minorColor;
    for (let j = -n; j < n; j++) {
      seg(i * o.spacing, j * o.spacing, i * o.spacing, (j + 1) * o.spacing, c);
      seg(j * o.spacing, i * o.spacing, (j + 1) * o.spacing, i * o.spacing, c);
    }
  }
  return { positions, colors };
}
