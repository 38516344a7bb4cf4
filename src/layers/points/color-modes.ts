import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import * as std from 'typegpu/std';
import { findField, type PointCloud } from '../../core/messages/point-cloud.js';
import type { LaserScan } from '../../core/messages/laser-scan.js';
import { resolveColorSource } from './cloud-layout.js';
import type { ColormapName } from './colormaps.js';

// Per-layer look of a point cloud: how points are coloured, how big they are and their shape.
//
// Colour by axis uses the point's coordinate in the FIXED frame, not in the sensor frame and
// not camera-relative: a lidar spinning on a moving robot then keeps its height colours, and
// they do not change when the view recentres. The GPU computes it from the point as stored
// (cloud point coordinates) with one row of fixed_from_points, see axisValueRow.

export type PointColorMode = 'field' | 'axis' | 'solid' | 'rgb';
export type PointAxis = 'x' | 'y' | 'z';

export interface PointColorSettings {
  /** field: colormap over a scalar field; axis: over a fixed-frame coordinate; rgb: the points' own colour. */
  mode: PointColorMode;
  field?: string;
  axis?: PointAxis;
  colormap: ColormapName;
  /** Colormap domain: the data's finite min/max ('auto') or a fixed [min, max]. */
  range: 'auto' | [number, number];
  /** Linear rgba 0..1, for mode 'solid'. */
  solid: [number, number, number, number];
  pointSize: number;
  /** px: constant screen size; m: world size, shrinking with distance. */
  sizeUnit: 'px' | 'm';
  shape: 'square' | 'round';
}

export const DEFAULT_POINT_SETTINGS: Readonly<PointColorSettings> = Object.freeze<PointColorSettings>({
  mode: 'axis',
  axis: 'z',
  colormap: 'turbo',
  range: 'auto',
  solid: [1, 1, 1, 1],
  pointSize: 2,
  sizeUnit: 'px',
  shape: 'round',
});

/** The scalar field used by default when a cloud has it. */
export const DEFAULT_SCALAR_FIELD = 'intensity';

function hasRgb(cloud: PointCloud): boolean {
  try {
    return resolveColorSource(cloud, 'rgb') !== undefined;
  } catch {
    return false; // an unusable packed field: colour it another way, the decoder will say why
  }
}

/**
 * Defaults for a new layer from its first message: the points' own colour when they carry
 * one, else the intensity, else height (fixed-frame z).
 */
export function chooseDefaultColor(source: PointCloud | LaserScan): PointColorSettings {
  const base: PointColorSettings = { ...DEFAULT_POINT_SETTINGS, solid: [...DEFAULT_POINT_SETTINGS.solid] };
  if (source.kind === 'laser-scan') {
    const n = source.ranges.length;
    return n > 0 && source.intensities.length === n ? { ...base, mode: 'field', field: DEFAULT_SCALAR_FIELD, axis: undefined } : base;
  }
  if (hasRgb(source)) return { ...base, mode: 'rgb', axis: undefined };
  if (findField(source.fields, DEFAULT_SCALAR_FIELD)) return { ...base, mode: 'field', field: DEFAULT_SCALAR_FIELD, axis: undefined };
  return base;
}

/** The `colorField` the layout/decoder need for these settings (undefined: no per-point colour). */
export function colorFieldFor(settings: PointColorSettings): string | undefined {
  if (settings.mode === 'field') return settings.field;
  if (settings.mode === 'rgb') return 'rgb';
  return undefined;
}

const AXIS_ROW: Record<PointAxis, number> = { x: 0, y: 1, z: 2 };

/**
 * Row `axis` of fixed_from_points (column-major 4×4, core/mat4 layout), where
 * fixed_from_points = fixed_from_frame (TF at the cloud's stamp) · frameFromPoints(cloud.pose).
 * The axis value of a stored point p is dot(row.xyz, p) + row.w — what axisValueGpu computes.
 * Compose it in f64 and upload as f32: fixed-frame coordinates are local (metres from the
 * map origin), so f32 holds them.
 */
export function axisValueRow(fixedFromPoints: ArrayLike<number>, axis: PointAxis): [number, number, number, number] {
  const r = AXIS_ROW[axis];
  const m = fixedFromPoints;
  return [m[r], m[4 + r], m[8 + r], m[12 + r]];
}

/** The axis value of every point in a decoded xyz array (CPU path's colouring). */
export function axisValues(positions: Float32Array, row: ArrayLike<number>): Float32Array<ArrayBuffer> {
  const n = positions.length / 3;
  const out = new Float32Array(n);
  for (let i = 0; i < n; i++) {
    out[i] = row[0] * positions[i * 3] + row[1] * positions[i * 3 + 1] + row[2] * positions[i * 3 + 2] + row[3];
  }
  return out;
}

/** The shader's axis value: row · (p, 1). */
export const axisValueGpu = tgpu.fn([d.vec4f, d.vec3f], d.f32)((row, p) => {
  'use gpu';
  return std.dot(row.xyz, p) + row.w;
});

/**
 * Colormap coordinate as t = (v - offset) · scale. A zero-width or missing range gives
 * scale 0, so every point takes the map's first colour instead of dividing by zero.
 */
export function colormapScale(
  range: 'auto' | [number, number], auto: { min: number; max: number } | undefined,
): { offset: number; scale: number } {
  const [min, max] = range === 'auto' ? (auto ? [auto.min, auto.max] : [0, 0]) : range;
  const span = max - min;
  return { offset: min, scale: span > 0 && Number.isFinite(span) ? 1 / span : 0 };
}
