import { describe, expect, test } from 'vitest';
import { backoffDelayMs, describeChannel, TimeResetDetector } from '../../src/sources/live/index';
import { StatusLog } from '../../src/sources/live/status-log';
import { MessageDecoder } from '../../src/sources/decode/index';
import { openMcap } from '../../src/sources/mcap/index';
import { McapBuilder } from '../../src/sources/mcap/write';

// The live client's pure parts: reconnect delays, the time-reset rule, advertised channels in
// the decode seam's terms, and the status list.

describe('backoffDelayMs', () => {
  test('doubles from 0.5 s to a 10 s cap; jitter keeps at least half the delay', () => {
    const full = Array.from({ length: 8 }, (_, n) => backoffDelayMs(n, { random: () => 1 }));
    expect(full).toEqual([500, 1000, 2000, 4000, 8000, 10_000, 10_000, 10_000]);
    expect(backoffDelayMs(3, { random: () => 0 })).toBe(2000);
    expect(backoffDelayMs(3, { random: () => 0.5 })).toBe(3000);
    for (let i = 0; i < 100; i++) {
      const d = backoffDelayMs(10);
      expect(d).toBeGreaterThanOrEqual(5000);
      expect(d).toBeLessThanOrEqual(10_000);
    }
  });
});

describe('TimeResetDetector', () => {
  const S = 1_000_000_000n;

  test('small reorderings pass; a jump back beyond the threshold is reported once, from the high-water mark', () => {
    const d = new TimeResetDetector(S);
    expect(d.observe(100n * S)).toBeUndefined();
    expect(d.observe(101n * S)).toBeUndefined();
    expect(d.observe(100n * S + 500_000_000n)).toBeUndefined(); // 0.5 s behind: a late topic
    expect(d.latestNs).toBe(101n * S);
    expect(d.observe(50n * S)).toEqual({ fromNs: 101n * S, toNs: 50n * S });
    expect(d.observe(50n * S + 1n)).toBeUndefined();
    expect(d.latestNs).toBe(50n * S + 1n);
  });

  test('a new session id is a restart; the same one or none is not', () => {
    const d = new TimeResetDetector(S);
    expect(d.observeSession('a')).toBe(false);
    d.observe(100n * S);
    expect(d.observeSession('a')).toBe(false);
    expect(d.observeSession(undefined)).toBe(false);
    expect(d.observeSession('b')).toBe(true);
    // The new session's first time sets the mark; it is not compared with the old one.
    expect(d.observe(1n * S)).toBeUndefined();
  });
});

describe('describeChannel', () => {
  test('a protobuf schema arrives base64 and decodes like the FileDescriptorSet of the MCAP path', async () => {
    const b = await McapBuilder.create();
    await b.addChannel({ topic: '/scene', encoding: 'protobuf', schemaName: 'foxglove.SceneUpdate' });
    const [ch] = (await openMcap(await b.finish())).channels;
    const schema = Buffer.from(ch.schema!.data).toString('base64');
    const withEncoding = describeChannel({ id: 1, topic: '/scene', encoding: 'protobuf', schemaName: 'foxglove.SceneUpdate', schema, schemaEncoding: 'protobuf' });
    const legacy = describeChannel({ id: 1, topic: '/scene', encoding: 'protobuf', schemaName: 'foxglove.SceneUpdate', schema });
    for (const d of [withEncoding, legacy]) {
      expect(d.problem).toBeUndefined();
      expect(d.description.schemaEncoding).toBe('protobuf');
      expect(d.description.schema!.data).toEqual(ch.schema!.data);
      expect(new MessageDecoder().unsupportedReason(d.description)).toBeUndefined();
    }
  });

  test('text schemas become their UTF-8 bytes; schemaless json has no schema; bad base64 is a problem', () => {
    const ros = describeChannel({ id: 2, topic: '/tf', encoding: 'cdr', schemaName: 'tf2_msgs/msg/TFMessage', schema: 'geometry_msgs/TransformStamped[] transforms' });
    expect(ros.description.schemaEncoding).toBe('ros2msg');
    expect(new TextDecoder().decode(ros.description.schema!.data)).toBe('geometry_msgs/TransformStamped[] transforms');
    const json = describeChannel({ id: 3, topic: '/j', encoding: 'json', schemaName: 'x', schema: '' });
    expect(json.description).toMatchObject({ schemaEncoding: '', schema: undefined });
    const bad = describeChannel({ id: 4, topic: '/p', encoding: 'protobuf', schemaName: 'foxglove.Grid', schema: '!!not base64!!' });
    expect(bad.problem).toBe('/p: the protobuf schema of foxglove.Grid is not valid base64');
  });
});

describe('StatusLog', () => {
  test('bounded, replaced by id, removed by id, and secrets masked', () => {
    const log = new StatusLog(3);
    const add = (message: string, id?: string, source: 'server' | 'client' = 'server') =>
      log.add({ level: 'info', message, source, atMs: 0, ...(id ? { id } : {}) });
    add('one'); add('two', 'x'); add('three', 'x'); add('four', 'y'); add('five ws://h/?token=abc', undefined, 'client');
    expect(log.list().map((s) => s.message)).toEqual(['three', 'four', 'five ws://h/?token=…']);
    log.remove(['x']);
    expect(log.list().map((s) => s.message)).toEqual(['four', 'five ws://h/?token=…']);
  });
});
