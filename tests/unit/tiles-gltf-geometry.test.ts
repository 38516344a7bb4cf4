import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { parse } from '@loaders.gl/core';
import { Tiles3DLoader } from '@loaders.gl/3d-tiles';
import { GLTFLoader, postProcessGLTF } from '@loaders.gl/gltf';
import { Matrix4, Vector3 } from '@math.gl/core';
import { describe, expect, test } from 'vitest';
import type { TileGeometry, TilePrimitive } from '../../src/core/tiles/tile-geometry';
import { UnsupportedTileContentError, geometryFromContent, type DecodedTileContent } from '../../src/sources/tiles/gltf-geometry';

// References: the BoundingBoxTests folder names (min/max corners in 3D Tiles z-up), the dragon
// tileset's root box and transform (tileset.json), math.gl matrices, and hand-computed points.

const SAMPLES = '/work/shared/data/3d-tiles-samples';
const Y_UP_TO_Z_UP = new Matrix4().rotateX(Math.PI / 2);

function arrayBufferOf(path: string): ArrayBuffer {
  const b = readFileSync(path);
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
}

/** A bare .glb as loaders.gl's post-processed glTF (what Tiles3DLoader hands on for glTF content). */
async function parseGlb(data: ArrayBuffer): Promise<DecodedTileContent['gltf']> {
  // loaders.gl 4.5 ignores `gltf.postProcess`; Tiles3DLoader calls postProcessGLTF itself.
  const raw = await parse(data, GLTFLoader, { worker: false, gltf: { loadImages: false, postProcess: true } } as never);
  return postProcessGLTF(raw) as unknown as DecodedTileContent['gltf'];
}

function aabb(g: TileGeometry): { min: number[]; max: number[] } {
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (const p of g.primitives) {
    for (let i = 0; i < p.positions.length; i += 3) {
      for (let k = 0; k < 3; k++) {
        const v = g.centre[k] + p.positions[i + k];
        min[k] = Math.min(min[k], v);
        max[k] = Math.max(max[k], v);
      }
    }
  }
  return { min, max };
}

function vertex(p: TilePrimitive, i: number): number[] {
  return [p.positions[i * 3], p.positions[i * 3 + 1], p.positions[i * 3 + 2]];
}

const sub = (a: number[], b: number[]) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: number[], b: number[]) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

function expectVec(actual: ArrayLike<number>, expected: ArrayLike<number>, digits = 6): void {
  for (let k = 0; k < expected.length; k++) expect(actual[k]).toBeCloseTo(expected[k], digits);
}

const acc = (value: number[] | Float32Array, components = 3) => ({
  value: value instanceof Float32Array ? value : new Float32Array(value), count: value.length / components, components,
});

// ---------------------------------------------------------------------------------------------
describe('BoundingBoxTests (real GLBs): y-up → z-up lands on the corners named by the folder', () => {
  const root = join(SAMPLES, '1.1/BoundingBoxTests');
  const folders = readdirSync(root).filter((n) => /^\d+_\d+_\d+-\d+_\d+_\d+$/.test(n));

  test('all six folders are there', () => expect(folders.length).toBe(6));

  test.each(folders)('%s', async (name) => {
    const [lo, hi] = name.split('-').map((s) => s.split('_').map(Number));
    const gltf = await parseGlb(arrayBufferOf(join(root, name, `${name}.glb`)));
    const g = geometryFromContent({ gltf, cartesianModelMatrix: Y_UP_TO_Z_UP }, [0, 0, 0]);
    expect(g.primitives.length).toBeGreaterThan(0);
    const { min, max } = aabb(g);
    for (let k = 0; k < 3; k++) {
      expect(Math.abs(min[k] - lo[k])).toBeLessThan(1e-6);
      expect(Math.abs(max[k] - hi[k])).toBeLessThan(1e-6);
    }
    // Without the tile's y-up → z-up, the box stays in glTF y-up: (x, y, z)_zup = (x, -z, y)_yup,
    // so glTF x ∈ [lo0, hi0], y ∈ [lo2, hi2], z ∈ [-hi1, -lo1]. (This proves the node matrix is applied.)
    const yUp = aabb(geometryFromContent({ gltf }, [0, 0, 0]));
    const yLo = [lo[0], lo[2], -hi[1]], yHi = [hi[0], hi[2], -lo[1]];
    for (let k = 0; k < 3; k++) {
      expect(Math.abs(yUp.min[k] - yLo[k])).toBeLessThan(1e-6);
      expect(Math.abs(yUp.max[k] - yHi[k])).toBeLessThan(1e-6);
    }
  });
});

// ---------------------------------------------------------------------------------------------
describe('TilesetWithDiscreteLOD dragon_low.b3dm (real b3dm)', async () => {
  const dir = join(SAMPLES, '1.0/TilesetWithDiscreteLOD');
  const tileset = JSON.parse(readFileSync(join(dir, 'tileset.json'), 'utf8'));
  const rootTransform = new Matrix4(tileset.root.transform);
  const box: number[] = tileset.root.boundingVolume.box;
  const content = (await parse(arrayBufferOf(join(dir, 'dragon_low.b3dm')), Tiles3DLoader, {
    worker: false, '3d-tiles': { loadGLTF: true }, gltf: { loadImages: false },
  } as never)) as DecodedTileContent & { gltf: { meshes: Array<{ primitives: Array<{ attributes: { POSITION: { value: Float32Array; count: number }; NORMAL: { value: Float32Array } }; indices: { count: number } }> }> } };
  const model = new Matrix4(rootTransform).multiplyRight(Y_UP_TO_Z_UP);
  const centre = new Vector3(box.slice(0, 3)).transformAsPoint(rootTransform);
  const g = geometryFromContent({ ...content, cartesianModelMatrix: model }, [centre[0], centre[1], centre[2]]);
  const src = content.gltf.meshes[0].primitives;

  test('two triangle-list primitives with the file\'s index counts', () => {
    expect(g.primitives.length).toBe(src.length);
    expect(src.length).toBe(2);
    g.primitives.forEach((p, i) => {
      expect(p.topology).toBe('triangle-list');
      expect(p.indices!.length).toBe(src[i].indices.count);
      expect(p.positions.length).toBe(src[i].attributes.POSITION.count * 3);
    });
    expect(g.centre).toEqual([centre[0], centre[1], centre[2]]);
  });

  test('f64 reconstruction centre + position matches math.gl (root transform × y-up→z-up) to f32 rounding', () => {
    for (const [pi, p] of g.primitives.entries()) {
      const raw = src[pi].attributes.POSITION.value;
      for (let i = 0; i < p.positions.length / 3; i++) {
        const ref = new Vector3(raw[i * 3], raw[i * 3 + 1], raw[i * 3 + 2]).transformAsPoint(model);
        for (let k = 0; k < 3; k++) expect(Math.abs(g.centre[k] + p.positions[i * 3 + k] - ref[k])).toBeLessThan(2e-4);
      }
    }
  });

  test('every vertex lies inside the root box (transformed by the root transform) and the box is filled', () => {
    // Box-local coordinates in units of each half-axis. The sample's box is the dragon's extent,
    // but not exactly centred on it: vertices reach up to 1.0044 half-axes (0.022 model units on
    // the 5.04 axis), so allow 0.5 %. The wrong up-axis would reach 5.06 / 3.14 = 1.61.
    const toBox = new Matrix4(rootTransform).invert();
    const half = [Math.hypot(box[3], box[4], box[5]), Math.hypot(box[6], box[7], box[8]), Math.hypot(box[9], box[10], box[11])];
    const reach = [0, 0, 0];
    for (const p of g.primitives) {
      for (let i = 0; i < p.positions.length / 3; i++) {
        const world = [0, 1, 2].map((k) => g.centre[k] + p.positions[i * 3 + k]);
        const local = new Vector3(world).transformAsPoint(toBox);
        for (let k = 0; k < 3; k++) {
          const u = Math.abs(local[k] - box[k]) / half[k];
          expect(u).toBeLessThan(1.005);
          reach[k] = Math.max(reach[k], u);
        }
      }
    }
    for (let k = 0; k < 3; k++) expect(reach[k]).toBeGreaterThan(0.99);
  });

  test('radius bounds every position (and is tight)', () => {
    let far = 0;
    for (const p of g.primitives) {
      for (let i = 0; i < p.positions.length / 3; i++) {
        const r = Math.hypot(...vertex(p, i));
        expect(r).toBeLessThanOrEqual(g.radius + 1e-3);
        far = Math.max(far, r);
      }
    }
    expect(g.radius - far).toBeLessThan(1e-3);
    // Half-diagonal of the root box ×100 is the loosest possible bound.
    expect(g.radius).toBeLessThan(100 * Math.hypot(7.0955, 3.1405, 5.0375) * 1.005);
  });

  test('normals are unit and rotated like math.gl transforms them (uniform scale 100)', () => {
    for (const [pi, p] of g.primitives.entries()) {
      const raw = src[pi].attributes.NORMAL.value;
      for (let i = 0; i < p.positions.length / 3; i += 7) {
        const ref = new Vector3(raw[i * 3], raw[i * 3 + 1], raw[i * 3 + 2]).transformAsVector(model).normalize();
        expectVec(p.normals!.subarray(i * 3, i * 3 + 3), ref, 6);
      }
    }
  });
});

// ---------------------------------------------------------------------------------------------
describe('interleaved vertex buffers (a real GLB with byteStride 24, decoded by loaders.gl)', () => {
  // Three vertices of position f32×3 + normal f32×3 in one buffer view, then u16 indices.
  function interleavedGlb(): ArrayBuffer {
    const bin = new ArrayBuffer(80);
    const f = new Float32Array(bin, 0, 18);
    f.set([0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1]);
    new Uint16Array(bin, 72, 3).set([0, 1, 2]);
    const json = {
      asset: { version: '2.0' },
      scene: 0,
      scenes: [{ nodes: [0] }],
      nodes: [{ mesh: 0, translation: [5, 0, 0] }],
      meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2, mode: 4 }] }],
      accessors: [
        { bufferView: 0, byteOffset: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] },
        { bufferView: 0, byteOffset: 12, componentType: 5126, count: 3, type: 'VEC3' },
        { bufferView: 1, byteOffset: 0, componentType: 5123, count: 3, type: 'SCALAR' },
      ],
      bufferViews: [
        { buffer: 0, byteOffset: 0, byteLength: 72, byteStride: 24, target: 34962 },
        { buffer: 0, byteOffset: 72, byteLength: 6, target: 34963 },
      ],
      buffers: [{ byteLength: 80 }],
    };
    let text = JSON.stringify(json);
    while (text.length % 4) text += ' ';
    const jsonBytes = new TextEncoder().encode(text);
    const total = 12 + 8 + jsonBytes.length + 8 + bin.byteLength;
    const out = new ArrayBuffer(total);
    const dv = new DataView(out);
    dv.setUint32(0, 0x46546c67, true); // 'glTF'
    dv.setUint32(4, 2, true);
    dv.setUint32(8, total, true);
    dv.setUint32(12, jsonBytes.length, true);
    dv.setUint32(16, 0x4e4f534a, true); // 'JSON'
    new Uint8Array(out, 20, jsonBytes.length).set(jsonBytes);
    const o = 20 + jsonBytes.length;
    dv.setUint32(o, bin.byteLength, true);
    dv.setUint32(o + 4, 0x004e4942, true); // 'BIN\0'
    new Uint8Array(out, o + 8).set(new Uint8Array(bin));
    return out;
  }

  test('positions and normals are read per vertex, not dropped', async () => {
    const gltf = await parseGlb(interleavedGlb());
    const g = geometryFromContent({ gltf }, [0, 0, 0]);
    expect(g.primitives.length).toBe(1);
    const p = g.primitives[0];
    expectVec(p.positions, [5, 0, 0, 6, 0, 0, 5, 1, 0], 6);
    expectVec(p.normals!, [0, 0, 1, 0, 0, 1, 0, 0, 1], 6);
    expect(Array.from(p.indices!)).toEqual([0, 1, 2]);
  });

  test('MultipleContents/planeTriangles.glb: TEXCOORD_0 (VEC2 in a byteStride-12 view) reaches the uvs', async () => {
    // Real sample: POSITION, TEXCOORD_0 and NORMAL share buffer view 1 with byteStride 12, so
    // each VEC2 uv is followed by 4 bytes of padding. Reference: the raw bytes at the glTF spec's
    // offsets (view offset + accessor offset + 12·i), read straight from the GLB's BIN chunk.
    const file = readFileSync(join(SAMPLES, '1.1/MultipleContents/planeTriangles.glb'));
    const data = file.buffer.slice(file.byteOffset, file.byteOffset + file.byteLength) as ArrayBuffer;
    const dv = new DataView(data);
    const jsonLen = dv.getUint32(12, true);
    const json = JSON.parse(new TextDecoder().decode(new Uint8Array(data, 20, jsonLen)));
    const binStart = 20 + jsonLen + 8;
    const uvAcc = json.accessors[json.meshes[0].primitives[0].attributes.TEXCOORD_0];
    const view = json.bufferViews[uvAcc.bufferView];
    expect(view.byteStride).toBe(12);
    const gltf = await parseGlb(data) as unknown as { meshes: Array<{ primitives: Array<{ material: { pbrMetallicRoughness: { baseColorTexture: { texture: { source: { image?: unknown } } } } } }> }> };
    // Images are not decoded here; stand in a decoded one so the uvs are kept.
    const image = { width: 1, height: 1, data: new Uint8Array(4) };
    gltf.meshes[0].primitives[0].material.pbrMetallicRoughness.baseColorTexture.texture.source.image = image;
    const g = geometryFromContent({ gltf: gltf as unknown as DecodedTileContent['gltf'] }, [0, 0, 0]);
    const p = g.primitives[0];
    expect(p.uvs).not.toBeNull();
    expect(p.uvs!.length).toBe(uvAcc.count * 2);
    for (let i = 0; i < uvAcc.count; i++) {
      const o = binStart + (view.byteOffset ?? 0) + uvAcc.byteOffset + 12 * i;
      expect(p.uvs![i * 2]).toBe(dv.getFloat32(o, true));
      expect(p.uvs![i * 2 + 1]).toBe(dv.getFloat32(o + 4, true));
    }
    expect(p.texture?.image).toBe(image);
    expect(p.doubleSided).toBe(true);
    // The accessor's declared range.
    expect(Math.min(...p.uvs!)).toBe(0);
    expect(Math.max(...p.uvs!)).toBe(1);
  });
});

// ---------------------------------------------------------------------------------------------
describe('synthetic glTF by hand', () => {
  test('node hierarchy with TRS: T(10,0,0) · [T(0,1,0) · R_z(90°) · S(2,3,4)], under a model translation', () => {
    const s = Math.SQRT1_2;
    const content: DecodedTileContent = {
      cartesianModelMatrix: new Matrix4().translate([1e6, 2e6, 3e6]),
      gltf: {
        scene: { nodes: [{
          translation: [10, 0, 0],
          children: [{
            translation: [0, 1, 0], rotation: [0, 0, s, s], scale: [2, 3, 4],
            mesh: { primitives: [{ attributes: { POSITION: acc([1, 0, 0, 0, 1, 0, 0, 0, 1]) } }] },
          }],
        }] },
      },
    };
    const g = geometryFromContent(content, [1e6 + 10, 2e6, 3e6]);
    const p = g.primitives[0];
    // (1,0,0) → S (2,0,0) → R (0,2,0) → +(0,1,0) → (0,3,0); (0,1,0) → (0,3,0) → (-3,0,0) → (-3,1,0);
    // (0,0,1) → (0,0,4) → (0,0,4) → (0,1,4). The parent's +10 x and the model cancel with the centre.
    expectVec(vertex(p, 0), [0, 3, 0], 9);
    expectVec(vertex(p, 1), [-3, 1, 0], 9);
    expectVec(vertex(p, 2), [0, 1, 4], 9);
    expect(g.radius).toBeCloseTo(Math.sqrt(17), 9);
    expect(p.topology).toBe('triangle-list');
    expect(Array.from(p.indices!)).toEqual([0, 1, 2]);
  });

  test('a node matrix overrides TRS; scene as an index into scenes', () => {
    const g = geometryFromContent({
      gltf: {
        scene: 1,
        scenes: [{ nodes: [] }, { nodes: [{
          matrix: [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 7, 8, 9, 1], // R_z(90°), then +(7,8,9)
          translation: [100, 100, 100],
          mesh: { primitives: [{ attributes: { POSITION: acc([2, 0, 0]) }, mode: 0 }] },
        }] }],
      },
    }, [0, 0, 0]);
    expectVec(vertex(g.primitives[0], 0), [7, 10, 9], 9);
  });

  const strip = [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0]; // zig-zag, CCW from +Z per glTF's rule
  function signedAreasZ(p: TilePrimitive): number[] {
    const idx = Array.from(p.indices!);
    const out: number[] = [];
    for (let t = 0; t < idx.length; t += 3) {
      const a = vertex(p, idx[t]), b = vertex(p, idx[t + 1]), c = vertex(p, idx[t + 2]);
      out.push(cross(sub(b, a), sub(c, a))[2]);
    }
    return out;
  }

  test('triangle strip → list keeps every triangle\'s winding (all CCW from +Z)', () => {
    const g = geometryFromContent({ gltf: { nodes: [{ mesh: { primitives: [{ mode: 5, attributes: { POSITION: acc(strip) } }] } }] } }, [0, 0, 0]);
    const p = g.primitives[0];
    expect(p.topology).toBe('triangle-list');
    expect(p.indices!.length).toBe(9);
    const idx = Array.from(p.indices!);
    expect([0, 3, 6].map((t) => idx.slice(t, t + 3).sort())).toEqual([[0, 1, 2], [1, 2, 3], [2, 3, 4]]);
    for (const a of signedAreasZ(p)) expect(a).toBeCloseTo(1, 9);
  });

  test('indexed strip: winding follows the index order', () => {
    // The same strip with vertices stored as [v2, v0, v4, v1, v3] and indices pointing at them.
    const order = [2, 0, 4, 1, 3];
    const stored = order.flatMap((v) => strip.slice(v * 3, v * 3 + 3));
    const indices = { value: new Uint16Array([1, 3, 0, 4, 2]), count: 5 };
    const g = geometryFromContent({ gltf: { nodes: [{ mesh: { primitives: [{ mode: 5, indices, attributes: { POSITION: acc(stored) } }] } }] } }, [0, 0, 0]);
    const areas = signedAreasZ(g.primitives[0]);
    expect(areas.length).toBe(3);
    for (const a of areas) expect(a).toBeCloseTo(1, 9);
  });

  test('triangle fan → list keeps every triangle\'s winding', () => {
    const fan = [0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0];
    const g = geometryFromContent({ gltf: { nodes: [{ mesh: { primitives: [{ mode: 6, attributes: { POSITION: acc(fan) } }] } }] } }, [0, 0, 0]);
    const p = g.primitives[0];
    const idx = Array.from(p.indices!);
    expect([0, 3, 6].map((t) => idx.slice(t, t + 3).sort())).toEqual([[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
    for (let t = 0; t < 9; t += 3) expect(idx[t]).toBe(0);
    for (const a of signedAreasZ(p)) expect(a).toBeCloseTo(1, 9);
  });

  test('normals under a non-uniform scale stay perpendicular to the transformed surface', () => {
    // Plane through x and (0,1,1): normal (0,-1,1)/√2. Scaling y by 4 spans x and (0,4,1), whose
    // normal is x × (0,4,1) = (0,-1,4) → (0,-1,4)/√17 (the plain M·n = (0,-4,1) is not).
    const n = [0, -Math.SQRT1_2, Math.SQRT1_2];
    const tri = [0, 0, 0, 1, 0, 0, 0, 1, 1];
    const prim = { attributes: { POSITION: acc(tri), NORMAL: acc([...n, ...n, ...n]) } };
    const g = geometryFromContent({ gltf: { nodes: [{ scale: [1, 4, 1], mesh: { primitives: [prim] } }] } }, [0, 0, 0]);
    const r17 = Math.sqrt(17);
    for (let i = 0; i < 3; i++) expectVec(g.primitives[0].normals!.subarray(i * 3, i * 3 + 3), [0, -1 / r17, 4 / r17], 6);

    // A rotation × non-uniform scale from math.gl as the model: perpendicular to both transformed
    // edges, unit, and on the same side as the transformed face's cross product.
    const m = new Matrix4().rotateZ(0.5).rotateX(0.3).rotateY(-0.8).scale([3, 1, 0.5]);
    const g2 = geometryFromContent({ cartesianModelMatrix: m, gltf: { nodes: [{ mesh: { primitives: [prim] } }] } }, [0, 0, 0]);
    const P = [0, 1, 2].map((i) => Array.from(new Vector3(tri.slice(i * 3, i * 3 + 3)).transformAsPoint(m)));
    const e1 = sub(P[1], P[0]), e2 = sub(P[2], P[0]);
    const face = cross(e1, e2);
    for (let i = 0; i < 3; i++) {
      const nn = Array.from(g2.primitives[0].normals!.subarray(i * 3, i * 3 + 3));
      expect(Math.hypot(...nn)).toBeCloseTo(1, 6);
      expect(dot(nn, e1) / Math.hypot(...e1)).toBeCloseTo(0, 6);
      expect(dot(nn, e2) / Math.hypot(...e2)).toBeCloseTo(0, 6);
      expect(dot(nn, face)).toBeGreaterThan(0);
    }
  });

  test('points primitive (mode 0): point-list, no indices unless given', () => {
    const pts = acc([1, 2, 3, -4, 5, -6]);
    const g = geometryFromContent({ cartesianModelMatrix: new Matrix4().translate([10, 20, 30]), gltf: { nodes: [{ mesh: { primitives: [{ mode: 0, attributes: { POSITION: pts } }] } }] } }, [10, 20, 30]);
    const p = g.primitives[0];
    expect(p.topology).toBe('point-list');
    expect(p.indices).toBeNull();
    expectVec(p.positions, [1, 2, 3, -4, 5, -6], 9);
    expect(g.radius).toBeCloseTo(Math.sqrt(16 + 25 + 36), 9);
    const gi = geometryFromContent({ gltf: { nodes: [{ mesh: { primitives: [{ mode: 0, indices: { value: new Uint16Array([1, 0, 1]), count: 3 }, attributes: { POSITION: pts } }] } }] } }, [0, 0, 0]);
    expect(Array.from(gi.primitives[0].indices!)).toEqual([1, 0, 1]);
  });

  test('glTF COLOR_0 (normalised u8) is already linear: 128 → 128/255, not sRGB-decoded', () => {
    const COLOR_0 = { value: new Uint8Array([128, 0, 255, 64]), count: 1, components: 4, normalized: true, componentType: 5121 };
    const g = geometryFromContent({ gltf: { nodes: [{ mesh: { primitives: [{ mode: 0, attributes: { POSITION: acc([0, 0, 0]), COLOR_0 } }] } }] } }, [0, 0, 0]);
    expectVec(g.primitives[0].colors!, [128 / 255, 0, 1, 64 / 255], 6);
  });

  test('unsupported modes (line loop 2, line strip 3) throw UnsupportedTileContentError', () => {
    for (const mode of [2, 3]) {
      const content: DecodedTileContent = { gltf: { nodes: [{ mesh: { primitives: [{ mode, attributes: { POSITION: acc([0, 0, 0, 1, 0, 0]) } }] } }] } };
      expect(() => geometryFromContent(content, [0, 0, 0])).toThrow(UnsupportedTileContentError);
    }
    expect(() => geometryFromContent({ type: 'vctr' }, [0, 0, 0])).toThrow(UnsupportedTileContentError);
    // A glTF with nothing to draw is a broken tile.
    expect(() => geometryFromContent({ gltf: { nodes: [{ children: [] }] } }, [0, 0, 0])).toThrow(UnsupportedTileContentError);
  });
});

// ---------------------------------------------------------------------------------------------
describe('pnts-style point content: sRGB colour bytes come out linear', () => {
  const lin = (b: number) => {
    const c = b / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  };

  test('hand values of the sRGB curve', () => {
    expect(lin(128)).toBeCloseTo(0.21586050011389926, 12); // ((128/255 + 0.055)/1.055)^2.4
    expect(lin(10)).toBeCloseTo(10 / 255 / 12.92, 15); // linear segment
  });

  test('RGB colours as loaders.gl\'s pnts parser shapes them ({ value, size: 3, normalized })', () => {
    const content = {
      type: 'pnts',
      cartesianModelMatrix: new Matrix4().translate([100, 200, 300]),
      pointCount: 2,
      attributes: {
        positions: new Float32Array([0, 0, 0, 1, 2, 3]),
        colors: { type: 5121, value: new Uint8ClampedArray([128, 0, 255, 10, 64, 200]), size: 3, normalized: true },
      },
    } as unknown as DecodedTileContent;
    const g = geometryFromContent(content, [100, 200, 301]);
    const p = g.primitives[0];
    expect(p.topology).toBe('point-list');
    expectVec(p.positions, [0, 0, -1, 1, 2, 2], 9);
    expect(g.radius).toBeCloseTo(3, 9);
    expectVec(p.colors!, [0.21586050011389926, 0, 1, 1, 10 / 255 / 12.92, 0.05126945837404324, 0.5775804404296506, 1], 6);
  });

  test('RGBA bytes: rgb decoded, alpha kept linear', () => {
    const content: DecodedTileContent = {
      pointCount: 1,
      attributes: { positions: new Float32Array([0, 0, 0]), colors: new Uint8Array([128, 128, 128, 128]) },
    };
    const c = geometryFromContent(content, [0, 0, 0]).primitives[0].colors!;
    expectVec(c, [lin(128), lin(128), lin(128), 128 / 255], 6);
  });
});

