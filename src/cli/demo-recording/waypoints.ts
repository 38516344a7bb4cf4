// What /markers shows, once a second: a cube and a street-name label at each junction ahead of
// the robot (lifetime 1.5 s, so a passed waypoint disappears), a goal marker at the stopping
// point, and a breadcrumb trail of small cubes at the robot's past positions that expire after
// 10 s. Colours are exact in float32, so every encoding carries the same numbers.

import type { Route } from './route.js';
import type { SmoothPath } from './smooth-path.js';
import type { MotionState } from './motion.js';
import type { PoseMsg, XYZ } from './frames.js';

export interface Rgba { r: number; g: number; b: number; a: number }

export interface MarkerItem {
  ns: string;
  id: number;
  kind: 'cube' | 'text';
  pose: PoseMsg;
  /** Cube size; for text, z is the font height. */
  scale: XYZ;
  color: Rgba;
  text: string;
  lifetimeNs: bigint;
}

interface Waypoint { s: number; x: number; y: number; label: string; goal: boolean }

const WAYPOINT = { r: 0.25, g: 0.5, b: 1, a: 0.875 };
const GOAL = { r: 0.25, g: 0.75, b: 0.25, a: 0.875 };
const TRAIL = { r: 1, g: 0.5, b: 0, a: 0.5 };
const LABEL = { r: 1, g: 1, b: 1, a: 1 };
const AHEAD_M = 150;

const flat = (x: number, y: number, z: number): PoseMsg => ({ position: { x, y, z }, orientation: { x: 0, y: 0, z: 0, w: 1 } });

/** Junctions where the street name changes, and the point where the drive stops. */
export function waypoints(route: Route, path: SmoothPath, stopS: number): Waypoint[] {
  const out: Waypoint[] = [];
  for (let i = 1; i < route.points.length - 1; i++) {
    if (route.names[i] === route.names[i - 1]) continue;
    const piece = path.pieces.find((p) => p.segment === i);
    if (!piece || piece.start > stopS) continue;
    out.push({ s: piece.start, x: route.points[i][0], y: route.points[i][1], label: route.names[i], goal: false });
  }
  const end = path.at(stopS);
  out.push({ s: stopS, x: end.x, y: end.y, label: 'goal', goal: true });
  return out;
}

export function markersAt(second: number, state: MotionState, points: readonly Waypoint[]): MarkerItem[] {
  const items: MarkerItem[] = [];
  points.forEach((w, i) => {
    if (w.s < state.s || w.s > state.s + AHEAD_M) return;
    const lifetimeNs = 1_500_000_000n;
    items.push({ ns: 'waypoints', id: i, kind: 'cube', pose: flat(w.x, w.y, 0.25), scale: { x: 0.5, y: 0.5, z: 0.5 }, color: w.goal ? GOAL : WAYPOINT, text: '', lifetimeNs });
    items.push({ ns: 'labels', id: i, kind: 'text', pose: flat(w.x, w.y, 1.25), scale: { x: 0, y: 0, z: 0.5 }, color: LABEL, text: w.label, lifetimeNs });
  });
  items.push({ ns: 'trail', id: second, kind: 'cube', pose: flat(state.x, state.y, 0.05), scale: { x: 0.2, y: 0.2, z: 0.1 }, color: TRAIL, text: '', lifetimeNs: 10_000_000_000n });
  return items;
}
