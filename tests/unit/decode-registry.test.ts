import { describe, expect, test, vi } from 'vitest';
import {
  DecoderRegistry, MessageDecoder, canonicalMapperFor, defaultDecoderRegistry, normalizeSchemaName, type DecoderFactory,
} from '../../src/sources/decode/index';

describe('schema names', () => {
  test.each([
    ['sensor_msgs/msg/PointCloud2', 'sensor_msgs/PointCloud2'],
    ['sensor_msgs/PointCloud2', 'sensor_msgs/PointCloud2'],
    ['sensor_msgs::msg::PointCloud2', 'sensor_msgs/PointCloud2'],
    ['visualization_msgs.MarkerArray', 'visualization_msgs/MarkerArray'],
    ['foxglove.SceneUpdate', 'foxglove.SceneUpdate'],
    ['foxglove_msgs/msg/SceneUpdate', 'foxglove.SceneUpdate'],
    ['foxglove_msgs/SceneUpdate', 'foxglove.SceneUpdate'],
    ['Unqualified', 'Unqualified'],
    ['a/b/c/d', 'a/b/c/d'],
  ])('%s -> %s', (name, normal) => {
    expect(normalizeSchemaName(name)).toBe(normal);
  });
});

describe('decoder registry', () => {
  const json = (obj: unknown) => new TextEncoder().encode(JSON.stringify(obj));

  function counting(encoding: string): DecoderFactory & { create: ReturnType<typeof vi.fn> } {
    return {
      messageEncoding: encoding,
      schemaEncodings: ['x'],
      create: vi.fn(() => (data: Uint8Array) => JSON.parse(new TextDecoder().decode(data)) as unknown),
    };
  }

  test('a decoder is built once per channel and reused', () => {
    const f = counting('custom');
    const decoder = new MessageDecoder(new DecoderRegistry().register(f));
    const a = { topic: '/a', messageEncoding: 'custom', schemaName: 'geometry_msgs/PoseStamped', schemaEncoding: 'x' };
    const b = { ...a, topic: '/b' };
    for (let i = 0; i < 3; i++) {
      const res = decoder.decode(a, json({ header: { stamp: { sec: i, nsec: 0 }, frame_id: 'map' }, pose: {} }));
      expect(res).toMatchObject({ status: 'ok', message: { kind: 'pose', stamp: BigInt(i) * 1_000_000_000n, frameId: 'map' } });
    }
    expect(f.create).toHaveBeenCalledTimes(1);
    decoder.decode(b, json({}));
    expect(f.create).toHaveBeenCalledTimes(2);
  });

  test('a factory registered for one schema name wins over the encoding-wide one', () => {
    const general = counting('custom');
    const special = counting('custom');
    const reg = new DecoderRegistry().register(general).register(special, { schemaName: 'special/Type' });
    expect(typeof reg.build('custom', 'x', 'special/Type', new Uint8Array())).toBe('function');
    expect(special.create).toHaveBeenCalledTimes(1);
    expect(general.create).not.toHaveBeenCalled();
    reg.build('custom', 'x', 'other/Type', new Uint8Array());
    expect(general.create).toHaveBeenCalledTimes(1);
  });

  test('schemaless JSON decodes; JSON Schema base64 fields become bytes', () => {
    const reg = defaultDecoderRegistry();
    const plain = reg.build('json', '', '', new Uint8Array());
    expect(typeof plain === 'function' && plain(json({ a: [1, 2] }))).toEqual({ a: [1, 2] });
    const schema = json({ type: 'object', properties: { blobs: { type: 'array', items: { type: 'object', properties: { data: { type: 'string', contentEncoding: 'base64' } } } } } });
    const withSchema = reg.build('json', 'jsonschema', 'T', schema);
    expect(typeof withSchema === 'function' && withSchema(json({ blobs: [{ data: btoa('\x01\x02\xff') }] }))).toEqual({ blobs: [{ data: new Uint8Array([1, 2, 255]) }] });
  });

  test('every listed schema family has a canonical form, under ROS 1, ROS 2 and Foxglove spellings', () => {
    const names = [
      'tf2_msgs/msg/TFMessage', 'geometry_msgs/TransformStamped', 'foxglove.FrameTransform', 'foxglove.FrameTransforms',
      'sensor_msgs/msg/PointCloud2', 'foxglove.PointCloud', 'sensor_msgs/LaserScan', 'foxglove.LaserScan', 'sensor_msgs/msg/Image',
      'sensor_msgs/CompressedImage', 'foxglove.RawImage', 'foxglove.CompressedImage', 'sensor_msgs/msg/CameraInfo', 'foxglove.CameraCalibration',
      'geometry_msgs/msg/PoseStamped', 'geometry_msgs/PoseArray', 'foxglove.PosesInFrame', 'visualization_msgs/msg/Marker',
      'visualization_msgs/MarkerArray', 'foxglove_msgs/msg/SceneUpdate', 'nav_msgs/msg/OccupancyGrid', 'map_msgs/msg/OccupancyGridUpdate',
      'foxglove.Grid', 'foxglove.VoxelGrid', 'sensor_msgs/msg/JointState', 'sensor_msgs/NavSatFix', 'foxglove.LocationFix',
      'nav_msgs/msg/Odometry', 'nav_msgs/Path',
    ];
    for (const n of names) expect(typeof canonicalMapperFor(n, '/t'), n).toBe('function');
    expect(typeof canonicalMapperFor('std_msgs/msg/String', '/ns/robot_description')).toBe('function');
    expect(canonicalMapperFor('std_msgs/msg/String', '/robot_description_semantic')).toEqual({ reason: 'std_msgs/msg/String is only read on a robot_description topic' });
    expect(canonicalMapperFor('sensor_msgs/msg/Imu', '/imu')).toEqual({ reason: 'no canonical form for sensor_msgs/msg/Imu' });
  });
});
