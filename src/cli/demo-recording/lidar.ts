// The spinning lidar (16 beams from -15° to +15° in 2° steps, 512 azimuth steps, 60 m) and the
// planar scan taken from it. All rays of one sweep are cast from the pose at the sweep's stamp
// (no motion distortion within the 0.1 s sweep). Points are in lidar_link; a ray that hits
// nothing within range is dropped, so every point is a real surface point. /scan is the
// horizontal ring (0° elevation, which the 16 beams do not contain), as a 2D laser would give.

import { applyTransform, quatRotateVec3, type Transform } from '../../core/tf/transform.js';
import { RayCaster, Surface, type Hit } from './raycast.js';
import type { Prng } from './prng.js';

export const LIDAR_BEAMS = 16;
export const LIDAR_MIN_ELEVATION_DEG = -15;
export const LIDAR_MAX_ELEVATION_DEG = 15;
export const LIDAR_STEPS = 512;
export const LIDAR_MAX_RANGE = 60;
export const SCAN_MIN_RANGE = 0.3;
/** Point layout: x, y, z, intensity, float32 little-endian. */
export const POINT_STRIDE = 16;

/** Reflectivity by surface (0..1): asphalt and paving, plastered facades, roofing. */
const REFLECTIVITY: Record<Surface, number> = { [Surface.Miss]: 0, [Surface.Ground]: 0.22, [Surface.Wall]: 0.55, [Surface.Roof]: 0.35 };

export interface LidarSweep {
  /** count × 4 floats: x, y, z, intensity (0..255, Velodyne-style calibrated reflectivity). */
  points: Float32Array;
  count: number;
  rays: number;
}

export interface PlanarScan {
  /** angle_min + i · increment; +Infinity where nothing was hit (REP 117). */
  ranges: Float32Array;
  intensities: Float32Array;
}

export const SCAN_ANGLE_MIN = -Math.PI;
export const SCAN_INCREMENT = (2 * Math.PI) / LIDAR_STEPS;

function azimuth(j: number): number {
  return SCAN_ANGLE_MIN + j * SCAN_INCREMENT;
}

export function beamElevation(i: number): number {
  const step = (LIDAR_MAX_ELEVATION_DEG - LIDAR_MIN_ELEVATION_DEG) / (LIDAR_BEAMS - 1);
  return ((LIDAR_MIN_ELEVATION_DEG + i * step) * Math.PI) / 180;
}

function intensity(hit: Hit, rng: Prng): number {
  // Lambertian falloff with a floor, and a little seeded speckle (±4 %).
  return 255 * REFLECTIVITY[hit.surface] * (0.3 + 0.7 * hit.cosine) * rng.range(0.96, 1.04);
}

const local = new Float64Array(3), world = new Float64Array(3), origin = new Float64Array(3);
const hit: Hit = { surface: Surface.Miss, t: 0, cosine: 0 };

/** One ray along a lidar_link direction; returns the hit (shared object) in `hit`. */
function castLocal(caster: RayCaster, mapFromLidar: Transform, x: number, y: number, z: number, range: number): Hit {
  local[0] = x; local[1] = y; local[2] = z;
  quatRotateVec3(world, mapFromLidar.rotation, local);
  return caster.cast(origin[0], origin[1], origin[2], world[0], world[1], world[2], range, hit);
}

export function lidarSweep(caster: RayCaster, mapFromLidar: Transform, rng: Prng): LidarSweep {
  const points = new Float32Array(LIDAR_BEAMS * LIDAR_STEPS * 4);
  applyTransform(origin, mapFromLidar, [0, 0, 0]);
  const cosEl = Array.from({ length: LIDAR_BEAMS }, (_, i) => Math.cos(beamElevation(i)));
  const sinEl = Array.from({ length: LIDAR_BEAMS }, (_, i) => Math.sin(beamElevation(i)));
  let n = 0;
  for (let j = 0; j < LIDAR_STEPS; j++) {
    const ca = Math.cos(azimuth(j)), sa = Math.sin(azimuth(j));
    for (let i = 0; i < LIDAR_BEAMS; i++) {
      const x = cosEl[i] * ca, y = cosEl[i] * sa, z = sinEl[i];
      const h = castLocal(caster, mapFromLidar, x, y, z, LIDAR_MAX_RANGE);
      if (h.surface === Surface.Miss) continue;
      points[4 * n] = h.t * x; points[4 * n + 1] = h.t * y; points[4 * n + 2] = h.t * z;
      points[4 * n + 3] = intensity(h, rng);
      n++;
    }
  }
  return { points: points.slice(0, 4 * n), count: n, rays: LIDAR_BEAMS * LIDAR_STEPS };
}

export function planarScan(caster: RayCaster, mapFromLidar: Transform, rng: Prng): PlanarScan {
  const ranges = new Float32Array(LIDAR_STEPS), intensities = new Float32Array(LIDAR_STEPS);
  applyTransform(origin, mapFromLidar, [0, 0, 0]);
  for (let j = 0; j < LIDAR_STEPS; j++) {
    const h = castLocal(caster, mapFromLidar, Math.cos(azimuth(j)), Math.sin(azimuth(j)), 0, LIDAR_MAX_RANGE);
    const ok = h.surface !== Surface.Miss && h.t >= SCAN_MIN_RANGE;
    ranges[j] = ok ? h.t : Infinity;
    intensities[j] = ok ? intensity(h, rng) : 0;
  }
  return { ranges, intensities };
}

/** Little-endian bytes of a sweep, POINT_STRIDE per point (PointCloud2 data / foxglove.PointCloud data). */
export function sweepBytes(s: LidarSweep): Uint8Array {
  const out = new Uint8Array(s.count * POINT_STRIDE);
  const v = new DataView(out.buffer);
  for (let k = 0; k < s.count * 4; k++) v.setFloat32(4 * k, s.points[k], true);
  return out;
}
