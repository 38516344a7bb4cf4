// Rays against the city: the flat ground (z = 0) and every building as a prism (vertical walls
// from min_height to height, a flat roof, and a floor slab when it floats), exactly the solids
// the tileset extrudes. A uniform 2D grid of CELL_M cells lists the walls and footprints that
// touch each cell; a ray walks the cells it crosses in order (Amanatides & Woo) and stops as soon
// as its nearest hit lies before the cell it is in ends. Mailboxes keep a wall or footprint
// that spans several cells from being tested twice by one ray.

import { pointInRing } from '../demo-tiles/rings.js';
import type { Solid } from './world.js';

export const enum Surface { Miss = 0, Ground = 1, Wall = 2, Roof = 3 }

export interface Hit {
  surface: Surface;
  /** Distance along the (unit) ray, metres. */
  t: number;
  /** Cosine between the ray and the surface normal (for intensity). */
  cosine: number;
}

export interface Bounds { minX: number; minY: number; maxX: number; maxY: number }

const CELL_M = 4;
const EPS = 1e-6;

/** Cell lists in compressed form: items of cell c are items[offsets[c] .. offsets[c + 1]). */
interface CellLists { offsets: Int32Array; items: Int32Array }

export class RayCaster {
  readonly solids: Solid[];
  private readonly nx: number;
  private readonly ny: number;
  // Walls: a, b (xy), z range, unit normal (xy).
  private readonly walls: Float64Array;
  private readonly wallCells: CellLists;
  private readonly solidCells: CellLists;
  private readonly wallMark: Int32Array;
  private readonly solidMark: Int32Array;
  private ray = 0;

  constructor(solids: readonly Solid[], readonly bounds: Bounds) {
    this.solids = solids.filter((s) => s.maxX >= bounds.minX && s.minX <= bounds.maxX && s.maxY >= bounds.minY && s.minY <= bounds.maxY);
    this.nx = Math.ceil((bounds.maxX - bounds.minX) / CELL_M);
    this.ny = Math.ceil((bounds.maxY - bounds.minY) / CELL_M);
    const walls: number[] = [];
    const wallBoxes: Bounds[] = [];
    for (const s of this.solids) {
      for (const ring of s.rings) {
        for (let i = 0; i < ring.length; i++) {
          const a = ring[i], b = ring[(i + 1) % ring.length];
          const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
          if (len < 1e-6) continue;
          walls.push(a[0], a[1], b[0], b[1], s.minHeight, s.height, (b[1] - a[1]) / len, -(b[0] - a[0]) / len);
          wallBoxes.push({ minX: Math.min(a[0], b[0]), minY: Math.min(a[1], b[1]), maxX: Math.max(a[0], b[0]), maxY: Math.max(a[1], b[1]) });
        }
      }
    }
    this.walls = Float64Array.from(walls);
    this.wallCells = this.lists(wallBoxes);
    this.solidCells = this.lists(this.solids);
    this.wallMark = new Int32Array(wallBoxes.length).fill(-1);
    this.solidMark = new Int32Array(this.solids.length).fill(-1);
  }

  /** Which cells each box touches, as compressed lists (box order kept inside a cell). */
  private lists(boxes: readonly Bounds[]): CellLists {
    const { minX, minY } = this.bounds;
    const cell = (v: number, lo: number, n: number) => Math.min(n - 1, Math.max(0, Math.floor((v - lo) / CELL_M)));
    const ranges = boxes.map((b) => [cell(b.minX, minX, this.nx), cell(b.maxX, minX, this.nx), cell(b.minY, minY, this.ny), cell(b.maxY, minY, this.ny)]);
    const counts = new Int32Array(this.nx * this.ny + 1);
    for (const [x0, x1, y0, y1] of ranges) for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) counts[y * this.nx + x + 1]++;
    for (let i = 1; i < counts.length; i++) counts[i] += counts[i - 1];
    const fill = counts.slice(0, -1);
    const items = new Int32Array(counts[counts.length - 1]);
    ranges.forEach(([x0, x1, y0, y1], k) => {
      for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) items[fill[y * this.nx + x]++] = k;
    });
    return { offsets: counts, items };
  }

  /** Nearest hit of the unit ray o + t·d with t in (0, maxRange]; writes into `out`. */
  cast(ox: number, oy: number, oz: number, dx: number, dy: number, dz: number, maxRange: number, out: Hit): Hit {
    const ray = ++this.ray;
    const ground = dz < 0 ? -oz / dz : Infinity;
    let best = Math.min(maxRange, ground);
    out.surface = ground <= maxRange ? Surface.Ground : Surface.Miss;
    out.t = best;
    out.cosine = Math.abs(dz);

    const { minX, minY } = this.bounds;
    let cx = Math.floor((ox - minX) / CELL_M), cy = Math.floor((oy - minY) / CELL_M);
    if (cx < 0 || cy < 0 || cx >= this.nx || cy >= this.ny) throw new Error(`ray origin (${ox.toFixed(1)}, ${oy.toFixed(1)}) is outside the ray-cast area`);
    const stepX = dx > 0 ? 1 : -1, stepY = dy > 0 ? 1 : -1;
    const deltaX = dx !== 0 ? CELL_M / Math.abs(dx) : Infinity, deltaY = dy !== 0 ? CELL_M / Math.abs(dy) : Infinity;
    let nextX = dx !== 0 ? (minX + (cx + (dx > 0 ? 1 : 0)) * CELL_M - ox) / dx : Infinity;
    let nextY = dy !== 0 ? (minY + (cy + (dy > 0 ? 1 : 0)) * CELL_M - oy) / dy : Infinity;

    for (;;) {
      const c = cy * this.nx + cx;
      best = this.castWalls(c, ray, ox, oy, oz, dx, dy, dz, best, out);
      best = this.castCaps(c, ray, ox, oy, oz, dx, dy, dz, best, out);
      const exit = Math.min(nextX, nextY);
      if (best <= exit) return out;
      if (nextX < nextY) { cx += stepX; nextX += deltaX; } else { cy += stepY; nextY += deltaY; }
      if (cx < 0 || cy < 0 || cx >= this.nx || cy >= this.ny) return out;
    }
  }

  private castWalls(c: number, ray: number, ox: number, oy: number, oz: number, dx: number, dy: number, dz: number, best: number, out: Hit): number {
    const w = this.walls, { offsets, items } = this.wallCells;
    for (let k = offsets[c]; k < offsets[c + 1]; k++) {
      const i = items[k];
      if (this.wallMark[i] === ray) continue;
      this.wallMark[i] = ray;
      const o = i * 8;
      const ax = w[o], ay = w[o + 1], ex = w[o + 2] - ax, ey = w[o + 3] - ay;
      const denom = dx * ey - dy * ex;
      if (denom === 0) continue;
      const qx = ax - ox, qy = ay - oy;
      const t = (qx * ey - qy * ex) / denom;
      if (!(t > EPS && t < best)) continue;
      const u = (qx * dy - qy * dx) / denom;
      if (u < 0 || u > 1) continue;
      const z = oz + t * dz;
      if (z < w[o + 4] || z > w[o + 5]) continue;
      best = t;
      out.t = t; out.surface = Surface.Wall; out.cosine = Math.abs(dx * w[o + 6] + dy * w[o + 7]);
    }
    return best;
  }

  private castCaps(c: number, ray: number, ox: number, oy: number, oz: number, dx: number, dy: number, dz: number, best: number, out: Hit): number {
    if (dz === 0) return best;
    const { offsets, items } = this.solidCells;
    for (let k = offsets[c]; k < offsets[c + 1]; k++) {
      const i = items[k];
      if (this.solidMark[i] === ray) continue;
      this.solidMark[i] = ray;
      const s = this.solids[i];
      for (const z of s.minHeight > 0 ? [s.height, s.minHeight] : [s.height]) {
        const t = (z - oz) / dz;
        if (!(t > EPS && t < best)) continue;
        const px = ox + t * dx, py = oy + t * dy;
        if (px < s.minX || px > s.maxX || py < s.minY || py > s.maxY || !insideFootprint(s, px, py)) continue;
        best = t;
        out.t = t; out.surface = Surface.Roof; out.cosine = Math.abs(dz);
      }
    }
    return best;
  }
}

/** Inside the outer ring and outside every hole. */
export function insideFootprint(s: Solid, x: number, y: number): boolean {
  const p: [number, number] = [x, y];
  if (!pointInRing(p, s.rings[0])) return false;
  for (let h = 1; h < s.rings.length; h++) if (pointInRing(p, s.rings[h])) return false;
  return true;
}
