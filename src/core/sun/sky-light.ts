// A small stand-in for sky light until the physical atmosphere lands: from the sun's elevation
// at a point, how much daylight there is and what colour the ambient is, as linear-light RGB
// (multiply by the albedo, then exposure/tonemap as usual). Pure functions; the constants are
// exported so a shader can mirror them exactly.
//
// The model, and why:
//  - terminator: smoothstep over −6°…+6° of elevation. −6° is the end of civil twilight (the
//    sky still lights the ground); mirroring it above the horizon keeps the ramp symmetric
//    about sunset, so the terminator on the globe is a soft band ~1300 km wide, not a hard edge.
//  - golden hour: below ~10° the sunlight crosses so much air that blue is scattered out; the
//    daylight tint slides from white-ish toward amber as the sun nears the horizon.
//  - night: a dim, bluish floor (the usual "moonlight" convention — the eye's night vision is
//    blue-shifted), so the dark side still reads as ground, not a hole.

export type Rgb = [number, number, number];

/** Half-width of the terminator ramp, degrees (civil twilight ends at −6°). */
export const TWILIGHT_DEG = 6;
/** Elevation above which the daylight is no longer golden, degrees. */
export const GOLDEN_HOUR_TOP_DEG = 10;
/** High-sun daylight: white with a slight warmth. */
export const NOON_TINT: Readonly<Rgb> = [1.0, 0.98, 0.95];
/** Sunlight through the long horizon path: amber (r > g > b). */
export const GOLDEN_TINT: Readonly<Rgb> = [1.0, 0.56, 0.24];
/** Night ambient: dim and blue (b > g > r), about 2 % of day luminance. */
export const NIGHT_TINT: Readonly<Rgb> = [0.012, 0.018, 0.04];

const DEG = Math.PI / 180;

/** Hermite smoothstep as in WGSL/GLSL: 0 at e0, 1 at e1, zero slope at both ends. */
export function smoothstep(e0: number, e1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
}

function mix(a: Readonly<Rgb>, b: Readonly<Rgb>, t: number): Rgb {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

/** Sun elevation (degrees) from dot(surface normal, sun direction), both unit vectors. */
export function elevationFromNormalDot(dot: number): number {
  return Math.asin(Math.min(1, Math.max(-1, dot))) / DEG;
}

/** Daylight fraction: 0 at night (≤ −6°), 0.5 at sunset, 1 in day (≥ +6°). */
export function terminatorFactor(elevationDeg: number): number {
  return smoothstep(-TWILIGHT_DEG, TWILIGHT_DEG, elevationDeg);
}

/** How golden the daylight is: 1 at and below the horizon, 0 from 10° up. */
export function goldenHourFactor(elevationDeg: number): number {
  return 1 - smoothstep(0, GOLDEN_HOUR_TOP_DEG, elevationDeg);
}

/** Colour of the daylight itself (ignoring how much there is): noon white → horizon amber. */
export function daylightTint(elevationDeg: number): Rgb {
  return mix(NOON_TINT, GOLDEN_TINT, goldenHourFactor(elevationDeg));
}

/**
 * Ambient / sky light at a point whose sun elevation is given: the night floor blended into the
 * daylight tint by the terminator factor. Luminance never decreases as the sun rises.
 */
export function skyAmbient(elevationDeg: number): Rgb {
  return mix(NIGHT_TINT, daylightTint(elevationDeg), terminatorFactor(elevationDeg));
}
