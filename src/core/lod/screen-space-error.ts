import { sseFog } from './horizon-sse.js';

// Screen-space error of a tile, in pixels: its geometric error (scaled by its transform, as
// 3D Tiles asks) projected at its distance, less the horizon term for grazing street views.

export interface SseView {
  /** Viewport height in pixels. */
  heightPx: number;
  /** Vertical field of view, radians. */
  fovY: number;
  /** Horizon density (1/m) for this frame (0: no horizon term) and its strength in pixels. */
  horizonDensity: number;
  horizonStrength: number;
}

export function screenSpaceError(geometricError: number, distance: number, v: SseView): number {
  if (geometricError === 0) return 0;
  const d = Math.max(distance, 1e-7);
  const sse = (geometricError * v.heightPx) / (d * 2 * Math.tan(v.fovY / 2));
  return sse - sseFog(d, v.horizonDensity) * v.horizonStrength;
}

/** Largest axis scale of a column-major 4×4 transform (its effect on lengths). */
export function maxScale(m: ArrayLike<number>): number {
  return Math.max(Math.hypot(m[0], m[1], m[2]), Math.hypot(m[4], m[5], m[6]), Math.hypot(m[8], m[9], m[10]));
}
