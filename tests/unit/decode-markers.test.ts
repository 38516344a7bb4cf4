import { describe, expect, test } from 'vitest';
import { canonicalMapperFor, type CanonicalMapper } from '../../src/sources/decode/index';
import type { SceneUpdate } from '../../src/core/messages/index';
import { expectSame } from '../fixtures/mcap/compare';

// Marker semantics that the round-trip fixture does not cover: folding order inside one
// array, list types, pose-only arrows, and the failure cases.

const mapper = (name: string) => canonicalMapperFor(name, '/markers') as CanonicalMapper;
const markerArray = mapper('visualization_msgs/msg/MarkerArray');
const single = mapper('visualization_msgs/msg/Marker');
const IDENTITY = { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } };
const red = { r: 1, g: 0, b: 0, a: 1 };

const m = (fields: object) => ({
  header: { stamp: { sec: 1, nanosec: 0 }, frame_id: 'map' }, ns: 'n', id: 1, type: 1, action: 0, pose: IDENTITY,
  scale: { x: 1, y: 2, z: 3 }, color: red, lifetime: { sec: 0, nanosec: 0 }, points: [], colors: [], ...fields,
});

describe('markers to scene entities', () => {
  test('a DELETE after an ADD of the same marker in one array removes it; later ADDs replace earlier ones', () => {
    const u = markerArray({ markers: [m({ id: 1 }), m({ id: 2 }), m({ id: 1, action: 2 }), m({ id: 2, type: 2 })] }) as SceneUpdate;
    expect(u.entities.map((e) => [e.id, e.cubes.length, e.spheres.length])).toEqual([['n:2', 0, 1]]);
    expect(u.deletions).toEqual([{ stamp: 1_000_000_000n, type: 'matching-id', id: 'n:1' }]);
  });

  test('a DELETEALL drops what came before it in the same array', () => {
    const u = markerArray({ markers: [m({ id: 1 }), m({ action: 3 }), m({ id: 5 })] }) as SceneUpdate;
    expect(u.entities.map((e) => e.id)).toEqual(['n:5']);
    expect(u.deletions.map((d) => d.type)).toEqual(['all']);
  });

  test('an arrow given by pose uses RViz proportions', () => {
    const u = single(m({ type: 0, scale: { x: 2, y: 0.1, z: 0.1 } })) as SceneUpdate;
    expectSame(u.entities[0].arrows, [{ pose: IDENTITY, shaftLength: 1.54, shaftDiameter: 0.1, headLength: 0.46, headDiameter: 0.2, color: red }]);
  });

  test('CUBE_LIST and POINTS give one primitive per point with per-point colours; cylinders keep full scale', () => {
    const blue = { r: 0, g: 0, b: 1, a: 1 };
    const cubes = single(m({ type: 6, scale: { x: 0.5, y: 0.5, z: 0.5 }, points: [{ x: 1, y: 2, z: 3 }, { x: -1, y: 0, z: 0 }], colors: [blue, red] })) as SceneUpdate;
    expectSame(cubes.entities[0].cubes, [
      { pose: { position: { x: 1, y: 2, z: 3 }, orientation: IDENTITY.orientation }, size: { x: 0.5, y: 0.5, z: 0.5 }, color: blue },
      { pose: { position: { x: -1, y: 0, z: 0 }, orientation: IDENTITY.orientation }, size: { x: 0.5, y: 0.5, z: 0.5 }, color: red },
    ]);
    const points = single(m({ type: 8, scale: { x: 0.1, y: 0.2, z: 0 }, points: [{ x: 0, y: 0, z: 1 }] })) as SceneUpdate;
    expectSame(points.entities[0].spheres, [{ pose: { position: { x: 0, y: 0, z: 1 }, orientation: IDENTITY.orientation }, size: { x: 0.1, y: 0.2, z: 0.1 }, color: red }]);
    const cyl = single(m({ type: 3 })) as SceneUpdate;
    expectSame(cyl.entities[0].cylinders, [{ pose: IDENTITY, size: { x: 1, y: 2, z: 3 }, bottomScale: 1, topScale: 1, color: red }]);
  });

  test('LINE_LIST and TRIANGLE_LIST keep vertex colours only when there is one per point', () => {
    const pts = [{ x: 0, y: 0, z: 0 }, { x: 1, y: 0, z: 0 }];
    const lines = single(m({ type: 5, scale: { x: 0.02, y: 0, z: 0 }, points: pts, colors: [red] })) as SceneUpdate;
    expect(lines.entities[0].lines[0]).toMatchObject({ type: 'list', thickness: 0.02, colors: [] });
    const tris = single(m({ type: 11, points: [...pts, { x: 0, y: 1, z: 0 }], colors: [red, red, red] })) as SceneUpdate;
    expect(tris.entities[0].triangles[0].colors).toHaveLength(3);
  });

  test('unknown marker types and actions are errors, not guesses', () => {
    expect(() => single(m({ type: 42 }))).toThrow('unknown marker type 42');
    expect(() => single(m({ action: 7 }))).toThrow('unknown marker action 7');
  });
});
