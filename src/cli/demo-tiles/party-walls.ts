// Party walls: in a city block neighbouring buildings share nodes, so one building's wall a->b is
// the other's b->a. The shared stretch between the ground and the lower roof is inside the block
// and never seen; leaving it out saves a third of the facade triangles and the z-fighting of two
// coincident walls. Only buildings of one tile's content are matched, because a tile's
// neighbours may be drawn at another level of detail (or not at all) next to it.

import type { Vec2 } from './local-frame.js';
import type { Ring } from './rings.js';

export type Interval = [number, number];

const key = (a: Vec2, b: Vec2) => `${a[0]},${a[1]}>${b[0]},${b[1]}`;

export class PartyWalls {
  private readonly edges = new Map<string, Interval[]>();

  /** Registers every directed edge of a building's rings with its vertical extent. */
  add(rings: readonly Ring[], minHeight: number, height: number): void {
    for (const ring of rings) {
      for (let i = 0; i < ring.length; i++) {
        const k = key(ring[i], ring[(i + 1) % ring.length]);
        const list = this.edges.get(k);
        if (list) list.push([minHeight, height]); else this.edges.set(k, [[minHeight, height]]);
      }
    }
  }

  /** Height ranges of the wall a->b, between z0 and z1, that no neighbour's wall b->a covers. */
  visible(a: Vec2, b: Vec2, z0: number, z1: number): Interval[] {
    return subtract([z0, z1], this.edges.get(key(b, a)) ?? []);
  }
}

/** [z0, z1] minus the union of `cover`, as sorted disjoint intervals (slivers < 1 cm dropped). */
export function subtract(span: Interval, cover: readonly Interval[]): Interval[] {
  let out: Interval[] = [span];
  for (const [c0, c1] of cover) {
    const next: Interval[] = [];
    for (const [s0, s1] of out) {
      if (c1 <= s0 || c0 >= s1) { next.push([s0, s1]); continue; }
      if (c0 > s0) next.push([s0, c0]);
      if (c1 < s1) next.push([c1, s1]);
    }
    out = next;
  }
  return out.filter(([s0, s1]) => s1 - s0 >= 0.01);
}
