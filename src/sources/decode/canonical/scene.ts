// foxglove.SceneUpdate to canonical scene entities (the same model, camelCased and typed).

import type { LineType, SceneEntity, SceneEntityDeletion, SceneUpdate } from '../../../core/messages/index.js';
import { bool, bytes, color, frameId, invalid, keyValues, list, num, numbers, obj, pose, str, time, vec3, type Obj } from './values.js';

const LINE_TYPES: LineType[] = ['strip', 'loop', 'list'];

const each = <T>(v: unknown, f: (o: Obj) => T): T[] => list(v).map((e) => f(obj(e)));

export function fromSceneEntity(e: Obj): SceneEntity {
  return {
    stamp: time(e.timestamp),
    frameId: frameId(e.frame_id),
    id: str(e.id),
    lifetime: time(e.lifetime),
    frameLocked: bool(e.frame_locked),
    metadata: keyValues(e.metadata),
    arrows: each(e.arrows, (a) => ({
      pose: pose(a.pose), shaftLength: num(a.shaft_length), shaftDiameter: num(a.shaft_diameter),
      headLength: num(a.head_length), headDiameter: num(a.head_diameter), color: color(a.color),
    })),
    cubes: each(e.cubes, (c) => ({ pose: pose(c.pose), size: vec3(c.size), color: color(c.color) })),
    spheres: each(e.spheres, (s) => ({ pose: pose(s.pose), size: vec3(s.size), color: color(s.color) })),
    cylinders: each(e.cylinders, (c) => ({
      pose: pose(c.pose), size: vec3(c.size), bottomScale: num(c.bottom_scale), topScale: num(c.top_scale), color: color(c.color),
    })),
    lines: each(e.lines, (l) => ({
      type: LINE_TYPES[num(l.type)] ?? invalid(`unknown line type ${num(l.type)}`),
      pose: pose(l.pose), thickness: num(l.thickness), scaleInvariant: bool(l.scale_invariant),
      points: list(l.points).map(vec3), color: color(l.color), colors: list(l.colors).map(color), indices: numbers(l.indices),
    })),
    triangles: each(e.triangles, (t) => ({
      pose: pose(t.pose), points: list(t.points).map(vec3), color: color(t.color),
      colors: list(t.colors).map(color), indices: numbers(t.indices),
    })),
    texts: each(e.texts, (t) => ({
      pose: pose(t.pose), billboard: bool(t.billboard), fontSize: num(t.font_size),
      scaleInvariant: bool(t.scale_invariant), color: color(t.color), text: str(t.text),
    })),
    models: each(e.models, (m) => ({
      pose: pose(m.pose), scale: vec3(m.scale), color: color(m.color), overrideColor: bool(m.override_color),
      url: str(m.url), mediaType: str(m.media_type), data: bytes(m.data),
    })),
  };
}

function fromDeletion(d: Obj): SceneEntityDeletion {
  const type = num(d.type);
  if (type !== 0 && type !== 1) invalid(`unknown deletion type ${type}`);
  return { stamp: time(d.timestamp), type: type === 1 ? 'all' : 'matching-id', id: str(d.id) };
}

export const sceneMappers = {
  'foxglove.SceneUpdate': (m: Obj): SceneUpdate => ({
    kind: 'scene-update', deletions: each(m.deletions, fromDeletion), entities: each(m.entities, fromSceneEntity),
  }),
};
