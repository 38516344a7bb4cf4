// The rover's body as a binary STL (the one mesh of the URDF): a side profile with a sloped
// nose and a chamfered tail, extruded across the width. Coordinates are base_link metres, so
// the URDF places it with no origin. Faces are counter-clockwise seen from outside.

type V3 = [number, number, number];

/** Side profile (x forward, z up), counter-clockwise seen from -y (the robot's right side). */
const PROFILE: [number, number][] = [
  [-0.4, 0.1], [0.4, 0.1], [0.4, 0.3], [0.32, 0.4], [-0.36, 0.4], [-0.4, 0.36],
];
const HALF_WIDTH = 0.25;

export const CHASSIS = {
  size: [0.8, 2 * HALF_WIDTH, 0.3] as V3,
  centre: [0, 0, 0.25] as V3,
  top: 0.4,
};

function sub(a: V3, b: V3): V3 { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }

function normal(a: V3, b: V3, c: V3): V3 {
  const u = sub(b, a), v = sub(c, a);
  const n: V3 = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  const l = Math.hypot(...n);
  return [n[0] / l, n[1] / l, n[2] / l];
}

export function chassisTriangles(): [V3, V3, V3][] {
  const tris: [V3, V3, V3][] = [];
  const at = (i: number, y: number): V3 => [PROFILE[i][0], y, PROFILE[i][1]];
  const n = PROFILE.length;
  // Sides: the profile is CCW seen from -y, so the -y cap keeps its order and +y reverses it.
  for (let i = 1; i < n - 1; i++) {
    tris.push([at(0, -HALF_WIDTH), at(i, -HALF_WIDTH), at(i + 1, -HALF_WIDTH)]);
    tris.push([at(0, HALF_WIDTH), at(i + 1, HALF_WIDTH), at(i, HALF_WIDTH)]);
  }
  // The band around the profile.
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const a = at(i, HALF_WIDTH), b = at(j, HALF_WIDTH), c = at(j, -HALF_WIDTH), d = at(i, -HALF_WIDTH);
    tris.push([a, c, d], [a, b, c]);
  }
  return tris;
}

/** Binary STL: 80-byte header (not starting with "solid"), count, 50 bytes per triangle. */
export function chassisStl(): Uint8Array {
  const tris = chassisTriangles();
  const out = new Uint8Array(84 + 50 * tris.length);
  const header = 'Worldframe demo rover chassis (binary STL, metres, base_link frame)';
  for (let i = 0; i < 80; i++) out[i] = i < header.length ? header.charCodeAt(i) : 0x20;
  const v = new DataView(out.buffer);
  v.setUint32(80, tris.length, true);
  tris.forEach((t, k) => {
    const o = 84 + 50 * k;
    [normal(...t), ...t].forEach((p, m) => p.forEach((c, j) => v.setFloat32(o + 12 * m + 4 * j, c, true)));
  });
  return out;
}
