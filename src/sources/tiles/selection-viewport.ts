import { Vector3 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import type { CameraMatrices } from '../../core/camera';
import { ecefToEnuMatrix } from '../../core/enu';
import { frustumPlanes } from '../../core/frustum';
import { ecefToGeodetic } from '../../core/wgs84';

// The viewport loaders.gl's traversal asks for, built from our real camera: its "common space"
// is ECEF itself (metres per unit 1), so the frustum it culls with is exactly ours, at any
// pitch and altitude. It never draws anything.

interface Plane {
  normal: Vector3;
  distance: number;
}

const PLANE_NAMES = ['left', 'right', 'bottom', 'top', 'near', 'far'] as const;

export class SelectionViewport {
  id = 'worldframe';
  width = 1;
  height = 1;
  longitude = 0;
  latitude = 0;
  zoom = 0;
  bearing = 0;
  pitch = 0;
  cameraPosition: number[] = [0, 0, 0];
  center: number[] = [0, 0, 0];
  cameraDirection: number[] = [0, 0, -1];
  cameraUp: number[] = [0, 1, 0];
  distanceScales = { metersPerUnit: [1, 1, 1], unitsPerMeter: [1, 1, 1] };
  #planes: Record<(typeof PLANE_NAMES)[number], Plane> = Object.fromEntries(
    PLANE_NAMES.map((n) => [n, { normal: new Vector3(), distance: 0 }]),
  ) as never;
  #planeScratch = new Float64Array(24);

  /** loaders.gl also builds a top-down copy of the viewport; it is not used for 3D Tiles. */
  constructor(_topDown?: unknown) {}

  /** Refreshes the viewport from the camera of this frame. */
  update(c: CameraMatrices): this {
    this.width = c.width;
    this.height = c.height;
    const e = c.eye;
    this.cameraPosition = [e[0], e[1], e[2]];
    this.center = this.cameraPosition;
    const g = ecefToGeodetic(e[0], e[1], e[2]);
    this.longitude = g.lon;
    this.latitude = g.lat;
    // View-space -Z and +Y in ECEF are rows 2 and 1 of the view matrix; loaders.gl expects them
    // in the ENU frame at `center`.
    const v = c.view;
    const toEnu = ecefToEnuMatrix(g.lat, g.lon, g.height);
    const dir = [-v[2], -v[6], -v[10]];
    const up = [v[1], v[5], v[9]];
    const rot = (d: number[]) => [
      toEnu[0] * d[0] + toEnu[4] * d[1] + toEnu[8] * d[2],
      toEnu[1] * d[0] + toEnu[5] * d[1] + toEnu[9] * d[2],
      toEnu[2] * d[0] + toEnu[6] * d[1] + toEnu[10] * d[2],
    ];
    this.cameraDirection = rot(dir);
    this.cameraUp = rot(up);
    const p = frustumPlanes(c.viewProj, this.#planeScratch);
    PLANE_NAMES.forEach((name, i) => {
      // Ours: a·x + b·y + c·z + d ≥ 0 inside; theirs: points with normal·x = distance lie on it.
      this.#planes[name].normal.set(p[i * 4], p[i * 4 + 1], p[i * 4 + 2]);
      this.#planes[name].distance = -p[i * 4 + 3];
    });
    return this;
  }

  getFrustumPlanes(): Record<string, Plane> {
    return this.#planes;
  }

  /** Common space (ECEF) → [lng, lat, height]. */
  unprojectPosition(p: ArrayLike<number>): number[] {
    const out = Ellipsoid.WGS84.cartesianToCartographic([p[0], p[1], p[2]], new Vector3());
    return [out[0], out[1], out[2]];
  }

  projectPosition(lngLatH: ArrayLike<number>): number[] {
    const out = Ellipsoid.WGS84.cartographicToCartesian([lngLatH[0], lngLatH[1], lngLatH[2] ?? 0], new Vector3());
    return [out[0], out[1], out[2]];
  }

  project(p: ArrayLike<number>): number[] {
    return [p[0], p[1], p[2] ?? 0];
  }
}
