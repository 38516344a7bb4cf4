import { readFileSync } from 'node:fs';
import { parse } from '@loaders.gl/core';
import { Tiles3DLoader } from '@loaders.gl/3d-tiles';
import { Matrix4 } from '@math.gl/core';
import { describe, expect, test } from 'vitest';
import { geometryFromContent } from '../../src/sources/tiles/gltf-geometry';
import { b3dm, cmpt, i3dm } from '../support/tile-formats';

// Instanced (i3dm) and composite (cmpt) tiles, built byte by byte and decoded by loaders.gl.
// The model is the BoundingBoxTests box whose z-up extent is (0,0,0)–(1,1,2) by its folder name.

const glb = readFileSync('/work/shared/data/3d-tiles-samples/1.1/BoundingBoxTests/0_0_0-1_1_2/0_0_0-1_1_2.glb');
const options = { worker: false, '3d-tiles': { loadGLTF: true }, gltf: { loadImages: false } } as never;

function aabb(p: Float32Array): number[][] {
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) for (let c = 0; c < 3; c++) {
    min[c] = Math.min(min[c], p[i + c]);
    max[c] = Math.max(max[c], p[i + c]);
  }
  return [min, max];
}

const close = (a: number[][], b: number[][]) => a.flat().forEach((v, i) => expect(v).toBeCloseTo(b.flat()[i], 5));

describe('i3dm and cmpt tiles', () => {
  test('i3dm: every instance is the model at its position, after the RTC centre', async () => {
    const content = (await parse(i3dm(glb, [[10, 0, 0], [0, 20, 0]], [100, 0, 0]), Tiles3DLoader, options)) as Record<string, unknown>;
    // What loaders.gl sets before handing a tile over: tile transform (identity) · RTC · y-up → z-up.
    const model = new Matrix4().translate([100, 0, 0]).rotateX(Math.PI / 2);
    const g = geometryFromContent({ ...content, cartesianModelMatrix: model } as never, [0, 0, 0]);
    expect(g.primitives).toHaveLength(2);
    close(aabb(g.primitives[0].positions), [[110, 0, 0], [111, 1, 2]]);
    close(aabb(g.primitives[1].positions), [[100, 20, 0], [101, 21, 2]]);
  });

  test('cmpt: a b3dm with its RTC centre and an i3dm, each placed under the outer tile', async () => {
    const content = (await parse(cmpt([b3dm(glb, [5, 0, 0]), i3dm(glb, [[1, 2, 3]])]), Tiles3DLoader, options)) as Record<string, unknown>;
    const g = geometryFromContent({ ...content, cartesianModelMatrix: new Matrix4() } as never, [0, 0, 0]);
    expect(g.primitives).toHaveLength(2);
    close(aabb(g.primitives[0].positions), [[5, 0, 0], [6, 1, 2]]);
    close(aabb(g.primitives[1].positions), [[1, 2, 3], [2, 3, 5]]);
  });
});
