// The drive: seeded walks along the street graph from the street node nearest the scene centre,
// never visiting a node twice, never turning more than MAX_TURN_DEG at a node (no U-turns on the
// spot) and never leaving a circle around the centre, until long enough. Each walk is a
// depth-first search with seeded edge order, so a dead end backs up instead of failing. Of
// CANDIDATES walks the one that turns most within the part actually driven wins: a drive that
// goes round a corner shows more of the city (and of the heading smoothing) than a straight one.

import type { Vec2 } from '../demo-tiles/local-frame.js';
import { nearestNode, type StreetGraph } from './street-graph.js';
import type { Prng } from './prng.js';

export interface Route {
  /** Polyline vertices in map metres (OSM node positions). */
  points: Vec2[];
  /** OSM node ids of the vertices. */
  nodes: number[];
  /** Street name of each segment (points[i] -> points[i + 1]). */
  names: string[];
  length: number;
}

export interface RouteOptions {
  minLength: number;
  /** How much of the route is driven: only turns within it count. */
  drivenLength: number;
  /** Radius around the map origin the route stays inside, metres. */
  radius: number;
}

const MAX_TURN_DEG = 100;
const MAX_STEPS = 200_000;
const CANDIDATES = 16;

function turnDeg(a: Vec2, b: Vec2, c: Vec2): number {
  const h1 = Math.atan2(b[1] - a[1], b[0] - a[0]), h2 = Math.atan2(c[1] - b[1], c[0] - b[0]);
  let d = h2 - h1;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return Math.abs(d) * 180 / Math.PI;
}

function walk(g: StreetGraph, rng: Prng, opts: RouteOptions): Route {
  const start = nearestNode(g, [0, 0]);
  const pos = (n: number) => g.position.get(n)!;
  const nodes = [start], names: string[] = [], visited = new Set([start]);
  let length = 0, steps = 0;

  const dfs = (): boolean => {
    if (length >= opts.minLength) return true;
    if (++steps > MAX_STEPS) return false;
    const here = nodes[nodes.length - 1];
    const prev = nodes.length > 1 ? pos(nodes[nodes.length - 2]) : undefined;
    const options = rng.shuffle(g.edges.get(here) ?? []).filter((e) => {
      const p = pos(e.to);
      return !visited.has(e.to) && Math.hypot(p[0], p[1]) <= opts.radius && (!prev || turnDeg(prev, pos(here), p) <= MAX_TURN_DEG);
    });
    for (const e of options) {
      const d = Math.hypot(pos(e.to)[0] - pos(here)[0], pos(e.to)[1] - pos(here)[1]);
      nodes.push(e.to); names.push(e.name); visited.add(e.to); length += d;
      if (dfs()) return true;
      nodes.pop(); names.pop(); visited.delete(e.to); length -= d;
    }
    return false;
  };
  if (!dfs()) throw new Error(`no street route of ${opts.minLength} m within ${opts.radius} m of the centre`);
  return { points: nodes.map(pos), nodes, names, length };
}

/** Total turning (degrees) at the vertices within the first `length` metres. */
export function turning(route: Route, length: number): number {
  let s = 0, sum = 0;
  for (let i = 1; i < route.points.length - 1; i++) {
    const [a, b, c] = [route.points[i - 1], route.points[i], route.points[i + 1]];
    s += Math.hypot(b[0] - a[0], b[1] - a[1]);
    if (s > length) break;
    sum += turnDeg(a, b, c);
  }
  return sum;
}

export function findRoute(g: StreetGraph, rng: Prng, opts: RouteOptions): Route {
  let best = walk(g, rng, opts), bestTurn = turning(best, opts.drivenLength);
  for (let k = 1; k < CANDIDATES; k++) {
    const r = walk(g, rng, opts), turn = turning(r, opts.drivenLength);
    if (turn > bestTurn) { best = r; bestTurn = turn; }
  }
  return best;
}
