// flyTo: a smooth flight between two orbit states that rises with the distance it covers.
//
// The centre travels the great circle between the two centres (about the Earth's centre, so a
// flight over a pole is as smooth as any other), its height above the ellipsoid blends
// linearly, and the range follows a log-space arc: log r = lerp(log r0, log r1) + a bump that
// peaks near `arc` × the ground distance. Translation is paced by the range (the centre moves
// in proportion to ∫ r du), so the ground slides across the screen at a roughly even speed
// instead of streaking past while the camera is still low (the idea of van Wijk & Nuij's
// smooth zooming and panning, without their closed form). Heading is carried along the great
// circle from both ends and blended; tilt blends linearly. The path starts exactly on `from`
// and ends exactly on `to` (the very objects at t ≤ 0 and t ≥ 1).

import { type OrbitState, heightOf, placeAtHeight, rightOf, stateAt, surfaceUp, tiltOf } from './orbit-state.js';
import { type Vec3, angleBetween, cross, dot, length, normalize, rotateAbout, scale, sub } from './vec3.js';
import { MAX_RANGE } from './zoom.js';

const MEAN_RADIUS = 6371008.8;

export interface FlyOptions {
  /** Peak range as a multiple of the ground distance between the centres (default 1). */
  arc?: number;
  /** Cap on the peak range, metres (default the zoom limit, 25,000 km). */
  maxRange?: number;
  /** Easing of the overall progress (default cubic ease-in-out). */
  easing?: (t: number) => number;
}

/** Cubic ease-in-out: zero speed at both ends, symmetric. */
export const easeInOutCubic = (t: number): number => (t < 0.5 ? 4 * t * t * t : 1 - ((2 - 2 * t) ** 3) / 2);

export type FlightPath = (t: number) => OrbitState;

interface Plan {
  axis: Vec3;
  angle: number;
  distance: number;
  logR0: number;
  logR1: number;
  bump: number;
}

function plan(from: OrbitState, to: OrbitState, opts: FlyOptions): Plan {
  const a = normalize(from.center), b = normalize(to.center);
  const angle = angleBetween(a, b);
  let axis = normalize(cross(a, b));
  if (length(axis) === 0 || angle > Math.PI - 1e-9) {
    // Same or antipodal centres: any great circle through `a` will do; take the one the
    // camera faces along (about its right vector made perpendicular to a).
    const r = rightOf(from);
    axis = normalize(sub(r, scale(a, dot(r, a))));
    if (length(axis) === 0) axis = normalize(cross(a, Math.abs(a[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0]));
  }
  const distance = angle * MEAN_RADIUS;
  const logR0 = Math.log(from.range), logR1 = Math.log(to.range);
  const peak = Math.min((opts.arc ?? 1) * distance, opts.maxRange ?? MAX_RANGE);
  const bump = peak > 0 ? Math.max(0, Math.log(peak) - (logR0 + logR1) / 2) : 0;
  return { axis, angle, distance, logR0, logR1, bump };
}

const logRangeAt = (p: Plan, u: number) => (1 - u) * p.logR0 + u * p.logR1 + 4 * u * (1 - u) * p.bump;

/** Cumulative ∫ r du over [0, u] on a fixed grid, normalised to 1 at u = 1 (the pacing of translation). */
function pacingTable(p: Plan, n = 512): Float64Array {
  const cum = new Float64Array(n + 1);
  let prev = Math.exp(logRangeAt(p, 0));
  for (let i = 1; i <= n; i++) {
    const r = Math.exp(logRangeAt(p, i / n));
    cum[i] = cum[i - 1] + (prev + r) / 2;
    prev = r;
  }
  const total = cum[n];
  for (let i = 0; i <= n; i++) cum[i] = total > 0 ? cum[i] / total : i / n;
  return cum;
}

function lookup(table: Float64Array, u: number): number {
  const n = table.length - 1;
  const x = Math.min(Math.max(u, 0), 1) * n;
  const i = Math.min(Math.floor(x), n - 1);
  return table[i] + (table[i + 1] - table[i]) * (x - i);
}

/** Signed angle from a to b about the unit axis n (both made perpendicular to n), radians. */
function signedAngle(a: Vec3, b: Vec3, n: Vec3): number {
  return Math.atan2(dot(cross(a, b), n), dot(a, b));
}

/** A path from `from` to `to`: call it with t ∈ [0, 1]. */
export function flyTo(from: OrbitState, to: OrbitState, opts: FlyOptions = {}): FlightPath {
  const p = plan(from, to, opts);
  const ease = opts.easing ?? easeInOutCubic;
  const pacing = pacingTable(p);
  const h0 = heightOf(from.center), h1 = heightOf(to.center);
  const tilt0 = tiltOf(from), tilt1 = tiltOf(to);
  const r0 = rightOf(from), r1 = rightOf(to);
  const a0 = normalize(from.center);
  // The heading difference, measured once at the start so that its branch (±π) never flips.
  const n0 = surfaceUp(from.center);
  const delta0 = signedAngle(r0, rotateAbout(r1, p.axis, -p.angle), n0);

  return (t: number): OrbitState => {
    if (!(t > 0)) return from;
    if (t >= 1) return to;
    const u = ease(t);
    const sigma = lookup(pacing, u);
    const dir = rotateAbout(a0, p.axis, sigma * p.angle);
    const center = placeAtHeight(dir, (1 - sigma) * h0 + sigma * h1);
    const n = surfaceUp(center);
    // Both ends' right vectors carried to here along the great circle, then blended about n.
    const ra = rotateAbout(r0, p.axis, sigma * p.angle);
    const rb = rotateAbout(r1, p.axis, -(1 - sigma) * p.angle);
    const raL = normalize(sub(ra, scale(n, dot(ra, n))));
    const rbL = normalize(sub(rb, scale(n, dot(rb, n))));
    let delta = signedAngle(raL, rbL, n);
    while (delta - delta0 > Math.PI) delta -= 2 * Math.PI;
    while (delta - delta0 < -Math.PI) delta += 2 * Math.PI;
    const right = rotateAbout(raL, n, sigma * delta);
    const tilt = (1 - u) * tilt0 + u * tilt1;
    return stateAt(center, Math.exp(logRangeAt(p, u)), right, tilt, n);
  };
}

/** A flight duration that grows with how far (and how far out) the flight goes, milliseconds. */
export function suggestedFlightMs(from: OrbitState, to: OrbitState, opts: FlyOptions = {}): number {
  const p = plan(from, to, opts);
  const levels = 2 * p.bump + Math.abs(p.logR1 - p.logR0);
  return Math.min(Math.max(800 + 300 * levels, 800), 6000);
}
