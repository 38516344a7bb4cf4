// How the robot moves along the smoothed path: a speed profile over arc length (start and end
// at rest, bounded acceleration, slower in curves so lateral acceleration stays bounded), cut so
// the drive ends at rest just before the recording does, then sampled in time with constant
// acceleration inside each profile step (so s(t) and v(t) are continuous).

import type { SmoothPath, PathSample } from './smooth-path.js';

export const CRUISE_SPEED = 2.5;
export const ACCELERATION = 0.8;
export const LATERAL_ACCELERATION = 0.8;
const DS = 0.05;

export interface MotionState extends PathSample {
  /** Arc length driven, metres. */
  s: number;
  /** Forward speed, m/s. */
  speed: number;
  /** Heading rate, rad/s. */
  yawRate: number;
}

export class Motion {
  private readonly v: Float64Array;
  private readonly t: Float64Array;
  /** Index of the profile step where the robot stops. */
  private readonly end: number;

  constructor(private readonly path: SmoothPath, duration: number) {
    const n = Math.floor(path.length / DS) + 1;
    const limit = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      const k = Math.abs(path.at(i * DS).curvature);
      limit[i] = k > 0 ? Math.min(CRUISE_SPEED, Math.sqrt(LATERAL_ACCELERATION / k)) : CRUISE_SPEED;
    }
    // The smallest stopping point whose drive lasts at least `duration` (time grows with it).
    const target = duration - 0.25;
    // From 2 steps up: a 1-step drive would start and end at rest with nothing in between.
    let lo = 2, hi = n - 1;
    if (hi < lo) throw new Error(`the route (${path.length.toFixed(1)} m) is too short to drive`);
    if (this.profile(limit, hi).t[hi] < target) throw new Error(`the route (${path.length.toFixed(0)} m) is too short for ${duration} s`);
    while (lo < hi) { const mid = (lo + hi) >> 1; if (this.profile(limit, mid).t[mid] >= target) hi = mid; else lo = mid + 1; }
    // One step earlier, so the drive ends within the recording.
    this.end = Math.max(2, lo - 1);
    const { v, t } = this.profile(limit, this.end);
    this.v = v; this.t = t;
  }

  private profile(limit: Float64Array, end: number): { v: Float64Array; t: Float64Array } {
    const v = new Float64Array(end + 1), t = new Float64Array(end + 1);
    for (let i = 1; i <= end; i++) v[i] = Math.min(limit[i], Math.sqrt(v[i - 1] ** 2 + 2 * ACCELERATION * DS));
    v[end] = 0;
    for (let i = end - 1; i >= 1; i--) v[i] = Math.min(v[i], Math.sqrt(v[i + 1] ** 2 + 2 * ACCELERATION * DS));
    for (let i = 1; i <= end; i++) t[i] = t[i - 1] + (2 * DS) / (v[i - 1] + v[i]);
    return { v, t };
  }

  /** Seconds from the start until the robot stops. */
  get driveTime(): number {
    return this.t[this.end];
  }

  get driveLength(): number {
    return this.end * DS;
  }

  /** The state at `time` seconds after the start (at rest at the end point after the drive). */
  at(time: number): MotionState {
    const { t, v } = this;
    let s: number, speed: number;
    if (time >= t[this.end]) {
      s = this.end * DS; speed = 0;
    } else if (time <= 0) {
      s = 0; speed = 0;
    } else {
      let lo = 0, hi = this.end - 1;
      while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (t[mid] <= time) lo = mid; else hi = mid - 1; }
      const a = (v[lo + 1] ** 2 - v[lo] ** 2) / (2 * DS), tau = time - t[lo];
      s = lo * DS + v[lo] * tau + 0.5 * a * tau * tau;
      speed = v[lo] + a * tau;
    }
    const p = this.path.at(s);
    return { ...p, s, speed, yawRate: speed * p.curvature };
  }
}
