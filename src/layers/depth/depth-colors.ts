// Colour by depth, up to the colormap: the depth range and each point's place in it (0–1).
// Which colormap turns that into a colour is the point-cloud layer's business.

/** How the colour range is chosen: from the data (finite min/max) or stated. */
export type DepthRangeSetting = { mode: 'auto' } | { mode: 'fixed'; min: number; max: number };

/** Depths in metres mapped to 0 (min) … 1 (max). */
export interface DepthRange {
  min: number;
  max: number;
}

/**
 * The range for `depths` — every `stride`-th value from `offset`, so packed x, y, z positions
 * are read with offset 2, stride 3. Auto takes the finite min/max and is undefined when no
 * value is finite; fixed is returned as stated (min and max swapped if given the wrong way).
 */
export function depthRange(depths: ArrayLike<number>, setting: DepthRangeSetting, offset = 0, stride = 1): DepthRange | undefined {
  if (setting.mode === 'fixed') {
    const { min, max } = setting;
    if (!Number.isFinite(min) || !Number.isFinite(max)) return undefined;
    return min <= max ? { min, max } : { min: max, max: min };
  }
  let min = Infinity;
  let max = -Infinity;
  for (let i = offset; i < depths.length; i += stride) {
    const z = depths[i];
    if (!Number.isFinite(z)) continue;
    if (z < min) min = z;
    if (z > max) max = z;
  }
  return min <= max ? { min, max } : undefined;
}

/** Where `depth` falls in `range`, clamped to 0–1; 0 for a range of one value; NaN stays NaN. */
export function normalizeDepth(depth: number, range: DepthRange): number {
  const span = range.max - range.min;
  if (!(span > 0)) return Number.isNaN(depth) ? NaN : 0;
  const t = (depth - range.min) / span;
  return t < 0 ? 0 : t > 1 ? 1 : t;
}

/** `normalizeDepth` of every `stride`-th value from `offset` (one value per point). */
export function normalizedDepths(depths: ArrayLike<number>, range: DepthRange, offset = 0, stride = 1): Float32Array {
  const out = new Float32Array(Math.max(0, Math.ceil((depths.length - offset) / stride)));
  for (let i = 0; i < out.length; i++) out[i] = normalizeDepth(depths[offset + i * stride], range);
  return out;
}
