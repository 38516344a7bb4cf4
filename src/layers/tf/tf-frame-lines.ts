// TF frames as lines in the fixed frame: an axis triad per frame (x red, y green, z blue) and a
// line from each frame to its parent. Pure: the TF buffer at a time in, segments out; the
// line layer draws them in the fixed frame, which is anchored to ECEF as a whole, so the f32
// vertices stay small numbers near the fixed frame's origin.

import type { TfBuffer, TfLookupTime } from '../../core/tf/buffer.js';
import { createTransform, quatRotateVec3 } from '../../core/tf/transform.js';
import type { LineSet } from '../grid/grid-geometry.js';

export interface TfFrameLinesOptions {
  /** Axis length, metres. */
  axisLength: number;
  /** Draw the frame → parent links. */
  links: boolean;
  /** Interpolate between TF samples instead of zero-order hold. */
  interpolate: boolean;
}

export const DEFAULT_TF_FRAME_LINES: TfFrameLinesOptions = { axisLength: 0.5, links: true, interpolate: false };

const AXIS_COLORS = [[0.9, 0.12, 0.1], [0.15, 0.8, 0.2], [0.15, 0.35, 0.95]] as const;
const LINK_COLOR = [0.95, 0.8, 0.25] as const;

export interface TfFramePlacement { frame: string; position: [number, number, number] }

export interface TfFrameLinesResult {
  lines: LineSet;
  /** Where each placed frame's origin is, in the fixed frame (labels, picking, tests). */
  placed: TfFramePlacement[];
  /** Frames TF could not place at this time, with the reason. */
  unplaced: { frame: string; reason: string }[];
}

export function tfFrameLines(tf: TfBuffer, fixedFrame: string, t: TfLookupTime, options: Partial<TfFrameLinesOptions> = {}): TfFrameLinesResult {
  const o = { ...DEFAULT_TF_FRAME_LINES, ...options };
  const frames = tf.frames();
  const tr = createTransform();
  const origin = new Map<string, [number, number, number]>();
  const placed: TfFramePlacement[] = [];
  const unplaced: { frame: string; reason: string }[] = [];
  const axes: number[] = [], colors: number[] = [];
  const axis = new Float64Array(3), unit = new Float64Array(3);
  const seg = (a: ArrayLike<number>, b: ArrayLike<number>, c: readonly number[]) => {
    axes.push(a[0], a[1], a[2], b[0], b[1], b[2]);
    colors.push(c[0], c[1], c[2], c[0], c[1], c[2]);
  };
  for (const f of frames) {
    const code = tf.lookupInto(tr, fixedFrame, f.name, t, { interpolate: o.interpolate });
    if (code !== 'ok') { unplaced.push({ frame: f.name, reason: tf.lastFailure().message }); continue; }
    const p: [number, number, number] = [tr.translation[0], tr.translation[1], tr.translation[2]];
    origin.set(f.name, p);
    placed.push({ frame: f.name, position: p });
    for (let i = 0; i < 3; i++) {
      unit.fill(0);
      unit[i] = o.axisLength;
      quatRotateVec3(axis, tr.rotation, unit);
      seg(p, [p[0] + axis[0], p[1] + axis[1], p[2] + axis[2]], AXIS_COLORS[i]);
    }
  }
  if (o.links) {
    for (const f of frames) {
      const a = origin.get(f.name), b = f.parent ? origin.get(f.parent) : undefined;
      if (a && b && (a[0] !== b[0] || a[1] !== b[1] || a[2] !== b[2])) seg(a, b, LINK_COLOR);
    }
  }
  return { lines: { positions: new Float32Array(axes), colors: new Float32Array(colors) }, placed, unplaced };
}
