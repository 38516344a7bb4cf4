// Placing robot content on the globe: the robotics fixed frame (e.g. "map")
// is anchored to ECEF by one rigid matrix ecef_from_fixed (from a GNSS fix or
// a user-set origin, typically an ENU frame from core/enu.ts), and every TF
// frame reaches ECEF through it:
//
//   ecef_from_frame(t) = ecef_from_fixed · fixed_from_frame(t)
//
// Composed in f64: ECEF translations are ~6.4e6 m, where f32 keeps only
// ~0.5 m, so nothing here may round to f32 — the renderer subtracts its
// camera-relative origin afterwards, still in f64 (core/mat4.ts).

import { multiply, type Mat4 } from '../mat4.js';
import type { TfBuffer, TfLookupFailure, TfLookupOptions, TfLookupTime } from './buffer.js';
import { createTransform, transformToMat4 } from './transform.js';

export type TfMatrixResult = { readonly ok: true; readonly matrix: Mat4 } | TfLookupFailure;

export interface EcefFromFrameOptions extends TfLookupOptions {
  /** Where to write the matrix (reused per frame to avoid allocation). */
  out?: Mat4;
}

const fixedFromFrame = createTransform();
const fixedFromFrameM = new Float64Array(16);

/**
 * ECEF_from_frame as a column-major f64 matrix, or why TF could not place the
 * frame. `ecefFromFixed` is column-major (core/mat4.ts layout).
 */
export function ecefFromFrame(
  buffer: TfBuffer,
  fixedFrame: string,
  frame: string,
  time: TfLookupTime,
  ecefFromFixed: ArrayLike<number>,
  options?: EcefFromFrameOptions,
): TfMatrixResult {
  const code = buffer.lookupInto(fixedFromFrame, fixedFrame, frame, time, options);
  if (code !== 'ok') return buffer.lastFailure();
  const out = options?.out ?? new Float64Array(16);
  transformToMat4(fixedFromFrameM, fixedFromFrame);
  multiply(out, ecefFromFixed, fixedFromFrameM);
  return { ok: true, matrix: out };
}
