import type { CameraMatrices } from '../../core/camera';
import { relativeToCentre } from '../../core/mat4';
import type { SceneTarget } from './scene-target';

/** What every hook sees of the frame being drawn. */
export interface FrameInfo {
  readonly index: number;
  /** Milliseconds since the renderer was created. */
  readonly timeMs: number;
  readonly camera: CameraMatrices;
  readonly target: SceneTarget;
  /** Clip-from-local for a drawable stored relative to `centre`, folded in f64, written as f32. */
  clipFromCentre(centre: ArrayLike<number>, out: Float32Array, outOffset?: number): Float32Array;
  /** Clip-from-local for a drawable placed by an ECEF-from-local matrix (f64). */
  clipFromLocal(ecefFromLocal: ArrayLike<number>, out: Float32Array, outOffset?: number): Float32Array;
}

const scratch = new Float64Array(16);

/** Builds the matrix helpers over a camera; no allocation per call. */
export function frameMatrixHelpers(camera: CameraMatrices): Pick<FrameInfo, 'clipFromCentre' | 'clipFromLocal'> {
  const write = (m: Float64Array, out: Float32Array, off: number) => {
    for (let i = 0; i < 16; i++) out[off + i] = m[i];
    return out;
  };
  return {
    clipFromCentre(centre, out, off = 0) {
      return write(relativeToCentre(camera.viewProj, centre, scratch), out, off);
    },
    clipFromLocal(m, out, off = 0) {
      const vp = camera.viewProj;
      for (let c = 0; c < 4; c++) {
        const m0 = m[c * 4], m1 = m[c * 4 + 1], m2 = m[c * 4 + 2], m3 = m[c * 4 + 3];
        for (let r = 0; r < 4; r++) scratch[c * 4 + r] = vp[r] * m0 + vp[4 + r] * m1 + vp[8 + r] * m2 + vp[12 + r] * m3;
      }
      return write(scratch, out, off);
    },
  };
}
