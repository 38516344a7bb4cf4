// The horizon term of tile screen-space error. Looking along the ground, distant tiles are
// seen at a grazing angle and would pull in the whole city at full detail; a fog-like
// reduction of their screen-space error, strong when the view is grazing and fading out as
// the eye climbs, keeps a street-level horizon cheap (loaders.gl carries the term but never
// computes its density).

/** How grazing the view is at this altitude: 1 looking along the ground at street level, 0 looking straight down or from above `fadeAltitude`. */
export function horizonFactor(viewDir: ArrayLike<number>, eye: ArrayLike<number>, eyeAltitude: number, fadeAltitude = 4000): number {
  const r = Math.hypot(eye[0], eye[1], eye[2]) || 1;
  const l = Math.hypot(viewDir[0], viewDir[1], viewDir[2]) || 1;
  const cos = Math.abs((viewDir[0] * eye[0] + viewDir[1] * eye[1] + viewDir[2] * eye[2]) / (r * l));
  const fade = 1 - Math.min(Math.max(eyeAltitude / fadeAltitude, 0), 1);
  return (1 - cos) * fade;
}

/** The fog curve: 0 near the eye, rising to 1 far away; `density` in 1/metres. */
export function sseFog(distance: number, density: number): number {
  const s = distance * density;
  return 1 - Math.exp(-(s * s));
}

/** Screen-space error after the horizon reduction (never below 0). */
export function horizonAdjustedSse(sse: number, distance: number, density: number, factor: number): number {
  return Math.max(sse - sseFog(distance, density) * factor, 0);
}
