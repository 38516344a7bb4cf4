import { describe, expect, test } from 'vitest';
import { type ColoredMesh, axisTriad, box, merge, quad } from '../../src/layers/mesh/shapes';

type V3 = [number, number, number];
const sub = (p: V3, q: V3): V3 => [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
const cross = (p: V3, q: V3): V3 => [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]];
const dot = (p: V3, q: V3) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
const get = (a: Float32Array, i: number): V3 => [a[i * 3], a[i * 3 + 1], a[i * 3 + 2]];
const nVerts = (m: ColoredMesh) => m.positions.length / 3;

/** Triangles as vertex-index triples. */
function triangles(m: ColoredMesh): [number, number, number][] {
  const t: [number, number, number][] = [];
  for (let k = 0; k < m.indices.length; k += 3) t.push([m.indices[k], m.indices[k + 1], m.indices[k + 2]]);
  return t;
}
/** Geometric (winding) normal, not normalised: twice the area times the unit normal. */
const windingNormal = (m: ColoredMesh, [a, b, c]: number[]) =>
  cross(sub(get(m.positions, b), get(m.positions, a)), sub(get(m.positions, c), get(m.positions, a)));
const area = (m: ColoredMesh) => triangles(m).reduce((s, t) => s + Math.hypot(...windingNormal(m, t)) / 2, 0);

function expectConsistentArrays(m: ColoredMesh) {
  expect(m.positions.length).toBe(m.colors.length);
  expect(m.positions.length).toBe(m.normals.length);
  expect(m.positions.length % 3).toBe(0);
  for (const i of m.indices) expect(i).toBeLessThan(nVerts(m));
}

describe('box', () => {
  const min: V3 = [-1, -2, -3];
  const max: V3 = [4, 5, 6];
  const col: V3 = [0.2, 0.4, 0.6];
  const m = box(min, max, col);
  const centre: V3 = [1.5, 1.5, 1.5];

  test('24 vertices, 36 indices, one colour', () => {
    expect(nVerts(m)).toBe(24);
    expect(m.indices.length).toBe(36);
    expectConsistentArrays(m);
    for (let i = 0; i < 24; i++) get(m.colors, i).forEach((c, k) => expect(c).toBeCloseTo(col[k], 6));
  });

  test('vertices are exactly the 8 corners, each used by 3 faces', () => {
    const seen = new Map<string, number>();
    for (let i = 0; i < 24; i++) {
      const p = get(m.positions, i);
      p.forEach((v, k) => expect(v === min[k] || v === max[k]).toBe(true));
      const key = p.join(',');
      seen.set(key, (seen.get(key) ?? 0) + 1);
    }
    expect(seen.size).toBe(8);
    for (const n of seen.values()) expect(n).toBe(3);
  });

  test('every triangle winds counter-clockwise around its stored, outward, axis-aligned normal', () => {
    for (const t of triangles(m)) {
      const w = windingNormal(m, t);
      const len = Math.hypot(...w);
      expect(len).toBeGreaterThan(0);
      const n = get(m.normals, t[0]);
      // The three corners of a triangle share one flat normal.
      expect(get(m.normals, t[1])).toEqual(n);
      expect(get(m.normals, t[2])).toEqual(n);
      expect(Math.hypot(...n)).toBe(1);
      expect(n.filter((v) => v !== 0)).toHaveLength(1);
      for (let k = 0; k < 3; k++) expect(w[k] / len).toBeCloseTo(n[k], 12);
      // Outward: from the box centre towards the face.
      expect(dot(n, sub(get(m.positions, t[0]), centre))).toBeGreaterThan(0);
      // The face lies in the plane the normal names.
      const axis = n.findIndex((v) => v !== 0);
      for (const i of t) expect(get(m.positions, i)[axis]).toBe(n[axis] > 0 ? max[axis] : min[axis]);
    }
  });

  test('surface area is 2 (wh + hd + wd) and each of the 6 normals appears on 4 vertices', () => {
    const [w, h, d] = [5, 7, 9];
    expect(area(m)).toBeCloseTo(2 * (w * h + h * d + w * d), 9);
    const counts = new Map<string, number>();
    for (let i = 0; i < 24; i++) {
      const k = get(m.normals, i).join(',');
      counts.set(k, (counts.get(k) ?? 0) + 1);
    }
    expect(counts.size).toBe(6);
    for (const c of counts.values()) expect(c).toBe(4);
  });

  test('a unit cube at the origin', () => {
    const u = box([0, 0, 0], [1, 1, 1], [1, 1, 1]);
    expect(area(u)).toBeCloseTo(6, 12);
    let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < 24; i++) {
      const p = get(u.positions, i);
      lo = lo.map((v, k) => Math.min(v, p[k]));
      hi = hi.map((v, k) => Math.max(v, p[k]));
    }
    expect(lo).toEqual([0, 0, 0]);
    expect(hi).toEqual([1, 1, 1]);
  });
});

describe('quad', () => {
  test('1 × 1 has area 1, faces +Z and winds counter-clockwise seen from +Z', () => {
    const q = quad(1, 1, [1, 0, 0]);
    expect(nVerts(q)).toBe(4);
    expect(q.indices.length).toBe(6);
    expectConsistentArrays(q);
    expect(area(q)).toBeCloseTo(1, 12);
    for (const t of triangles(q)) expect(windingNormal(q, t)[2]).toBeGreaterThan(0);
    for (let i = 0; i < 4; i++) expect(get(q.normals, i)).toEqual([0, 0, 1]);
  });

  test('w × h is centred on the origin in the XY plane', () => {
    const q = quad(2, 3, [0, 1, 0]);
    expect(area(q)).toBeCloseTo(6, 12);
    const ps = [0, 1, 2, 3].map((i) => get(q.positions, i));
    expect(ps.map((p) => p[2])).toEqual([0, 0, 0, 0]);
    expect(new Set(ps.map((p) => p[0]))).toEqual(new Set([-1, 1]));
    expect(new Set(ps.map((p) => p[1]))).toEqual(new Set([-1.5, 1.5]));
    expect(ps.reduce((s, p) => s + p[0] + p[1], 0)).toBe(0);
    for (let i = 0; i < 4; i++) expect(get(q.colors, i)).toEqual([0, 1, 0]);
  });
});

describe('axisTriad', () => {
  const L = 2, T = 0.1;
  const m = axisTriad(L, T);

  test('three boxes: 72 vertices, 108 indices', () => {
    expect(nVerts(m)).toBe(72);
    expect(m.indices.length).toBe(108);
    expectConsistentArrays(m);
  });

  test.each([[0, 'X', 0], [1, 'Y', 1], [2, 'Z', 2]])('bar %i (%s): dominant colour channel and extents', (bar, _name, axis) => {
    let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = bar * 24; i < bar * 24 + 24; i++) {
      const c = get(m.colors, i);
      const others = c.filter((_, k) => k !== axis);
      expect(c[axis]).toBeGreaterThan(Math.max(...others) + 0.3);
      const p = get(m.positions, i);
      lo = lo.map((v, k) => Math.min(v, p[k]));
      hi = hi.map((v, k) => Math.max(v, p[k]));
    }
    for (let k = 0; k < 3; k++) {
      if (k === axis) {
        expect(lo[k]).toBe(0);
        expect(hi[k]).toBeCloseTo(L, 6);
      } else {
        expect(lo[k]).toBeCloseTo(-T / 2, 6);
        expect(hi[k]).toBeCloseTo(T / 2, 6);
      }
    }
    // This bar's triangles only reference this bar's vertices.
    for (const t of triangles(m).slice(bar * 12, bar * 12 + 12)) for (const i of t) expect(Math.floor(i / 24)).toBe(bar);
  });
});

describe('merge', () => {
  test('concatenates attributes and offsets indices', () => {
    const a = quad(1, 1, [1, 0, 0]);
    const b = box([0, 0, 0], [1, 2, 3], [0, 0, 1]);
    const c = quad(4, 4, [0, 1, 0]);
    const m = merge([a, b, c]);
    expect(nVerts(m)).toBe(4 + 24 + 4);
    expect(m.indices.length).toBe(6 + 36 + 6);
    expectConsistentArrays(m);
    expect(Array.from(m.positions)).toEqual([...a.positions, ...b.positions, ...c.positions]);
    expect(Array.from(m.colors)).toEqual([...a.colors, ...b.colors, ...c.colors]);
    expect(Array.from(m.normals)).toEqual([...a.normals, ...b.normals, ...c.normals]);
    expect(Array.from(m.indices)).toEqual([...a.indices, ...Array.from(b.indices, (i) => i + 4), ...Array.from(c.indices, (i) => i + 28)]);
    // Geometry is preserved: the areas add up.
    expect(area(m)).toBeCloseTo(area(a) + area(b) + area(c), 9);
  });

  test('empty list gives an empty mesh', () => {
    const m = merge([]);
    expect([m.positions.length, m.colors.length, m.normals.length, m.indices.length]).toEqual([0, 0, 0, 0]);
  });

  const big = (nv: number): ColoredMesh => ({
    positions: new Float32Array(nv * 3), colors: new Float32Array(nv * 3), normals: new Float32Array(nv * 3), indices: new Uint16Array([0, 1, 2]),
  });

  test('rejects more than 65535 vertices', () => {
    expect(() => merge([big(40000), big(25536)])).toThrow(/65536 vertices/);
    expect(() => merge([big(70000)])).toThrow(/16-bit/);
  });

  test('accepts 65535 vertices, with the last index in range', () => {
    const one: ColoredMesh = { ...big(1), indices: new Uint16Array([0, 0, 0]) };
    const m = merge([big(65534), one]);
    expect(nVerts(m)).toBe(65535);
    expect(Array.from(m.indices)).toEqual([0, 1, 2, 65534, 65534, 65534]);
  });
});
