import { describe, expect, it } from 'vitest';
import { MeshPart } from '../../src/cli/demo-tiles/mesh.js';
import { addWalls, extrudePrism, type Prism } from '../../src/cli/demo-tiles/extrude.js';
import { PartyWalls, subtract } from '../../src/cli/demo-tiles/party-walls.js';
import { orient, pointInRing, type Ring } from '../../src/cli/demo-tiles/rings.js';
import { FACADE_BAY_M } from '../../src/cli/demo-tiles/textures.js';

// An L-shaped block (counter-clockwise) with a square courtyard (clockwise).
const L: Ring = [[0, 0], [30, 0], [30, 12], [12, 12], [12, 25], [0, 25]];
const COURT: Ring = orient([[3, 3], [8, 3], [8, 8], [3, 8]], false);
const prism = (minHeight: number, height = 17): Prism => ({ polygon: { outer: L, holes: [COURT] }, minHeight, height, floorHeight: 3.4 });

function build(p: Prism) {
  const walls = new MeshPart(), roof = new MeshPart();
  extrudePrism(walls, roof, p, 8);
  return { walls, roof };
}

type V3 = [number, number, number];
const pos = (m: MeshPart, i: number): V3 => [m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]];
const key = (p: V3) => p.map((x) => x.toFixed(6)).join(',');

/** Directed edge multiset over welded positions, from all triangles of all parts. */
function edges(parts: MeshPart[]): Map<string, number> {
  const e = new Map<string, number>();
  for (const m of parts) {
    for (let t = 0; t < m.indices.length; t += 3) {
      const k = [0, 1, 2].map((j) => key(pos(m, m.indices[t + j])));
      for (let j = 0; j < 3; j++) {
        const id = `${k[j]}>${k[(j + 1) % 3]}`;
        e.set(id, (e.get(id) ?? 0) + 1);
      }
    }
  }
  return e;
}

function inSolid(p: V3, pr: Prism): boolean {
  const q: [number, number] = [p[0], p[1]];
  return p[2] > pr.minHeight && p[2] < pr.height && pointInRing(q, pr.polygon.outer) && !pr.polygon.holes.some((h) => pointInRing(q, h));
}

describe('extruded footprint', () => {
  it('is closed when it floats: every edge is met once in each direction', () => {
    const { walls, roof } = build(prism(6));
    const e = edges([walls, roof]);
    // Walls are split at the ring vertices, so weld T-junction-free: walls and slabs share ring vertices only.
    for (const [id, n] of e) {
      const [a, b] = id.split('>');
      expect(n, id).toBe(1);
      expect(e.get(`${b}>${a}`), `reverse of ${id}`).toBe(1);
    }
  });

  it('is open only along its base when it stands on the ground', () => {
    const { walls, roof } = build(prism(0));
    const open = [...edges([walls, roof]).keys()].filter((id) => {
      const [a, b] = id.split('>');
      return !edges([walls, roof]).has(`${b}>${a}`);
    });
    expect(open.length).toBe(L.length + COURT.length);
    for (const id of open) for (const p of id.split('>')) expect(Number(p.split(',')[2])).toBe(0);
  });

  it('winds every face counter-clockwise from outside, matching its stored normal', () => {
    const pr = prism(6);
    const { walls, roof } = build(pr);
    for (const m of [walls, roof]) {
      for (let t = 0; t < m.indices.length; t += 3) {
        const [a, b, c] = [0, 1, 2].map((j) => pos(m, m.indices[t + j]));
        const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        const len = Math.hypot(n[0], n[1], n[2]);
        const i = m.indices[t];
        const stored = [m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]];
        expect((n[0] * stored[0] + n[1] * stored[1] + n[2] * stored[2]) / len).toBeCloseTo(1, 9);
        // A step along the normal leaves the solid, a step against it enters it.
        const ctr: V3 = [(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3];
        const step = (s: number): V3 => [ctr[0] + s * stored[0], ctr[1] + s * stored[1], ctr[2] + s * stored[2]];
        expect(inSolid(step(0.05), pr)).toBe(false);
        expect(inSolid(step(-0.05), pr)).toBe(true);
      }
    }
  });

  it('has wall UVs in metres: whole ~3 m bays along, one repeat per storey up', () => {
    const p = prism(0);
    const walls = new MeshPart();
    addWalls(walls, p);
    for (let q = 0; q < walls.vertexCount; q += 4) {
      // Quad vertices: a bottom, b bottom, b top, a top.
      const [ab, bb, , at] = [0, 1, 2, 3].map((k) => q + k);
      const len = Math.hypot(walls.positions[3 * bb] - walls.positions[3 * ab], walls.positions[3 * bb + 1] - walls.positions[3 * ab + 1]);
      const du = walls.uvs[2 * bb] - walls.uvs[2 * ab];
      expect(Number.isInteger(du)).toBe(true);
      expect(Math.abs(len / du - FACADE_BAY_M)).toBeLessThanOrEqual(FACADE_BAY_M / 2 + 1e-9);
      const dz = walls.positions[3 * at + 2] - walls.positions[3 * ab + 2];
      const dv = walls.uvs[2 * at + 1] - walls.uvs[2 * ab + 1];
      expect(-dv * p.floorHeight).toBeCloseTo(dz, 9);
      // Storeys count from the ground: v = -height / storey height.
      expect(walls.uvs[2 * ab + 1]).toBeCloseTo(-walls.positions[3 * ab + 2] / p.floorHeight, 9);
    }
  });

  it('has roof UVs in metres of the texture period', () => {
    const { roof } = build(prism(0));
    for (let i = 0; i < roof.vertexCount; i++) {
      expect(roof.uvs[2 * i] * 8).toBeCloseTo(roof.positions[3 * i], 9);
      expect(-roof.uvs[2 * i + 1] * 8).toBeCloseTo(roof.positions[3 * i + 1], 9);
    }
  });

  it('roof triangles cover the footprint minus the courtyard exactly', () => {
    const { roof } = build(prism(0));
    let area = 0;
    for (let t = 0; t < roof.indices.length; t += 3) {
      const [a, b, c] = [0, 1, 2].map((j) => pos(roof, roof.indices[t + j]));
      area += ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    }
    expect(area).toBeCloseTo(30 * 12 + 12 * 13 - 25, 6);
  });
});

describe('party walls', () => {
  it('subtracts covered height ranges', () => {
    expect(subtract([0, 20], [[0, 12]])).toEqual([[12, 20]]);
    expect(subtract([0, 20], [[5, 8], [0, 20]])).toEqual([]);
    expect(subtract([0, 20], [[5, 8]])).toEqual([[0, 5], [8, 20]]);
  });

  it('keeps only the part of a shared wall above the lower neighbour', () => {
    const a: Ring = [[0, 0], [10, 0], [10, 10], [0, 10]];
    const b: Ring = [[10, 0], [20, 0], [20, 10], [10, 10]];
    const party = new PartyWalls();
    party.add([a], 0, 21);
    party.add([b], 0, 12);
    const walls = new MeshPart();
    addWalls(walls, { polygon: { outer: a, holes: [] }, minHeight: 0, height: 21, floorHeight: 3 }, party);
    const onShared: number[] = [];
    // The shared wall is the one facing east.
    for (let i = 0; i < walls.vertexCount; i++) if (walls.normals[3 * i] === 1) onShared.push(walls.positions[3 * i + 2]);
    expect(Math.min(...onShared)).toBe(12);
    expect(Math.max(...onShared)).toBe(21);
    // The lower building's wall on that side is entirely hidden.
    const low = new MeshPart();
    addWalls(low, { polygon: { outer: b, holes: [] }, minHeight: 0, height: 12, floorHeight: 3 }, party);
    expect(low.vertexCount).toBe(3 * 4);
  });
});
