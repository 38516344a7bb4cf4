// tileset.json for the quadtree. Placement: the root's transform is the local ENU frame's
// ENU -> ECEF matrix times a translation to the root's centre; every other tile's transform is
// the translation from its parent's centre to its own. So each tile's frame is ENU metres
// centred on the tile, its GLB stores vertices relative to that centre (after glTF's y-up ->
// z-up rotation, see glb.ts) and its boxes are axis-aligned there.

import type { LocalFrame } from './local-frame.js';
import type { Bounds3, TileNode } from './quadtree.js';

export type Vec3 = [number, number, number];

/** Tile centres are kept to the millimetre so the JSON reads cleanly. */
const round3 = (v: number) => Math.round(v * 1000) / 1000;
/** Covers f32 rounding of positions (< 0.1 mm at a kilometre) and the rounding of the JSON. */
const PAD_M = 0.002;
const MIN_HALF_M = 0.01;

export const tileCentre = (b: Bounds3): Vec3 => [0, 1, 2].map((k) => round3((b.min[k] + b.max[k]) / 2)) as Vec3;

/** A 3D Tiles box (centre + three half-axes) around `b`, in the frame centred at `c`. */
export function boxAround(b: Bounds3, c: Vec3): number[] {
  const out: number[] = [];
  const half: number[] = [];
  for (let k = 0; k < 3; k++) {
    const mid = round3((b.min[k] + b.max[k]) / 2 - c[k]);
    const h = (b.max[k] - b.min[k]) / 2 + Math.abs((b.min[k] + b.max[k]) / 2 - c[k] - mid) + PAD_M;
    out.push(mid);
    half.push(Math.max(MIN_HALF_M, Math.ceil(h * 1000) / 1000));
  }
  return [...out, half[0], 0, 0, 0, half[1], 0, 0, 0, half[2]];
}

function translation(d: Vec3): number[] {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, d[0], d[1], d[2], 1];
}

/** ENU -> ECEF of the local frame, then a translation by `c` (ENU metres). Column-major. */
export function rootTransform(frame: LocalFrame, c: Vec3): number[] {
  const m = frame.enuToEcef;
  const t = frame.toEcef(c[0], c[1], c[2]);
  return [m[0], m[1], m[2], 0, m[4], m[5], m[6], 0, m[8], m[9], m[10], 0, t[0], t[1], t[2], 1];
}

export const tilePath = (n: TileNode) => `tiles/${n.level}-${n.x}-${n.y}.glb`;

export function tileJson(node: TileNode, frame: LocalFrame, parentCentre?: Vec3): object {
  const c = tileCentre(node.bounds);
  const transform = parentCentre
    ? translation([c[0] - parentCentre[0], c[1] - parentCentre[1], c[2] - parentCentre[2]])
    : rootTransform(frame, c);
  return {
    boundingVolume: { box: boxAround(node.bounds, c) },
    geometricError: Math.ceil(node.geometricError * 1000) / 1000, // rounded up: an error is a bound
    ...(parentCentre ? {} : { refine: 'REPLACE' }),
    transform,
    content: { uri: tilePath(node), boundingVolume: { box: boxAround(node.contentBounds, c) } },
    ...(node.children.length ? { children: node.children.map((ch) => tileJson(ch, frame, c)) } : {}),
  };
}
