// The demo recording (npm run build:demo-recording), generated short (3 s) into a temp folder:
// both files open and decode completely, the two encodings carry the same canonical objects,
// the metadata anchors `map` on the Earth, the robot package is complete, and a second run
// writes the same bytes.

import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { createHash } from 'node:crypto';
import { existsSync, readFileSync } from 'node:fs';
import { rm } from 'node:fs/promises';
import { join } from 'node:path';
import { openMcap } from '../../src/sources/mcap/index';
import type { PointCloud } from '../../src/core/messages/index';
import { URDF_FILE } from '../../src/cli/demo-recording/generate';
import { expectSame } from '../fixtures/mcap/compare';
import { decodeAll, shortRecording, summaryOf, type Decoded, type ShortRecording } from '../support/demo-recording';

const TOPICS: Record<string, [cdr: string, protobuf: string]> = {
  '/tf': ['tf2_msgs/msg/TFMessage', 'foxglove.FrameTransforms'],
  '/tf_static': ['tf2_msgs/msg/TFMessage', 'foxglove.FrameTransforms'],
  '/robot_description': ['std_msgs/msg/String', 'std_msgs.String'],
  '/odom': ['nav_msgs/msg/Odometry', 'foxglove.Odometry'],
  '/lidar/points': ['sensor_msgs/msg/PointCloud2', 'foxglove.PointCloud'],
  '/scan': ['sensor_msgs/msg/LaserScan', 'foxglove.LaserScan'],
  '/camera/depth/image_raw': ['sensor_msgs/msg/Image', 'foxglove.RawImage'],
  '/camera/depth/camera_info': ['sensor_msgs/msg/CameraInfo', 'foxglove.CameraCalibration'],
  '/map': ['nav_msgs/msg/OccupancyGrid', 'foxglove.Grid'],
  '/path': ['nav_msgs/msg/Path', 'foxglove.PosesInFrame'],
  '/markers': ['visualization_msgs/msg/MarkerArray', 'foxglove.SceneUpdate'],
  '/gnss': ['sensor_msgs/msg/NavSatFix', 'foxglove.LocationFix'],
};

let rec: ShortRecording;
let cdr: Decoded[], pb: Decoded[];

beforeAll(async () => {
  rec = await shortRecording(3);
  const a = await decodeAll(rec.cdr), b = await decodeAll(rec.protobuf);
  expect(a.problems).toEqual([]);
  expect(b.problems).toEqual([]);
  cdr = a.messages; pb = b.messages;
}, 60_000);

afterAll(async () => { if (rec) await rm(rec.dir, { recursive: true, force: true }); });

const sha = (b: Uint8Array) => createHash('sha256').update(b).digest('hex');

describe.each(['cdr', 'protobuf'] as const)('the %s file', (which) => {
  test('opens indexed, zstd-chunked, with every topic under its schema and every message decoded', async () => {
    const bytes = which === 'cdr' ? rec.cdr : rec.protobuf;
    const file = await openMcap(bytes);
    expect(file.mode).toBe('indexed');
    expect(file.problems).toEqual([]);
    const seen = Object.fromEntries(file.topics.map((t) => [t.topic, `${t.messageEncoding} ${t.schemaEncoding} ${t.schemaName}`]));
    const want = Object.fromEntries(Object.entries(TOPICS).map(([topic, [c, p]]) => [topic, which === 'cdr' ? `cdr ros2msg ${c}` : `protobuf protobuf ${p}`]));
    expect(seen).toEqual(want);
    expect((await summaryOf(bytes)).compressions).toEqual(new Set(['zstd']));
    const decoded = which === 'cdr' ? cdr : pb;
    expect(decoded.length).toBe(file.messageCount);
    // 3 s: TF 50 Hz, odom 20 Hz, lidar and scan 10 Hz, depth + info and GNSS 5 Hz, path and markers 1 Hz, 3 latched.
    expect(file.messageCount).toBe(150 + 60 + 30 + 30 + 15 + 15 + 15 + 3 + 3 + 3);
  });

  test('header stamps equal log times', () => {
    for (const m of which === 'cdr' ? cdr : pb) {
      const stamp = 'stamp' in m.message ? m.message.stamp : undefined;
      if (stamp !== undefined) expect(stamp, m.topic).toBe(m.logTime);
      if (m.message.kind === 'frame-transforms') for (const t of m.message.transforms) expect(t.stamp).toBe(m.logTime);
      if (m.message.kind === 'scene-update') for (const e of m.message.entities) expect(e.stamp).toBe(m.logTime);
    }
  });
});

describe('both encodings carry the same canonical objects', () => {
  const pairs = (topic: string) => {
    const a = cdr.filter((m) => m.topic === topic), b = pb.filter((m) => m.topic === topic);
    expect(a.length).toBe(b.length);
    expect(a.length).toBeGreaterThan(0);
    return a.map((m, i) => [m, b[i]] as const);
  };

  test('point clouds (PointCloud2 / foxglove.PointCloud): every field and every byte', () => {
    for (const [a, b] of pairs('/lidar/points')) {
      const x = a.message as PointCloud, y = b.message as PointCloud;
      expect(x.isDense).toBe(true); // ROS says so; a foxglove.PointCloud cannot
      expectSame({ ...y, isDense: true }, x, 'cloud');
      expect(x.width).toBeGreaterThan(1000);
    }
  });

  test('transforms (TFMessage / FrameTransforms) on /tf and /tf_static', () => {
    for (const topic of ['/tf', '/tf_static']) for (const [a, b] of pairs(topic)) expectSame(b.message, a.message, topic);
  });

  test('markers (MarkerArray / SceneUpdate): cubes and labels with their lifetimes', () => {
    let texts = 0;
    for (const [a, b] of pairs('/markers')) {
      expectSame(b.message, a.message, 'markers');
      if (a.message.kind === 'scene-update') texts += a.message.entities.filter((e) => e.texts.length > 0).length;
    }
    expect(texts).toBeGreaterThan(0);
  });

  test('odometry, GNSS positions and the occupancy data agree too', () => {
    for (const [a, b] of pairs('/odom')) expectSame(b.message, a.message, 'odom');
    for (const [a, b] of pairs('/gnss')) expectSame({ ...b.message, status: 'fix' }, a.message, 'gnss'); // LocationFix has no status
    const [[grid, fgGrid]] = pairs('/map');
    if (grid.message.kind !== 'occupancy-grid' || fgGrid.message.kind !== 'grid') throw new Error('map kinds');
    expect(new Uint8Array(fgGrid.message.data)).toEqual(new Uint8Array(grid.message.data.buffer, grid.message.data.byteOffset, grid.message.data.byteLength));
    expect(fgGrid.message.columnCount).toBe(grid.message.width);
    expect(fgGrid.message.rowCount).toBe(grid.message.height);
    expect(fgGrid.message.pose).toEqual(grid.message.origin);
  });
});

test('the metadata anchors map at the scene centre and carries the robot description', async () => {
  for (const bytes of [rec.cdr, rec.protobuf]) {
    const md = (await summaryOf(bytes)).metadata;
    const origin = md.get('worldframe.map_origin')!;
    expect([origin.get('latitude'), origin.get('longitude'), origin.get('altitude'), origin.get('yaw')]).toEqual(['60.1699', '24.9469', '25.7', '0']);
    const urdf = md.get('robot_description')!.get('urdf')!;
    expect(cdr.find((m) => m.topic === '/robot_description')!.message).toEqual({ kind: 'robot-description', urdf });
    expect(md.get('worldframe.recording')!.get('attribution')).toContain('© OpenStreetMap contributors');
  }
});

test('the robot package: the URDF names every TF frame, and its mesh is a valid outward-facing binary STL', () => {
  const urdf = readFileSync(join(rec.dir, URDF_FILE), 'utf8');
  const staticMsg = cdr.find((m) => m.topic === '/tf_static')!.message;
  if (staticMsg.kind !== 'frame-transforms') throw new Error('tf_static kind');
  const links = [...urdf.matchAll(/<link name="([^"]+)"/g)].map((m) => m[1]).sort();
  expect(links).toEqual(['base_link', ...staticMsg.transforms.map((t) => t.childFrameId)].sort());
  const meshes = [...urdf.matchAll(/filename="package:\/\/worldframe_demo\/([^"]+)"/g)].map((m) => m[1]);
  expect(meshes.length).toBeGreaterThan(0);
  for (const mesh of meshes) {
    const path = join(rec.dir, 'robot', mesh);
    expect(existsSync(path), path).toBe(true);
    const stl = readFileSync(path);
    const v = new DataView(stl.buffer, stl.byteOffset, stl.byteLength);
    const count = v.getUint32(80, true);
    expect(stl.byteLength).toBe(84 + 50 * count);
    expect(stl.subarray(0, 5).toString()).not.toBe('solid');
    const f = (o: number) => v.getFloat32(o, true);
    const tris = Array.from({ length: count }, (_, k) => Array.from({ length: 12 }, (_, j) => f(84 + 50 * k + 4 * j)));
    const c = [0, 1, 2].map((a) => tris.reduce((s, t) => s + t[3 + a] + t[6 + a] + t[9 + a], 0) / (3 * count));
    for (const t of tris) {
      const e1 = [0, 1, 2].map((a) => t[6 + a] - t[3 + a]), e2 = [0, 1, 2].map((a) => t[9 + a] - t[3 + a]);
      const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      const out = [0, 1, 2].map((a) => (t[3 + a] + t[6 + a] + t[9 + a]) / 3 - c[a]);
      expect(n[0] * out[0] + n[1] * out[1] + n[2] * out[2]).toBeGreaterThan(0); // winding faces outward
      expect(n[0] * t[0] + n[1] * t[1] + n[2] * t[2]).toBeGreaterThan(0); // stored normal agrees
    }
  }
});

test('a second run writes the same bytes', async () => {
  const again = await shortRecording(3);
  try {
    expect(sha(again.cdr)).toBe(sha(rec.cdr));
    expect(sha(again.protobuf)).toBe(sha(rec.protobuf));
  } finally {
    await rm(again.dir, { recursive: true, force: true });
  }
}, 60_000);
