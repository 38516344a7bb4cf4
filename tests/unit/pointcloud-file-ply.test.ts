import { describe, expect, test } from 'vitest';
import { findField, type PointCloud } from '../../src/core/messages/point-cloud';
import { analyzeCloudLayout } from '../../src/layers/points/cloud-layout';
import { decodeCloud } from '../../src/layers/points/cloud-decode';
import { openPointCloudFile } from '../../src/sources/pointcloud-files/open-pointcloud-file';

const POINTS = [
  { x: 1.5, y: -2.25, z: 3, r: 255, g: 0, b: 16, intensity: 7.5 },
  { x: -4, y: 5.125, z: -6.5, r: 0, g: 128, b: 255, intensity: 0 },
  { x: 0.1, y: 0.2, z: 0.3, r: 10, g: 20, b: 30, intensity: 1000 },
];

const HEADER = (format: string, faces = 0) =>
  `ply\nformat ${format} 1.0\ncomment written by the test\nelement vertex ${POINTS.length}\n` +
  'property float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nproperty float intensity\n' +
  (faces ? `element face ${faces}\nproperty list uchar int vertex_indices\n` : '') + 'end_header\n';

function binaryLe(faces = 0): Uint8Array {
  const head = new TextEncoder().encode(HEADER('binary_little_endian', faces));
  const body = new Uint8Array(POINTS.length * 19 + faces * 13);
  const dv = new DataView(body.buffer);
  POINTS.forEach((p, i) => {
    const o = i * 19;
    dv.setFloat32(o, p.x, true); dv.setFloat32(o + 4, p.y, true); dv.setFloat32(o + 8, p.z, true);
    dv.setUint8(o + 12, p.r); dv.setUint8(o + 13, p.g); dv.setUint8(o + 14, p.b);
    dv.setFloat32(o + 15, p.intensity, true);
  });
  for (let f = 0; f < faces; f++) {
    const o = POINTS.length * 19 + f * 13;
    dv.setUint8(o, 3); dv.setInt32(o + 1, 0, true); dv.setInt32(o + 5, 1, true); dv.setInt32(o + 9, 2, true);
  }
  return new Uint8Array([...head, ...body]);
}

function read(cloud: PointCloud, i: number, name: string): number {
  const f = findField(cloud.fields, name)!;
  const dv = new DataView(cloud.data.buffer, cloud.data.byteOffset + i * cloud.pointStride);
  return f.type === 'uint32' ? dv.getUint32(f.offset, true) : dv.getFloat32(f.offset, true);
}

function expectPoints(cloud: PointCloud) {
  expect(cloud.width).toBe(3);
  expect(cloud.height).toBe(1);
  expect(cloud.fields.map((f) => f.name)).toEqual(['x', 'y', 'z', 'rgb', 'intensity']);
  POINTS.forEach((p, i) => {
    expect(read(cloud, i, 'x')).toBe(Math.fround(p.x));
    expect(read(cloud, i, 'y')).toBe(Math.fround(p.y));
    expect(read(cloud, i, 'z')).toBe(Math.fround(p.z));
    expect(read(cloud, i, 'rgb')).toBe((p.r << 16) | (p.g << 8) | p.b);
    expect(read(cloud, i, 'intensity')).toBe(p.intensity);
  });
}

describe('PLY through loaders.gl', () => {
  test('ascii', async () => {
    const body = POINTS.map((p) => `${p.x} ${p.y} ${p.z} ${p.r} ${p.g} ${p.b} ${p.intensity}`).join('\n');
    const ply = await openPointCloudFile(new TextEncoder().encode(HEADER('ascii') + body + '\n'), 'a.ply');
    expect(ply.format).toBe('ply');
    expect(ply.warnings).toEqual([]);
    expectPoints(ply.cloud);
  });

  test('binary_little_endian, with the layer reading its colours back', async () => {
    const ply = await openPointCloudFile(binaryLe(), 'b.ply');
    expectPoints(ply.cloud);
    expect(ply.cloud.isDense).toBe(true);
    expect(ply.bounds).toEqual({ min: [-4, Math.fround(-2.25), -6.5], max: [1.5, 5.125, 3] });
    expect(analyzeCloudLayout(ply.cloud, { colorField: 'rgb' }).path).toBe('fast');
    const decoded = decodeCloud(ply.cloud, { colorField: 'rgb' });
    expect(Array.from(decoded.colors!.subarray(0, 8))).toEqual([255, 0, 16, 255, 0, 128, 255, 255]);
  });

  test('faces are reported, not drawn', async () => {
    const ply = await openPointCloudFile(binaryLe(1), 'mesh.ply');
    expectPoints(ply.cloud);
    expect(ply.warnings).toEqual(['1 "face" elements were ignored: the vertices are drawn as points']);
  });

  test('a truncated binary PLY is refused', async () => {
    const bytes = binaryLe();
    await expect(openPointCloudFile(bytes.subarray(0, bytes.length - 10), 'cut.ply')).rejects.toThrow(/^cut\.ply: PLY /);
  });

  test('a PLY named .las opens as PLY, with a warning', async () => {
    const ply = await openPointCloudFile(binaryLe(), 'odd.las');
    expect(ply.format).toBe('ply');
    expect(ply.warnings[0]).toBe('named .las but the content is PLY');
  });
});
