import { geodeticToEcef, geodeticUp } from '../../core/wgs84';

// The WGS84 ellipsoid cut into lat/lng patches. Each patch stores its vertices relative to
// its own centre (small f32 numbers), so the globe stays precise from orbit to the ground.

export interface EllipsoidPatch {
  /** ECEF centre of the patch (f64). */
  centre: Float64Array;
  /** Radius of a sphere around the centre that holds the whole patch. */
  radius: number;
  /** Per vertex: xyz relative to the centre, ECEF unit normal, lat and lng in degrees. */
  vertices: Float32Array;
  indices: Uint16Array;
}

export const PATCH_VERTEX_FLOATS = 8;

export interface PatchOptions {
  latBands: number;
  lngSegments: number;
  /** Quads per patch side. */
  resolution: number;
}

export const DEFAULT_PATCHES: PatchOptions = { latBands: 12, lngSegments: 24, resolution: 16 };

export function ellipsoidPatches(opts: Partial<PatchOptions> = {}): EllipsoidPatch[] {
  const o = { ...DEFAULT_PATCHES, ...opts };
  const n = o.resolution;
  if ((n + 1) * (n + 1) > 65536) throw new Error('ellipsoidPatches: resolution too high for 16-bit indices');
  const patches: EllipsoidPatch[] = [];
  const p = new Float64Array(3);
  const up = new Float64Array(3);
  for (let b = 0; b < o.latBands; b++) {
    const lat0 = -90 + (180 * b) / o.latBands;
    const lat1 = -90 + (180 * (b + 1)) / o.latBands;
    for (let s = 0; s < o.lngSegments; s++) {
      const lng0 = -180 + (360 * s) / o.lngSegments;
      const lng1 = -180 + (360 * (s + 1)) / o.lngSegments;
      const centre = geodeticToEcef((lat0 + lat1) / 2, (lng0 + lng1) / 2, 0);
      const vertices = new Float32Array((n + 1) * (n + 1) * PATCH_VERTEX_FLOATS);
      let radius = 0;
      for (let j = 0; j <= n; j++) {
        const lat = lat0 + ((lat1 - lat0) * j) / n;
        for (let i = 0; i <= n; i++) {
          const lng = lng0 + ((lng1 - lng0) * i) / n;
          geodeticToEcef(lat, lng, 0, p);
          geodeticUp(lat, lng, up);
          const dx = p[0] - centre[0], dy = p[1] - centre[1], dz = p[2] - centre[2];
          radius = Math.max(radius, Math.hypot(dx, dy, dz));
          vertices.set([dx, dy, dz, up[0], up[1], up[2], lat, lng], (j * (n + 1) + i) * PATCH_VERTEX_FLOATS);
        }
      }
      const indices = new Uint16Array(n * n * 6);
      let k = 0;
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          const a = j * (n + 1) + i;
          const c = a + n + 1;
          indices.set([a, a + 1, c + 1, a, c + 1, c], k);
          k += 6;
        }
      }
      patches.push({ centre, radius, vertices, indices });
    }
  }
  return patches;
}
