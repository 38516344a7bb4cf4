// The one local frame all geometry is built in: East-North-Up metres at the tileset centre,
// with the ground as the tangent plane u = 0 at the ground's ellipsoid height.

import { ecefToEnuMatrix, enuToEcefMatrix, geodeticToEcef } from '../../core/index.js';

export type Vec2 = [number, number];

export class LocalFrame {
  /** Column-major 4x4, local ENU -> ECEF. */
  readonly enuToEcef: Float64Array;
  private readonly ecefToEnu: Float64Array;
  private readonly scratch = new Float64Array(3);

  constructor(readonly lat: number, readonly lon: number, readonly height: number) {
    this.enuToEcef = enuToEcefMatrix(lat, lon, height);
    this.ecefToEnu = ecefToEnuMatrix(lat, lon, height);
  }

  /**
   * East/north metres of a point on the ground. The point is placed on the ellipsoid at the
   * ground height and projected along the centre's up onto the tangent plane: over this
   * ~1 x 1.7 km extract the plane departs from the ellipsoid by at most d^2 / 2R = 7 cm at the
   * corners, and the horizontal error of the projection is micrometres.
   */
  toEnu(lat: number, lon: number): Vec2 {
    const p = geodeticToEcef(lat, lon, this.height, this.scratch);
    const m = this.ecefToEnu;
    const e = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
    const n = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
    return [e, n];
  }

  /** ENU -> ECEF for a point (used for reports and tests, not for geometry). */
  toEcef(e: number, n: number, u: number): [number, number, number] {
    const m = this.enuToEcef;
    return [
      m[0] * e + m[4] * n + m[8] * u + m[12],
      m[1] * e + m[5] * n + m[9] * u + m[13],
      m[2] * e + m[6] * n + m[10] * u + m[14],
    ];
  }
}
