// Where a point-cloud file sits on the globe: ecef_from_cloud, column-major f64, from an
// origin the user sets (it wins) or from the CRS the file states.
//
// From a CRS the placement is affine at the cloud's origin: proj4 takes the origin to lon/lat,
// a local ENU frame is set there, and the images of one unit east and north of the origin
// (central differences) give the cloud's x and y axes in that frame. This carries the
// projection's grid convergence (UTM: grid north up to ~3° off true north) and scale (UTM:
// 0.9996–1.0010) exactly at the origin. What it cannot carry is the change of both across
// the cloud and the Earth's curvature: a point d metres out lands ~d²/2R high (8 cm at 1 km,
// 0.8 m at 3.2 km). `linearErrorM` is that error measured at the corners of the cloud's box.
// Heights are taken as heights above the WGS84 ellipsoid, in metres.

import { enuToEcefMatrix, ecefToEnuMatrix } from '../../core/enu.js';
import { multiply, transformPoint, type Mat4 } from '../../core/mat4.js';
import { anchorFromOrigin, type MapOrigin } from '../../core/tf/anchor.js';
import { geodeticToEcef } from '../../core/wgs84.js';
import proj4 from 'proj4';
import type { PointCloudFile } from './point-cloud-file.js';

export interface PlacedCloud {
  /** Column-major f64 ECEF_from_cloud. */
  ecefFromCloud: Mat4;
  source: 'origin' | 'crs';
  /** Where the cloud's (0, 0, 0) lands. */
  origin: { lat: number; lng: number; altitude: number };
  /** Compass bearing of the cloud's +x axis at the origin (90 = east). */
  headingDeg: number;
  /** Metres on the ground per cloud unit along x (the projection's scale; 1 for an origin). */
  metresPerUnit: number;
  /** CRS: bearing of grid north (the cloud's +y) from true north, degrees clockwise. */
  convergenceDeg?: number;
  /** CRS: largest distance between the affine placement and proj4 at the box's corners (m). */
  linearErrorM?: number;
  notes: string[];
}

export type CloudPlacement = PlacedCloud | { ecefFromCloud: undefined; reason: string };

type Placeable = Pick<PointCloudFile, 'name' | 'crs' | 'origin' | 'bounds'>;

const DEG = 180 / Math.PI;
const bearing = (east: number, north: number) => (((Math.atan2(east, north) * DEG) % 360) + 360) % 360;

/** Places the file's cloud: the user's origin if given, else its CRS, else a reason why not. */
export function placeOnGlobe(file: Placeable, userOrigin?: MapOrigin): CloudPlacement {
  if (userOrigin) return fromOrigin(file, userOrigin);
  if (!file.crs) return { ecefFromCloud: undefined, reason: `${file.name} states no coordinate reference system: set an origin (lat, lng, altitude, heading) to place it` };
  return fromCrs(file, file.crs);
}

function fromOrigin(file: Placeable, o: MapOrigin): PlacedCloud {
  const a = anchorFromOrigin(o);
  const notes = [`the cloud's (0, 0, 0)${file.origin ? ` (file coordinates ${file.origin.map((v) => +v.toFixed(3)).join(', ')})` : ''} is put at the origin set`];
  if (file.crs && isGeographic(file.crs.proj4)) notes.push(`the cloud's x/y are degrees (${file.crs.name}) but an origin places them as metres`);
  return {
    ecefFromCloud: a.ecefFromMap, source: 'origin',
    origin: { lat: a.origin.lat, lng: a.origin.lng, altitude: a.origin.altitude },
    headingDeg: a.origin.headingDeg, metresPerUnit: 1, notes,
  };
}

function isGeographic(def: string): boolean {
  try {
    return (new proj4.Proj(def) as unknown as { projName?: string }).projName === 'longlat';
  } catch {
    return false;
  }
}

function fromCrs(file: Placeable, crs: NonNullable<PointCloudFile['crs']>): CloudPlacement {
  const [ox, oy, oz] = file.origin ?? [0, 0, 0];
  let toLonLat: (x: number, y: number) => number[];
  try {
    const conv = proj4(crs.proj4, 'WGS84');
    toLonLat = (x, y) => conv.forward([x, y]);
  } catch (e) {
    return { ecefFromCloud: undefined, reason: `proj4 cannot use ${file.name}'s CRS ${crs.name}: ${(e as Error).message || String(e)}` };
  }
  const [lng, lat] = toLonLat(ox, oy);
  if (!Number.isFinite(lat) || !Number.isFinite(lng) || Math.abs(lat) > 90) {
    return { ecefFromCloud: undefined, reason: `${file.name}'s origin (${ox}, ${oy}) does not project to a place on Earth in ${crs.name}` };
  }
  const enuToEcef = enuToEcefMatrix(lat, lng, oz), ecefToEnu = ecefToEnuMatrix(lat, lng, oz);
  const ecef = new Float64Array(3), local = new Float64Array(3);
  /** Exact ENU (at the origin's height) of the point dx, dy cloud units from the origin. */
  const enuOf = (dx: number, dy: number): number[] => {
    const [plng, plat] = toLonLat(ox + dx, oy + dy);
    geodeticToEcef(plat, plng, oz, ecef);
    return Array.from(transformPoint(local, ecefToEnu, ecef));
  };
  const h = isGeographic(crs.proj4) ? 1e-5 : 1;
  const axis = (ux: number, uy: number) => {
    const p = enuOf(ux * h, uy * h), m = enuOf(-ux * h, -uy * h);
    return [0, 1, 2].map((c) => (p[c] - m[c]) / (2 * h));
  };
  const jx = axis(1, 0), jy = axis(0, 1);
  const cloudToEnu = new Float64Array([jx[0], jx[1], jx[2], 0, jy[0], jy[1], jy[2], 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  const ecefFromCloud = multiply(new Float64Array(16), enuToEcef, cloudToEnu);

  let linearErrorM: number | undefined;
  const notes: string[] = [];
  if (file.bounds) {
    linearErrorM = 0;
    const { min, max } = file.bounds;
    for (const cx of [min[0], max[0]]) {
      for (const cy of [min[1], max[1]]) {
        const exact = enuOf(cx, cy);
        const d = [0, 1, 2].map((c) => exact[c] - (jx[c] * cx + jy[c] * cy));
        linearErrorM = Math.max(linearErrorM, Math.hypot(d[0], d[1], d[2]));
      }
    }
    if (linearErrorM > 0.1) {
      notes.push(`the affine placement is off by up to ${linearErrorM.toFixed(2)} m at the cloud's corners (Earth curvature and projection change over its extent)`);
    }
  }
  return {
    ecefFromCloud, source: 'crs', origin: { lat, lng, altitude: oz },
    headingDeg: bearing(jx[0], jx[1]), metresPerUnit: Math.hypot(jx[0], jx[1], jx[2]),
    convergenceDeg: ((bearing(jy[0], jy[1]) + 180) % 360) - 180,
    ...(linearErrorM !== undefined && { linearErrorM }), notes,
  };
}
