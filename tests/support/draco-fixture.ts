import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
// draco3d is CommonJS, and it is what @loaders.gl/draco depends on; its encoder runs in Node.
// @ts-ignore -- draco3d ships no declarations; only its encoder factory is used here.
import draco3d from 'draco3d';

// One wavy surface written twice as a one-tile 3D Tiles tileset: plain glTF and
// KHR_draco_mesh_compression. Both must render the same picture.

const N = 24;

function surface(): { positions: Float32Array; indices: Uint16Array } {
  // 3D Tiles frame (z up): x, y in [0, 1], z = 3 ± 0.6; stored y-up for glTF: (x, z, -y).
  const positions = new Float32Array(N * N * 3);
  for (let j = 0; j < N; j++) {
    for (let i = 0; i < N; i++) {
      const x = i / (N - 1), y = j / (N - 1);
      const z = 3 + 0.6 * Math.sin(x * 6) * Math.cos(y * 5);
      positions.set([x, z, -y], (j * N + i) * 3);
    }
  }
  const indices = new Uint16Array((N - 1) * (N - 1) * 6);
  let k = 0;
  for (let j = 0; j < N - 1; j++) {
    for (let i = 0; i < N - 1; i++) {
      const a = j * N + i, b = a + 1, c = a + N, d = c + 1;
      // Counter-clockwise seen from above in the z-up frame.
      indices.set([a, c, b, b, c, d], k);
      k += 6;
    }
  }
  return { positions, indices };
}

function bounds(p: Float32Array): { min: number[]; max: number[] } {
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) for (let c = 0; c < 3; c++) {
    min[c] = Math.min(min[c], p[i + c]);
    max[c] = Math.max(max[c], p[i + c]);
  }
  return { min, max };
}

function glb(json: object, bin: Uint8Array): Buffer {
  const pad = (b: Buffer, fill: number) => Buffer.concat([b, Buffer.alloc((4 - (b.length % 4)) % 4, fill)]);
  const j = pad(Buffer.from(JSON.stringify(json)), 0x20);
  const b = pad(Buffer.from(bin), 0);
  const header = Buffer.alloc(12);
  header.writeUInt32LE(0x46546c67, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + j.length + 8 + b.length, 8);
  const chunk = (len: number, type: number) => {
    const h = Buffer.alloc(8);
    h.writeUInt32LE(len, 0);
    h.writeUInt32LE(type, 4);
    return h;
  };
  return Buffer.concat([header, chunk(j.length, 0x4e4f534a), j, chunk(b.length, 0x004e4942), b]);
}

const material = [{ pbrMetallicRoughness: { baseColorFactor: [0.85, 0.55, 0.2, 1], metallicFactor: 0 }, doubleSided: true }];

function plainGlb(): Buffer {
  const { positions, indices } = surface();
  const { min, max } = bounds(positions);
  const bin = new Uint8Array(positions.byteLength + indices.byteLength);
  bin.set(new Uint8Array(positions.buffer), 0);
  bin.set(new Uint8Array(indices.buffer), positions.byteLength);
  return glb(
    {
      asset: { version: '2.0' },
      scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0 }], materials: material,
      meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1, material: 0 }] }],
      buffers: [{ byteLength: bin.byteLength }],
      bufferViews: [
        { buffer: 0, byteOffset: 0, byteLength: positions.byteLength },
        { buffer: 0, byteOffset: positions.byteLength, byteLength: indices.byteLength },
      ],
      accessors: [
        { bufferView: 0, componentType: 5126, count: N * N, type: 'VEC3', min, max },
        { bufferView: 1, componentType: 5123, count: indices.length, type: 'SCALAR' },
      ],
    },
    bin,
  );
}

async function dracoGlb(): Promise<Buffer> {
  const { positions, indices } = surface();
  const { min, max } = bounds(positions);
  const m = await (draco3d as unknown as { createEncoderModule(o: object): Promise<any> }).createEncoderModule({});
  const builder = new m.MeshBuilder();
  const mesh = new m.Mesh();
  builder.AddFacesToMesh(mesh, indices.length / 3, new Uint32Array(indices));
  const position = builder.AddFloatAttributeToMesh(mesh, m.POSITION, N * N, 3, positions);
  const encoder = new m.Encoder();
  encoder.SetAttributeQuantization(m.POSITION, 14);
  const out = new m.DracoInt8Array();
  const length = encoder.EncodeMeshToDracoBuffer(mesh, out);
  const bytes = new Uint8Array(length);
  for (let i = 0; i < length; i++) bytes[i] = out.GetValue(i) & 0xff;
  for (const o of [out, encoder, mesh, builder]) m.destroy(o);
  return glb(
    {
      asset: { version: '2.0' },
      extensionsUsed: ['KHR_draco_mesh_compression'],
      extensionsRequired: ['KHR_draco_mesh_compression'],
      scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0 }], materials: material,
      meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1, material: 0, extensions: { KHR_draco_mesh_compression: { bufferView: 0, attributes: { POSITION: position } } } }] }],
      buffers: [{ byteLength: bytes.byteLength }],
      bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: bytes.byteLength }],
      accessors: [
        { componentType: 5126, count: N * N, type: 'VEC3', min, max },
        { componentType: 5123, count: indices.length, type: 'SCALAR' },
      ],
    },
    bytes,
  );
}

const TILESET = {
  asset: { version: '1.1' },
  geometricError: 10,
  root: { boundingVolume: { box: [0.5, 0.5, 3, 0.5, 0, 0, 0, 0.5, 0, 0, 0, 1] }, geometricError: 0, refine: 'ADD', content: { uri: 'mesh.glb' } },
};

/** Writes `plain/` and `draco/` tilesets under `dir`. */
export async function writeDracoFixtures(dir: string): Promise<void> {
  for (const [name, bytes] of [['plain', plainGlb()], ['draco', await dracoGlb()]] as const) {
    mkdirSync(path.join(dir, name), { recursive: true });
    writeFileSync(path.join(dir, name, 'mesh.glb'), bytes);
    writeFileSync(path.join(dir, name, 'tileset.json'), JSON.stringify(TILESET));
  }
}
