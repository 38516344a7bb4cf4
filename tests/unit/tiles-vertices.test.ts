import { describe, expect, test } from 'vitest';
import type { TilePrimitive } from '../../src/core/tiles/tile-geometry';
import { TILE_VERTEX_STRIDE, interleave } from '../../src/layers/tiles/tile-vertices';

// Documented layout (36 bytes): position f32×3 @0, normal f32×3 @12, uv f32×2 @24, colour unorm8×4 @32.

function prim(p: Partial<TilePrimitive> & { positions: Float32Array }): TilePrimitive {
  return {
    topology: 'triangle-list', normals: null, uvs: null, colors: null, indices: null,
    baseColor: [1, 1, 1, 1], texture: null, doubleSided: false, ...p,
  };
}

interface Vertex { pos: number[]; normal: number[]; uv: number[]; rgba: number[] }

function readVertex(buf: ArrayBuffer, i: number): Vertex {
  const dv = new DataView(buf);
  const o = i * 36;
  const f = (b: number) => dv.getFloat32(o + b, true);
  return {
    pos: [f(0), f(4), f(8)],
    normal: [f(12), f(16), f(20)],
    uv: [f(24), f(28)],
    rgba: [dv.getUint8(o + 32), dv.getUint8(o + 33), dv.getUint8(o + 34), dv.getUint8(o + 35)],
  };
}

function closeTo(actual: number[], expected: number[], digits = 6): void {
  expect(actual.length).toBe(expected.length);
  expected.forEach((e, k) => expect(actual[k]).toBeCloseTo(e, digits));
}

describe('interleave', () => {
  test('stride is 36 and every field sits at its documented offset', () => {
    const p = prim({
      positions: new Float32Array([1.5, -2.25, 3, 10, 20, 30]),
      normals: new Float32Array([0, 0, 1, 0.6, 0.8, 0]),
      uvs: new Float32Array([0.25, 0.75, 1, 0]),
      colors: new Float32Array([1, 0.5, 0, 1, 0.2, 0.4, 0.6, 0.8]),
    });
    const il = interleave(p);
    expect(TILE_VERTEX_STRIDE).toBe(36);
    expect(il.vertexCount).toBe(2);
    expect(il.vertices.byteLength).toBe(72);
    const v0 = readVertex(il.vertices, 0);
    const v1 = readVertex(il.vertices, 1);
    closeTo(v0.pos, [1.5, -2.25, 3], 7);
    closeTo(v1.pos, [10, 20, 30], 7);
    closeTo(v0.normal, [0, 0, 1], 7);
    closeTo(v1.normal, [0.6, 0.8, 0], 7);
    closeTo(v0.uv, [0.25, 0.75], 7);
    closeTo(v1.uv, [1, 0], 7);
    // unorm8: round(c · 255): 0.5 → 127.5 → 128, 0.2 → 51, 0.4 → 102, 0.6 → 153, 0.8 → 204.
    expect(v0.rgba).toEqual([255, 128, 0, 255]);
    expect(v1.rgba).toEqual([51, 102, 153, 204]);
  });

  test('colours absent → 255 in all four bytes; out-of-range colours clamp', () => {
    const white = interleave(prim({ positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]) }));
    for (let i = 0; i < 3; i++) expect(readVertex(white.vertices, i).rgba).toEqual([255, 255, 255, 255]);
    const clamped = interleave(prim({ topology: 'point-list', positions: new Float32Array([0, 0, 0]), colors: new Float32Array([1.5, -0.2, 2, 0]) }));
    expect(readVertex(clamped.vertices, 0).rgba).toEqual([255, 0, 255, 0]);
  });

  test('uvs copied; absent uvs leave zeros', () => {
    const withUv = interleave(prim({ topology: 'point-list', positions: new Float32Array([0, 0, 0, 0, 0, 0]), uvs: new Float32Array([0.125, 0.875, 3.5, -1]) }));
    closeTo(readVertex(withUv.vertices, 0).uv, [0.125, 0.875], 7);
    closeTo(readVertex(withUv.vertices, 1).uv, [3.5, -1], 7);
    const noUv = interleave(prim({ topology: 'point-list', positions: new Float32Array([1, 2, 3]) }));
    expect(readVertex(noUv.vertices, 0).uv).toEqual([0, 0]);
  });

  test('computed face normal of a CCW triangle in the XY plane is +Z (and -Z when wound CW)', () => {
    const ccw = interleave(prim({ positions: new Float32Array([0, 0, 0, 2, 0, 0, 0, 3, 0]) }));
    for (let i = 0; i < 3; i++) closeTo(readVertex(ccw.vertices, i).normal, [0, 0, 1], 7);
    const cw = interleave(prim({ positions: new Float32Array([0, 0, 0, 0, 3, 0, 2, 0, 0]) }));
    for (let i = 0; i < 3; i++) closeTo(readVertex(cw.vertices, i).normal, [0, 0, -1], 7);
  });

  test('indexed: shared vertices get the area-weighted average of their faces', () => {
    // v0 = 0, v1 = x, v2 = y, v3 = 2z. Face A (0,1,2): cross = (0,0,1). Face B (0,3,1):
    // cross((0,0,2), (1,0,0)) = (0,2,0). Face C (0,2,3): cross((0,1,0), (0,0,2)) = (2,0,0).
    // v0 ∈ A,B,C → (2,2,1)/3; v1 ∈ A,B → (0,2,1)/√5; v2 ∈ A,C → (2,0,1)/√5; v3 ∈ B,C → (1,1,0)/√2.
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 2]);
    const indices = new Uint16Array([0, 2, 3, 0, 1, 2, 0, 3, 1]); // C, A, B
    const il = interleave(prim({ positions, indices }));
    expect(il.indices).toBe(indices);
    expect(il.vertexCount).toBe(4);
    const s5 = Math.sqrt(5);
    closeTo(readVertex(il.vertices, 0).normal, [2 / 3, 2 / 3, 1 / 3]);
    closeTo(readVertex(il.vertices, 1).normal, [0, 2 / s5, 1 / s5]);
    closeTo(readVertex(il.vertices, 2).normal, [2 / s5, 0, 1 / s5]);
    closeTo(readVertex(il.vertices, 3).normal, [Math.SQRT1_2, Math.SQRT1_2, 0]);
  });

  test('given normals are not recomputed; points without normals keep zero normals', () => {
    const given = interleave(prim({ positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]), normals: new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, -1]) }));
    closeTo(readVertex(given.vertices, 0).normal, [1, 0, 0], 7);
    closeTo(readVertex(given.vertices, 1).normal, [0, 1, 0], 7);
    closeTo(readVertex(given.vertices, 2).normal, [0, 0, -1], 7);
    const pts = interleave(prim({ topology: 'point-list', positions: new Float32Array([5, 6, 7]) }));
    expect(readVertex(pts.vertices, 0).normal).toEqual([0, 0, 0]);
    expect(pts.indices).toBeNull();
  });
});
