import { describe, expect, test } from 'vitest';
import zstd from '@foxglove/wasm-zstd';
import { openMcap, type McapMessage } from '../../src/sources/mcap/index';
import { McapBuilder, type ChannelSpec, type ChunkCompression } from '../../src/sources/mcap/write';
import { MessageDecoder } from '../../src/sources/decode/index';
import {
  STAMP, STAMP_NS, expectedCloud, expectedMarkerScene, expectedScene, foxglovePointCloud, markerArray, pointCloud2, sceneUpdate,
} from '../fixtures/mcap/samples';
import { expectSame } from '../fixtures/mcap/compare';

// A point cloud, a marker array and a scene update written through every encoding (ros1, cdr,
// protobuf, json), each in every chunk compression, read back by both readers, must decode
// to the same hand-written canonical objects.

interface Case { spec: Omit<ChannelSpec, 'topic'>; message: () => object; expected: () => unknown }

const CASES: Record<string, Case> = {
  'ros1 sensor_msgs/PointCloud2': { spec: { encoding: 'ros1', schemaName: 'sensor_msgs/PointCloud2' }, message: pointCloud2, expected: expectedCloud },
  'cdr sensor_msgs/msg/PointCloud2': { spec: { encoding: 'cdr', schemaName: 'sensor_msgs/msg/PointCloud2' }, message: pointCloud2, expected: expectedCloud },
  'protobuf sensor_msgs.PointCloud2': { spec: { encoding: 'protobuf', schemaName: 'sensor_msgs/PointCloud2' }, message: pointCloud2, expected: expectedCloud },
  'json sensor_msgs/PointCloud2': { spec: { encoding: 'json', schemaName: 'sensor_msgs/PointCloud2' }, message: pointCloud2, expected: expectedCloud },
  'ros1 foxglove_msgs/PointCloud': { spec: { encoding: 'ros1', schemaName: 'foxglove_msgs/PointCloud' }, message: foxglovePointCloud, expected: expectedCloud },
  'cdr foxglove_msgs/msg/PointCloud': { spec: { encoding: 'cdr', schemaName: 'foxglove_msgs/msg/PointCloud' }, message: foxglovePointCloud, expected: expectedCloud },
  'protobuf foxglove.PointCloud': { spec: { encoding: 'protobuf', schemaName: 'foxglove.PointCloud' }, message: foxglovePointCloud, expected: expectedCloud },
  'json foxglove.PointCloud': { spec: { encoding: 'json', schemaName: 'foxglove.PointCloud' }, message: foxglovePointCloud, expected: expectedCloud },
  'ros1 visualization_msgs/MarkerArray': { spec: { encoding: 'ros1', schemaName: 'visualization_msgs/MarkerArray' }, message: markerArray, expected: expectedMarkerScene },
  'cdr visualization_msgs/msg/MarkerArray': { spec: { encoding: 'cdr', schemaName: 'visualization_msgs/msg/MarkerArray' }, message: markerArray, expected: expectedMarkerScene },
  'protobuf visualization_msgs.MarkerArray': { spec: { encoding: 'protobuf', schemaName: 'visualization_msgs/MarkerArray' }, message: markerArray, expected: expectedMarkerScene },
  'json visualization_msgs/MarkerArray': { spec: { encoding: 'json', schemaName: 'visualization_msgs/MarkerArray' }, message: markerArray, expected: expectedMarkerScene },
  'ros1 foxglove_msgs/SceneUpdate': { spec: { encoding: 'ros1', schemaName: 'foxglove_msgs/SceneUpdate' }, message: sceneUpdate, expected: expectedScene },
  'cdr foxglove_msgs/msg/SceneUpdate': { spec: { encoding: 'cdr', schemaName: 'foxglove_msgs/msg/SceneUpdate' }, message: sceneUpdate, expected: expectedScene },
  'protobuf foxglove.SceneUpdate': { spec: { encoding: 'protobuf', schemaName: 'foxglove.SceneUpdate' }, message: sceneUpdate, expected: expectedScene },
  'json foxglove.SceneUpdate': { spec: { encoding: 'json', schemaName: 'foxglove.SceneUpdate' }, message: sceneUpdate, expected: expectedScene },
};

async function zstdCompressor(): Promise<ChunkCompression> {
  await zstd.isLoaded;
  return (data) => ({ compression: 'zstd', compressedData: new Uint8Array(zstd.compress(data, 3)) });
}

async function writeAll(compression: ChunkCompression): Promise<Uint8Array> {
  const b = await McapBuilder.create({ compression, chunkSize: 4096 });
  let t = 1000n;
  for (const [name, c] of Object.entries(CASES)) {
    const ch = await b.addChannel({ topic: `/${name.replace(/[^a-zA-Z0-9]+/g, '_')}`, ...c.spec });
    await b.write(ch, t++, c.message());
  }
  return b.finish();
}

async function readBack(bytes: Uint8Array, mode: 'indexed' | 'streamed'): Promise<McapMessage[]> {
  const rec = await openMcap(bytes, { mode });
  expect(rec.mode).toBe(mode);
  const out: McapMessage[] = [];
  for await (const m of rec.readMessages()) out.push(m);
  return out;
}

const names = Object.keys(CASES);

describe.each(['lz4', 'zstd', 'none'] as const)('%s chunks', (compressionName) => {
  test.each(['indexed', 'streamed'] as const)('every encoding decodes to the same canonical objects (%s reader)', async (mode) => {
    const compression = compressionName === 'zstd' ? await zstdCompressor() : compressionName;
    const bytes = await writeAll(compression);
    const messages = await readBack(bytes, mode);
    expect(messages).toHaveLength(names.length);
    const decoder = new MessageDecoder();
    messages.forEach((m) => {
      const name = names[Number(m.logTime - 1000n)];
      expect(m.topic).toBe(`/${name.replace(/[^a-zA-Z0-9]+/g, '_')}`);
      expect(m.channel.messageEncoding).toBe(CASES[name].spec.encoding);
      const res = decoder.decode(m.channel, m.data);
      expect(res.status, `${name}: ${res.status === 'ok' ? '' : res.reason}`).toBe('ok');
      expectSame(res.status === 'ok' ? res.message : undefined, CASES[name].expected(), name);
    });
    expect(decoder.skipped()).toEqual([]);
  });
});

test('schema names and encodings land in the file as each ecosystem writes them', async () => {
  const rec = await openMcap(await writeAll('lz4'));
  const seen = Object.fromEntries(rec.channels.map((c) => [c.topic, `${c.messageEncoding} ${c.schemaEncoding} ${c.schemaName}`]));
  expect(seen['/ros1_sensor_msgs_PointCloud2']).toBe('ros1 ros1msg sensor_msgs/PointCloud2');
  expect(seen['/cdr_sensor_msgs_msg_PointCloud2']).toBe('cdr ros2msg sensor_msgs/msg/PointCloud2');
  expect(seen['/protobuf_foxglove_SceneUpdate']).toBe('protobuf protobuf foxglove.SceneUpdate');
  expect(seen['/protobuf_visualization_msgs_MarkerArray']).toBe('protobuf protobuf visualization_msgs.MarkerArray');
  expect(seen['/json_foxglove_PointCloud']).toBe('json jsonschema foxglove.PointCloud');
  const cdrText = new TextDecoder().decode(rec.channels.find((c) => c.topic === '/cdr_sensor_msgs_msg_PointCloud2')!.schema!.data);
  expect(cdrText).toMatch(/^std_msgs\/Header header$/m);
  expect(cdrText).toMatch(/^MSG: std_msgs\/Header\nbuiltin_interfaces\/Time stamp$/m);
});

test('point cloud data stays a view of the message bytes for the binary encodings', async () => {
  const messages = await readBack(await writeAll('lz4'), 'indexed');
  const decoder = new MessageDecoder();
  let views = 0;
  for (const m of messages) {
    const res = decoder.decode(m.channel, m.data);
    if (res.status !== 'ok' || res.message.kind !== 'point-cloud') continue;
    if (m.channel.messageEncoding === 'json') {
      expect(res.message.data.buffer).not.toBe(m.data.buffer); // base64 text has to be decoded
    } else {
      expect(res.message.data.buffer).toBe(m.data.buffer);
      expect(res.message.data.byteOffset).toBeGreaterThan(m.data.byteOffset);
      views++;
    }
  }
  expect(views).toBe(6);
});

// A ROS 2 IDL schema (as rosbag2 stores for IDL-defined types), written and read through it.
const TRANSFORM_IDL = [
  ['geometry_msgs/msg/TransformStamped', 'module geometry_msgs { module msg { struct TransformStamped { std_msgs::msg::Header header; string child_frame_id; geometry_msgs::msg::Transform transform; }; }; };'],
  ['std_msgs/msg/Header', 'module std_msgs { module msg { struct Header { builtin_interfaces::msg::Time stamp; string frame_id; }; }; };'],
  ['builtin_interfaces/msg/Time', 'module builtin_interfaces { module msg { struct Time { int32 sec; uint32 nanosec; }; }; };'],
  ['geometry_msgs/msg/Transform', 'module geometry_msgs { module msg { struct Transform { geometry_msgs::msg::Vector3 translation; geometry_msgs::msg::Quaternion rotation; }; }; };'],
  ['geometry_msgs/msg/Vector3', 'module geometry_msgs { module msg { struct Vector3 { double x; double y; double z; }; }; };'],
  ['geometry_msgs/msg/Quaternion', 'module geometry_msgs { module msg { struct Quaternion { double x; double y; double z; double w; }; }; };'],
].map(([name, body]) => `${'='.repeat(80)}\nIDL: ${name}\n${body}`).join('\n');

test('cdr with a ros2idl schema decodes through the IDL parser', async () => {
  const b = await McapBuilder.create();
  const ch = await b.addChannel({
    topic: '/tf_static', encoding: 'cdr', schemaName: 'geometry_msgs/msg/TransformStamped', schema: { encoding: 'ros2idl', text: TRANSFORM_IDL },
  });
  await b.write(ch, 1n, {
    header: { stamp: STAMP, frame_id: 'base_link' }, child_frame_id: 'camera',
    transform: { translation: { x: 0.5, y: -0.25, z: 1.5 }, rotation: { x: 0, y: 0, z: Math.SQRT1_2, w: Math.SQRT1_2 } },
  });
  const [m] = await readBack(await b.finish(), 'indexed');
  expect(m.channel.schemaEncoding).toBe('ros2idl');
  const res = new MessageDecoder().decode(m.channel, m.data);
  expectSame(res, {
    status: 'ok',
    message: {
      kind: 'frame-transforms', isStatic: true,
      transforms: [{ stamp: STAMP_NS, parentFrameId: 'base_link', childFrameId: 'camera', translation: { x: 0.5, y: -0.25, z: 1.5 }, rotation: { x: 0, y: 0, z: Math.SQRT1_2, w: Math.SQRT1_2 } }],
    },
  });
});
