import { describe, expect, test } from 'vitest';
import { openMcap, type McapMessage } from '../../src/sources/mcap/index';
import { McapBuilder, type WireEncoding } from '../../src/sources/mcap/write';
import { MessageDecoder } from '../../src/sources/decode/index';
import { expectSame } from '../fixtures/mcap/compare';
import { STAMP, STAMP_NS } from '../fixtures/mcap/samples';

// Every other canonical kind, each written through real encodings (ROS types as ros1 and cdr,
// Foxglove types as protobuf and json) and compared with a hand-written expectation.

const header = { stamp: STAMP, frame_id: '/base_link' };
const IDENTITY = { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } };
const POSE = { position: { x: 1, y: -2, z: 3 }, orientation: { x: 0, y: 0, z: 0.6, w: 0.8 } };
const cov6 = Array.from({ length: 36 }, (_, i) => (i % 7 === 0 ? 0.5 : 0));
const PNG = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

function depthPayload(): Uint8Array {
  const b = new Uint8Array(12 + PNG.length);
  const v = new DataView(b.buffer);
  v.setInt32(0, 0, true); v.setFloat32(4, 4.5, true); v.setFloat32(8, -0.25, true);
  b.set(PNG, 12);
  return b;
}

interface Case {
  topic: string;
  /** Schema name per encoding; the message is the same object unless `messages` overrides it. */
  schemas: Partial<Record<WireEncoding, string>>;
  message: object;
  messages?: Partial<Record<WireEncoding, object>>;
  expected: unknown;
}

const ROS = (name: string) => ({ ros1: name, cdr: name.replace('/', '/msg/') });
const FOX = (name: string) => ({ protobuf: name, json: name });

const CASES: Case[] = [
  {
    topic: '/scan', schemas: ROS('sensor_msgs/LaserScan'),
    message: { header, angle_min: -1, angle_max: 1, angle_increment: 0.5, time_increment: 0, scan_time: 0.1, range_min: 0.5, range_max: 30, ranges: [1, 2, 3, 4, 5], intensities: [9, 8, 7, 6, 5] },
    expected: { kind: 'laser-scan', stamp: STAMP_NS, frameId: 'base_link', pose: IDENTITY, startAngle: -1, endAngle: 1, ranges: new Float32Array([1, 2, 3, 4, 5]), intensities: new Float32Array([9, 8, 7, 6, 5]), rangeMin: 0.5, rangeMax: 30 },
  },
  {
    topic: '/fox_scan', schemas: FOX('foxglove.LaserScan'),
    message: { timestamp: STAMP, frame_id: 'lidar', pose: POSE, start_angle: 0, end_angle: 3, ranges: [0.5, 1.5], intensities: [] },
    expected: { kind: 'laser-scan', stamp: STAMP_NS, frameId: 'lidar', pose: POSE, startAngle: 0, endAngle: 3, ranges: new Float32Array([0.5, 1.5]), intensities: new Float32Array([]), rangeMin: 0, rangeMax: Infinity },
  },
  {
    topic: '/image', schemas: ROS('sensor_msgs/Image'),
    message: { header, height: 2, width: 2, encoding: 'mono8', is_bigendian: false, step: 2, data: new Uint8Array([1, 2, 3, 4]) },
    expected: { kind: 'raw-image', stamp: STAMP_NS, frameId: 'base_link', width: 2, height: 2, encoding: 'mono8', step: 2, isBigEndian: false, data: new Uint8Array([1, 2, 3, 4]) },
  },
  {
    topic: '/fox_image', schemas: FOX('foxglove.RawImage'),
    message: { timestamp: STAMP, frame_id: 'cam', width: 1, height: 2, encoding: '16UC1', step: 2, data: new Uint8Array([1, 0, 2, 0]) },
    expected: { kind: 'raw-image', stamp: STAMP_NS, frameId: 'cam', width: 1, height: 2, encoding: '16UC1', step: 2, isBigEndian: false, data: new Uint8Array([1, 0, 2, 0]) },
  },
  {
    topic: '/jpeg', schemas: ROS('sensor_msgs/CompressedImage'),
    message: { header, format: 'rgb8; jpeg compressed bgr8', data: new Uint8Array([0xff, 0xd8, 0xff]) },
    expected: { kind: 'compressed-image', stamp: STAMP_NS, frameId: 'base_link', format: 'jpeg', formatText: 'rgb8; jpeg compressed bgr8', data: new Uint8Array([0xff, 0xd8, 0xff]) },
  },
  {
    topic: '/depth/compressedDepth', schemas: ROS('sensor_msgs/CompressedImage'),
    message: { header, format: '32FC1; compressedDepth png', data: depthPayload() },
    expected: {
      kind: 'compressed-image', stamp: STAMP_NS, frameId: 'base_link', format: 'png', formatText: '32FC1; compressedDepth png',
      depth: { encoding: '32FC1', compression: 'png', quantization: [4.5, -0.25] }, data: new Uint8Array(PNG),
    },
  },
  {
    topic: '/fox_png', schemas: FOX('foxglove.CompressedImage'),
    message: { timestamp: STAMP, frame_id: 'cam', format: 'png', data: new Uint8Array(PNG) },
    expected: { kind: 'compressed-image', stamp: STAMP_NS, frameId: 'cam', format: 'png', formatText: 'png', data: new Uint8Array(PNG) },
  },
  {
    topic: '/camera_info', schemas: ROS('sensor_msgs/CameraInfo'),
    message: {},
    messages: {
      ros1: { header, height: 480, width: 640, distortion_model: 'plumb_bob', D: [0.1, 0, 0, 0, 0], K: [500, 0, 320, 0, 500, 240, 0, 0, 1], R: [1, 0, 0, 0, 1, 0, 0, 0, 1], P: [500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0] },
      cdr: { header, height: 480, width: 640, distortion_model: 'plumb_bob', d: [0.1, 0, 0, 0, 0], k: [500, 0, 320, 0, 500, 240, 0, 0, 1], r: [1, 0, 0, 0, 1, 0, 0, 0, 1], p: [500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0] },
    },
    expected: {
      kind: 'camera-calibration', stamp: STAMP_NS, frameId: 'base_link', width: 640, height: 480, distortionModel: 'plumb_bob',
      D: [0.1, 0, 0, 0, 0], K: [500, 0, 320, 0, 500, 240, 0, 0, 1], R: [1, 0, 0, 0, 1, 0, 0, 0, 1], P: [500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0],
    },
  },
  {
    topic: '/fox_calibration', schemas: FOX('foxglove.CameraCalibration'),
    message: { timestamp: STAMP, frame_id: 'cam', width: 4, height: 3, distortion_model: 'rational_polynomial', D: [], K: [1, 0, 2, 0, 1, 1.5, 0, 0, 1], R: [], P: [] },
    expected: { kind: 'camera-calibration', stamp: STAMP_NS, frameId: 'cam', width: 4, height: 3, distortionModel: 'rational_polynomial', D: [], K: [1, 0, 2, 0, 1, 1.5, 0, 0, 1], R: [], P: [] },
  },
  {
    topic: '/goal', schemas: ROS('geometry_msgs/PoseStamped'), message: { header, pose: POSE },
    expected: { kind: 'pose', stamp: STAMP_NS, frameId: 'base_link', pose: POSE },
  },
  {
    topic: '/amcl_pose', schemas: ROS('geometry_msgs/PoseWithCovarianceStamped'), message: { header, pose: { pose: POSE, covariance: cov6 } },
    expected: { kind: 'pose', stamp: STAMP_NS, frameId: 'base_link', pose: POSE, covariance: cov6 },
  },
  {
    topic: '/fox_pose', schemas: FOX('foxglove.PoseInFrame'), message: { timestamp: STAMP, frame_id: 'map', pose: POSE },
    expected: { kind: 'pose', stamp: STAMP_NS, frameId: 'map', pose: POSE },
  },
  {
    topic: '/particles', schemas: ROS('geometry_msgs/PoseArray'), message: { header, poses: [POSE, IDENTITY] },
    expected: { kind: 'poses', stamp: STAMP_NS, frameId: 'base_link', poses: [POSE, IDENTITY] },
  },
  {
    topic: '/fox_poses', schemas: FOX('foxglove.PosesInFrame'), message: { timestamp: STAMP, frame_id: 'map', poses: [IDENTITY, POSE] },
    expected: { kind: 'poses', stamp: STAMP_NS, frameId: 'map', poses: [IDENTITY, POSE] },
  },
  {
    topic: '/plan', schemas: ROS('nav_msgs/Path'), message: { header: { stamp: STAMP, frame_id: 'map' }, poses: [{ header: { stamp: { sec: 1, nsec: 2 }, frame_id: 'map' }, pose: POSE }] },
    expected: { kind: 'path', stamp: STAMP_NS, frameId: 'map', poses: [{ kind: 'pose', stamp: 1_000_000_002n, frameId: 'map', pose: POSE }] },
  },
  {
    topic: '/odom', schemas: ROS('nav_msgs/Odometry'),
    message: { header: { stamp: STAMP, frame_id: 'odom' }, child_frame_id: 'base_link', pose: { pose: POSE, covariance: cov6 }, twist: { twist: { linear: { x: 1, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0.5 } }, covariance: cov6 } },
    expected: { kind: 'odometry', stamp: STAMP_NS, frameId: 'odom', childFrameId: 'base_link', pose: POSE, poseCovariance: cov6, linearVelocity: { x: 1, y: 0, z: 0 }, angularVelocity: { x: 0, y: 0, z: 0.5 }, velocityCovariance: cov6 },
  },
  {
    topic: '/fox_odom', schemas: FOX('foxglove.Odometry'),
    message: { timestamp: STAMP, frame_id: 'odom', body_frame_id: 'base_link', pose: POSE, linear_velocity: { x: 2, y: 0, z: 0 }, angular_velocity: { x: 0, y: 0, z: -1 }, pose_covariance: [], velocity_covariance: [] },
    expected: { kind: 'odometry', stamp: STAMP_NS, frameId: 'odom', childFrameId: 'base_link', pose: POSE, poseCovariance: [], linearVelocity: { x: 2, y: 0, z: 0 }, angularVelocity: { x: 0, y: 0, z: -1 }, velocityCovariance: [] },
  },
  {
    topic: '/map', schemas: ROS('nav_msgs/OccupancyGrid'),
    message: { header: { stamp: STAMP, frame_id: 'map' }, info: { map_load_time: STAMP, resolution: 0.25, width: 3, height: 2, origin: POSE }, data: [-1, 0, 100, 50, 0, -1] },
    expected: { kind: 'occupancy-grid', stamp: STAMP_NS, frameId: 'map', origin: POSE, resolution: 0.25, width: 3, height: 2, data: new Int8Array([-1, 0, 100, 50, 0, -1]) },
  },
  {
    topic: '/map_updates', schemas: ROS('map_msgs/OccupancyGridUpdate'),
    message: { header: { stamp: STAMP, frame_id: 'map' }, x: 1, y: 0, width: 2, height: 1, data: [100, -1] },
    expected: { kind: 'occupancy-grid-update', stamp: STAMP_NS, frameId: 'map', x: 1, y: 0, width: 2, height: 1, data: new Int8Array([100, -1]) },
  },
  {
    topic: '/grid', schemas: FOX('foxglove.Grid'),
    message: { timestamp: STAMP, frame_id: 'map', pose: POSE, column_count: 2, cell_size: { x: 0.5, y: 0.5 }, row_stride: 4, cell_stride: 2, fields: [{ name: 'elevation', offset: 0, type: 4 }], data: new Uint8Array(12) },
    expected: { kind: 'grid', stamp: STAMP_NS, frameId: 'map', pose: POSE, columnCount: 2, rowCount: 3, cellSize: { x: 0.5, y: 0.5 }, rowStride: 4, cellStride: 2, fields: [{ name: 'elevation', offset: 0, type: 'int16', count: 1 }], data: new Uint8Array(12) },
  },
  {
    topic: '/voxels', schemas: FOX('foxglove.VoxelGrid'),
    message: { timestamp: STAMP, frame_id: 'map', pose: IDENTITY, row_count: 2, column_count: 2, cell_size: { x: 1, y: 1, z: 0.5 }, slice_stride: 4, row_stride: 2, cell_stride: 1, fields: [{ name: 'occupied', offset: 0, type: 1 }], data: new Uint8Array([1, 0, 0, 1, 1, 1, 0, 0]) },
    expected: { kind: 'voxel-grid', stamp: STAMP_NS, frameId: 'map', pose: IDENTITY, rowCount: 2, columnCount: 2, sliceCount: 2, cellSize: { x: 1, y: 1, z: 0.5 }, sliceStride: 4, rowStride: 2, cellStride: 1, fields: [{ name: 'occupied', offset: 0, type: 'uint8', count: 1 }], data: new Uint8Array([1, 0, 0, 1, 1, 1, 0, 0]) },
  },
  {
    topic: '/robot_description', schemas: ROS('std_msgs/String'), message: { data: '<robot name="r"><link name="base_link"/></robot>' },
    expected: { kind: 'robot-description', urdf: '<robot name="r"><link name="base_link"/></robot>' },
  },
  {
    topic: '/joint_states', schemas: ROS('sensor_msgs/JointState'),
    message: { header, name: ['shoulder', 'elbow'], position: [0.5, -1], velocity: [0.25, 0], effort: [] },
    expected: { kind: 'joint-states', stamp: STAMP_NS, joints: [{ name: 'shoulder', position: 0.5, velocity: 0.25, effort: NaN }, { name: 'elbow', position: -1, velocity: 0, effort: NaN }] },
  },
  {
    topic: '/fox_joints', schemas: FOX('foxglove.JointStates'),
    message: { timestamp: STAMP, joints: [{ name: 'wheel', position: 3, velocity: 1, acceleration: 0, effort: 2 }] },
    expected: { kind: 'joint-states', stamp: STAMP_NS, joints: [{ name: 'wheel', position: 3, velocity: 1, effort: 2 }] },
  },
  {
    topic: '/fix', schemas: ROS('sensor_msgs/NavSatFix'),
    message: { header: { stamp: STAMP, frame_id: 'gps' }, status: { status: 2, service: 1 }, latitude: 60.1699, longitude: 24.9384, altitude: 25.5, position_covariance: [1, 0, 0, 0, 1, 0, 0, 0, 4], position_covariance_type: 2 },
    expected: { kind: 'gnss-fix', stamp: STAMP_NS, frameId: 'gps', latitude: 60.1699, longitude: 24.9384, altitude: 25.5, positionCovariance: [1, 0, 0, 0, 1, 0, 0, 0, 4], covarianceType: 'diagonal-known', status: 'gbas-fix' },
  },
  {
    topic: '/fox_fix', schemas: FOX('foxglove.LocationFix'),
    message: { timestamp: STAMP, frame_id: 'gps', latitude: -33.5, longitude: 151.25, altitude: 10, position_covariance: [], position_covariance_type: 0 },
    expected: { kind: 'gnss-fix', stamp: STAMP_NS, frameId: 'gps', latitude: -33.5, longitude: 151.25, altitude: 10, positionCovariance: [], covarianceType: 'unknown', status: 'unknown' },
  },
  {
    topic: '/tf_static', schemas: ROS('tf2_msgs/TFMessage'),
    message: { transforms: [{ header, child_frame_id: 'imu', transform: { translation: { x: 0.1, y: 0, z: 0.2 }, rotation: { x: 0, y: 0, z: 0, w: 1 } } }] },
    expected: { kind: 'frame-transforms', isStatic: true, transforms: [{ stamp: STAMP_NS, parentFrameId: 'base_link', childFrameId: 'imu', translation: { x: 0.1, y: 0, z: 0.2 }, rotation: { x: 0, y: 0, z: 0, w: 1 } }] },
  },
  {
    topic: '/fox_tf', schemas: FOX('foxglove.FrameTransforms'),
    message: { transforms: [{ timestamp: STAMP, parent_frame_id: 'map', child_frame_id: 'odom', translation: { x: 5, y: 6, z: 0 }, rotation: POSE.orientation }] },
    expected: { kind: 'frame-transforms', isStatic: false, transforms: [{ stamp: STAMP_NS, parentFrameId: 'map', childFrameId: 'odom', translation: { x: 5, y: 6, z: 0 }, rotation: POSE.orientation }] },
  },
];

async function roundTrip(): Promise<McapMessage[]> {
  const b = await McapBuilder.create();
  let t = 0n;
  for (const c of CASES) {
    for (const [encoding, schemaName] of Object.entries(c.schemas) as [WireEncoding, string][]) {
      const ch = await b.addChannel({ topic: c.topic, encoding, schemaName });
      await b.write(ch, t++, c.messages?.[encoding] ?? c.message);
    }
  }
  const rec = await openMcap(await b.finish());
  const out: McapMessage[] = [];
  for await (const m of rec.readMessages()) out.push(m);
  return out;
}

describe('canonical forms through real encodings', async () => {
  const messages = await roundTrip();
  const decoder = new MessageDecoder();
  const byTopic = (topic: string) => messages.filter((m) => m.topic === topic);

  test.each(CASES.map((c) => [c.topic, c] as const))('%s', (topic, c) => {
    const ms = byTopic(topic);
    expect(ms.map((m) => m.channel.messageEncoding).sort()).toEqual(Object.keys(c.schemas).sort());
    for (const m of ms) {
      const res = decoder.decode(m.channel, m.data);
      expect(res.status, `${m.channel.messageEncoding}: ${res.status === 'ok' ? '' : res.reason}`).toBe('ok');
      expectSame(res.status === 'ok' ? res.message : undefined, c.expected, `${topic} (${m.channel.messageEncoding})`);
    }
  });
});

describe('the seam never throws', () => {
  const channel = (over: object) => ({ topic: '/x', messageEncoding: 'cdr', schemaName: 'sensor_msgs/msg/PointCloud2', schemaEncoding: 'ros2msg', schema: { data: new Uint8Array() }, ...over });

  test('std_msgs/String elsewhere than robot_description, unknown schemas and encodings are skipped with a reason', async () => {
    const b = await McapBuilder.create();
    const chatter = await b.addChannel({ topic: '/chatter', encoding: 'ros1', schemaName: 'std_msgs/String' });
    await b.write(chatter, 1n, { data: 'hello' });
    const rec = await openMcap(await b.finish());
    const [m] = await (async () => { const a = []; for await (const x of rec.readMessages()) a.push(x); return a; })();
    const d = new MessageDecoder();
    expect(d.decode(m.channel, m.data)).toEqual({ status: 'skipped', reason: 'std_msgs/String is only read on a robot_description topic' });
    expect(d.decodeRaw(m.channel, m.data)).toEqual({ status: 'ok', value: { data: 'hello' } });
    const weird = channel({ messageEncoding: 'flatbuffer', schemaEncoding: 'flatbuffer', schemaName: 'foxglove.PointCloud' });
    const r = d.decode(weird, new Uint8Array(4));
    expect(r.status).toBe('skipped');
    expect((r as { reason: string }).reason).toMatch(/^no decoder for message encoding 'flatbuffer' with schema encoding 'flatbuffer' \(known: ros1\/ros1msg, cdr\/ros2msg, cdr\/ros2idl, protobuf\/protobuf, json\/jsonschema, json\/\)/);
    expect(d.skipped().map((s) => s.topic)).toEqual(['/chatter', '/x']);
  });

  test('a schema that does not parse is a skip; a truncated or self-contradicting message is an error', () => {
    const d = new MessageDecoder();
    const broken = channel({ schema: { data: new TextEncoder().encode('this is not ! a msg definition [[[') } });
    const s = d.decode(broken, new Uint8Array(8));
    expect(s.status).toBe('skipped');
    expect((s as { reason: string }).reason).toMatch(/the ros2msg schema of sensor_msgs\/msg\/PointCloud2 could not be parsed/);

    const text = 'uint32 height\nuint32 width\nuint32 point_step\nuint32 row_step\nuint8[] data';
    const ok = channel({ schemaEncoding: 'ros2msg', schema: { data: new TextEncoder().encode(text) } });
    // CDR header + height 1, width 4, point_step 16, row_step 64, then only 3 data bytes.
    const bytes = new Uint8Array([0, 1, 0, 0, 1, 0, 0, 0, 4, 0, 0, 0, 16, 0, 0, 0, 64, 0, 0, 0, 3, 0, 0, 0, 1, 2, 3]);
    const e = d.decode(ok, bytes);
    expect(e).toEqual({ status: 'error', reason: '/x (sensor_msgs/msg/PointCloud2): data holds 3 bytes, fewer than row_step × height (64)' });
    const t = d.decode(ok, bytes.subarray(0, 10));
    expect(t.status).toBe('error');
    expect((t as { reason: string }).reason).toMatch(/^\/x: the message could not be decoded: /);
  });
});
