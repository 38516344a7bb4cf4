import type { TilePrimitive } from '../../core/tiles/tile-geometry';

// One interleaved vertex layout for every tile primitive, so one pipeline per topology draws
// them all: position f32×3, normal f32×3, uv f32×2, colour unorm8×4 (36 bytes). Missing normals
// are computed per face from the triangles; missing colours are white.

export const TILE_VERTEX_STRIDE = 36;

export interface InterleavedPrimitive {
  vertices: ArrayBuffer;
  vertexCount: number;
  indices: Uint16Array | Uint32Array | null;
}

function faceNormals(p: TilePrimitive, out: Float32Array): void {
  const pos = p.positions;
  const n = pos.length / 3;
  const idx = p.indices;
  const tri = idx ? idx.length / 3 : n / 3;
  for (let t = 0; t < tri; t++) {
    const a = idx ? idx[t * 3] : t * 3, b = idx ? idx[t * 3 + 1] : t * 3 + 1, c = idx ? idx[t * 3 + 2] : t * 3 + 2;
    const ux = pos[b * 3] - pos[a * 3], uy = pos[b * 3 + 1] - pos[a * 3 + 1], uz = pos[b * 3 + 2] - pos[a * 3 + 2];
    const vx = pos[c * 3] - pos[a * 3], vy = pos[c * 3 + 1] - pos[a * 3 + 1], vz = pos[c * 3 + 2] - pos[a * 3 + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    // Area-weighted accumulation; normalised below.
    for (const v of [a, b, c]) {
      out[v * 3] += nx;
      out[v * 3 + 1] += ny;
      out[v * 3 + 2] += nz;
    }
  }
  for (let v = 0; v < n; v++) {
    const l = Math.hypot(out[v * 3], out[v * 3 + 1], out[v * 3 + 2]);
    if (l > 0) for (let k = 0; k < 3; k++) out[v * 3 + k] /= l;
  }
}

export function interleave(p: TilePrimitive): InterleavedPrimitive {
  const n = p.positions.length / 3;
  const buf = new ArrayBuffer(n * TILE_VERTEX_STRIDE);
  const f = new Float32Array(buf);
  const u8 = new Uint8Array(buf);
  let normals = p.normals;
  if (!normals && p.topology === 'triangle-list') {
    normals = new Float32Array(n * 3);
    faceNormals(p, normals);
  }
  const fs = TILE_VERTEX_STRIDE / 4;
  for (let i = 0; i < n; i++) {
    f.set(p.positions.subarray(i * 3, i * 3 + 3), i * fs);
    if (normals) f.set(normals.subarray(i * 3, i * 3 + 3), i * fs + 3);
    if (p.uvs) f.set(p.uvs.subarray(i * 2, i * 2 + 2), i * fs + 6);
    const o = i * TILE_VERTEX_STRIDE + 32;
    for (let k = 0; k < 4; k++) u8[o + k] = p.colors ? Math.round(Math.min(Math.max(p.colors[i * 4 + k], 0), 1) * 255) : 255;
  }
  return { vertices: buf, vertexCount: n, indices: p.indices };
}
