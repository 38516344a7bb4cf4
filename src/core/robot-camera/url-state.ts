// The camera state in a URL: `orbit;f=12.5,-3,0;d=10;az=180;el=30;oh=8.28;fov=45`.
//
// Compact and readable in a query or hash (pass it through encodeURIComponent when it goes into
// a query parameter). Numbers are written in JavaScript's shortest round-trip form, so
// parse(serialize(s)) gives back exactly s. Parsing never throws: anything corrupt or degenerate
// (NaN, Infinity, a negative distance, a zero field of view, an unknown model, an elevation out
// of range, an oversized string) is an { error } with the reason, and cameraStateFromText falls
// back to a default — a bad link can never drive the view somewhere it cannot recover from.
// Keys left out take the default's values; unknown keys are ignored (newer links keep working).

import {
  DEFAULT_CAMERA_STATE, LIMITS, ROBOT_CAMERA_MODELS, type RobotCameraModel, type RobotCameraState, type Vec3, elevationRange,
} from './state.js';

/** Longer text is rejected before it is even split. */
export const MAX_CAMERA_TEXT = 512;

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;
const KEYS = ['f', 'd', 'az', 'el', 'oh', 'fov'] as const;
type Key = (typeof KEYS)[number];

const fmt = (n: number): string => (Object.is(n, -0) ? '-0' : String(n));

export function serializeCameraState(s: RobotCameraState): string {
  return `${s.model};f=${s.focal.map(fmt).join(',')};d=${fmt(s.distance)};az=${fmt(s.azimuth)};el=${fmt(s.elevation)};oh=${fmt(s.orthoHeight)};fov=${fmt(s.fov)}`;
}

function num(text: string): number {
  return NUMBER.test(text) ? Number(text) : NaN;
}

/** Why a state is unusable, or null when it is fine. Checks every field, also of states built in code. */
export function validateCameraState(s: RobotCameraState): string | null {
  if (!ROBOT_CAMERA_MODELS.includes(s.model)) return `unknown camera model '${String(s.model).slice(0, 32)}'`;
  if (!Array.isArray(s.focal) || s.focal.length !== 3) return 'focal must have three coordinates';
  if (!s.focal.every((c) => Number.isFinite(c) && Math.abs(c) <= LIMITS.maxCoordinate)) return 'focal coordinates must be finite and within 1e9 m';
  if (s.model === 'xy-orbit' && s.focal[2] !== 0) return 'an xy-orbit focal lies on z = 0';
  const inRange = (v: number, lo: number, hi: number) => Number.isFinite(v) && v >= lo && v <= hi;
  if (!inRange(s.distance, LIMITS.minDistance, LIMITS.maxDistance)) return `distance must be in [${LIMITS.minDistance}, ${LIMITS.maxDistance}] m`;
  if (!inRange(s.orthoHeight, LIMITS.minDistance, LIMITS.maxDistance)) return `ortho height must be in [${LIMITS.minDistance}, ${LIMITS.maxDistance}] m`;
  if (!inRange(s.azimuth, -LIMITS.maxAbsAzimuth, LIMITS.maxAbsAzimuth)) return 'azimuth must be finite, within ±360°';
  const [lo, hi] = elevationRange(s.model);
  if (!inRange(s.elevation, lo, hi)) return `elevation must be in [${lo}, ${hi}]° for ${s.model}`;
  if (!inRange(s.fov, LIMITS.minFov, LIMITS.maxFov)) return `field of view must be in [${LIMITS.minFov}, ${LIMITS.maxFov}]°`;
  return null;
}

/** The state a URL fragment describes, or why it cannot be used. Never throws. */
export function parseCameraState(text: unknown, defaults: RobotCameraState = DEFAULT_CAMERA_STATE): RobotCameraState | { error: string } {
  if (typeof text !== 'string') return { error: 'camera state is not text' };
  if (text.length > MAX_CAMERA_TEXT) return { error: `camera state longer than ${MAX_CAMERA_TEXT} characters` };
  const parts = text.replace(/^[#?]/, '').split(';');
  const model = parts[0] as RobotCameraModel;
  if (!ROBOT_CAMERA_MODELS.includes(model)) return { error: `unknown camera model '${parts[0].slice(0, 32)}'` };
  const seen = new Map<Key, string>();
  for (const part of parts.slice(1)) {
    const eq = part.indexOf('=');
    if (eq <= 0) return { error: `malformed camera field '${part.slice(0, 32)}'` };
    const key = part.slice(0, eq) as Key;
    if (!KEYS.includes(key)) continue;
    if (seen.has(key)) return { error: `camera field '${key}' given twice` };
    seen.set(key, part.slice(eq + 1));
  }
  const field = (k: Key, fallback: number) => (seen.has(k) ? num(seen.get(k)!) : fallback);
  let focal: Vec3 = defaults.focal;
  const f = seen.get('f');
  if (f !== undefined) {
    const c = f.split(',').map(num);
    if (c.length !== 3) return { error: 'focal must have three coordinates' };
    focal = [c[0], c[1], c[2]];
  }
  const s: RobotCameraState = {
    model, focal,
    distance: field('d', defaults.distance),
    azimuth: field('az', defaults.azimuth),
    elevation: field('el', defaults.elevation),
    orthoHeight: field('oh', defaults.orthoHeight),
    fov: field('fov', defaults.fov),
  };
  const why = validateCameraState(s);
  return why ? { error: why } : s;
}

/** parseCameraState, falling back to `fallback` on any error. */
export function cameraStateFromText(text: unknown, fallback: RobotCameraState = DEFAULT_CAMERA_STATE): RobotCameraState {
  const r = parseCameraState(text, fallback);
  return 'error' in r ? fallback : r;
}
