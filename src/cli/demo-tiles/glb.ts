// A minimal glTF 2.0 binary writer for tile meshes: POSITION/NORMAL/TEXCOORD_0 + indices per
// material, PNG textures embedded in the binary chunk, no extensions.
//
// Axes: meshes are built in local ENU (z up). glTF is y-up and 3D Tiles rotates glTF content
// by +90° about x (y-up -> z-up: (x, y, z) -> (x, -z, y)) before the tile transform, so we store
// the inverse: glTF (x, y, z) = (east, up, -north), relative to the tile centre. A viewer that
// applies the spec'd rotation and then the tile transform gets ENU back, and then ECEF.

import type { Mesh } from './mesh.js';
import { material, materialPng } from './materials.js';
import { OSM_ATTRIBUTION } from './site.js';

const ARRAY_BUFFER = 34962;
const ELEMENT_ARRAY_BUFFER = 34963;
const FLOAT = 5126;
const UNSIGNED_SHORT = 5123;
const UNSIGNED_INT = 5125;
const REPEAT = 10497;
const LINEAR = 9729;
const LINEAR_MIPMAP_LINEAR = 9987;

/** ENU (relative to the tile centre) -> glTF y-up. */
export function enuToGltf(e: number, n: number, u: number): [number, number, number] {
  return [e, u, -n];
}

class BinWriter {
  private chunks: Uint8Array[] = [];
  length = 0;
  /** Appends bytes at a 4-byte aligned offset; returns the offset. */
  push(bytes: Uint8Array): number {
    const pad = (4 - (this.length % 4)) % 4;
    if (pad) { this.chunks.push(new Uint8Array(pad)); this.length += pad; }
    const at = this.length;
    this.chunks.push(bytes);
    this.length += bytes.byteLength;
    return at;
  }
  bytes(): Uint8Array {
    const out = new Uint8Array(Math.ceil(this.length / 4) * 4);
    let o = 0;
    for (const c of this.chunks) { out.set(c, o); o += c.byteLength; }
    return out;
  }
}

const asBytes = (a: ArrayBufferView) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);

export interface GlbInfo { bytes: Uint8Array; vertices: number; triangles: number }

/**
 * Writes the mesh with positions relative to `centre` (local ENU metres). Indices are 16-bit
 * whenever a primitive has fewer than 65535 vertices (0xFFFF is kept free: it is the strip
 * restart value in some APIs).
 */
export function writeGlb(mesh: Mesh, centre: readonly [number, number, number], name: string): GlbInfo {
  const bin = new BinWriter();
  const bufferViews: object[] = [];
  const accessors: object[] = [];
  const primitives: object[] = [];
  const materials: object[] = [];
  const textures: object[] = [];
  const images: object[] = [];
  let vertices = 0, triangles = 0;

  const view = (bytes: Uint8Array, target?: number) => {
    const byteOffset = bin.push(bytes);
    bufferViews.push({ buffer: 0, byteOffset, byteLength: bytes.byteLength, ...(target ? { target } : {}) });
    return bufferViews.length - 1;
  };
  const accessor = (a: object) => { accessors.push(a); return accessors.length - 1; };

  for (const [key, part] of mesh.entries()) {
    const count = part.vertexCount;
    const pos = new Float32Array(count * 3);
    const nor = new Float32Array(count * 3);
    const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < count; i++) {
      const p = part.positions, n = part.normals;
      const g = enuToGltf(p[3 * i] - centre[0], p[3 * i + 1] - centre[1], p[3 * i + 2] - centre[2]);
      const gn = enuToGltf(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
      for (let k = 0; k < 3; k++) {
        pos[3 * i + k] = g[k];
        nor[3 * i + k] = gn[k];
        // min/max must be the stored f32 values, not the f64 ones.
        min[k] = Math.min(min[k], pos[3 * i + k]);
        max[k] = Math.max(max[k], pos[3 * i + k]);
      }
    }
    const uv = new Float32Array(part.uvs);
    const small = count < 0xffff;
    const idx = small ? new Uint16Array(part.indices) : new Uint32Array(part.indices);

    const attributes = {
      POSITION: accessor({ bufferView: view(asBytes(pos), ARRAY_BUFFER), componentType: FLOAT, count, type: 'VEC3', min, max }),
      NORMAL: accessor({ bufferView: view(asBytes(nor), ARRAY_BUFFER), componentType: FLOAT, count, type: 'VEC3' }),
      TEXCOORD_0: accessor({ bufferView: view(asBytes(uv), ARRAY_BUFFER), componentType: FLOAT, count, type: 'VEC2' }),
    };
    const indices = accessor({
      bufferView: view(asBytes(idx), ELEMENT_ARRAY_BUFFER),
      componentType: small ? UNSIGNED_SHORT : UNSIGNED_INT, count: idx.length, type: 'SCALAR',
    });

    images.push({ bufferView: view(materialPng(key)), mimeType: 'image/png', name: key });
    textures.push({ sampler: 0, source: images.length - 1 });
    materials.push({
      name: key,
      pbrMetallicRoughness: { baseColorTexture: { index: textures.length - 1 }, metallicFactor: 0, roughnessFactor: material(key).roughness },
    });
    primitives.push({ attributes, indices, material: materials.length - 1, mode: 4 });
    vertices += count;
    triangles += part.indices.length / 3;
  }

  const binBytes = bin.bytes();
  const json = {
    asset: { version: '2.0', generator: 'Worldframe build:demo-tiles', copyright: OSM_ATTRIBUTION },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0, name }],
    meshes: [{ primitives, name }],
    materials, textures, images,
    samplers: [{ magFilter: LINEAR, minFilter: LINEAR_MIPMAP_LINEAR, wrapS: REPEAT, wrapT: REPEAT }],
    accessors, bufferViews,
    buffers: [{ byteLength: binBytes.byteLength }],
  };
  return { bytes: packGlb(json, binBytes), vertices, triangles };
}

function packGlb(json: object, bin: Uint8Array): Uint8Array {
  let text = JSON.stringify(json);
  text += ' '.repeat((4 - (Buffer.byteLength(text) % 4)) % 4); // JSON chunk is space-padded
  const jsonBytes = new TextEncoder().encode(text);
  const total = 12 + 8 + jsonBytes.byteLength + 8 + bin.byteLength;
  const out = new Uint8Array(total);
  const dv = new DataView(out.buffer);
  dv.setUint32(0, 0x46546c67, true); // 'glTF'
  dv.setUint32(4, 2, true);
  dv.setUint32(8, total, true);
  dv.setUint32(12, jsonBytes.byteLength, true);
  dv.setUint32(16, 0x4e4f534a, true); // 'JSON'
  out.set(jsonBytes, 20);
  const b = 20 + jsonBytes.byteLength;
  dv.setUint32(b, bin.byteLength, true);
  dv.setUint32(b + 4, 0x004e4942, true); // 'BIN\0'
  out.set(bin, b + 8);
  return out;
}
