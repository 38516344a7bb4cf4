import { afterEach, describe, expect, test } from 'vitest';
import type { TimedMessage } from '../../src/core/player/source';
import type { LiveTopic } from '../../src/sources/live/index';
import { expectSame } from '../fixtures/mcap/compare';
import { expectedCloud, expectedScene } from '../fixtures/mcap/samples';
import { LiveFixture, STEP, T0, liveRecording, waitFor } from '../support/live';

// The live client against the replay server on a loopback socket: what is advertised, what
// is subscribed, and the canonical objects that come out, compared with the values written.

const fx = new LiveFixture();
afterEach(() => fx.cleanup());

async function drainUntil(client: ReturnType<LiveFixture['client']>, count: number): Promise<TimedMessage[]> {
  const out: TimedMessage[] = [];
  await waitFor(() => { out.push(...client.drain()); return out.length >= count; }, `${count} messages`);
  return out;
}

describe('LiveClient over a replay server', () => {
  test('subscribes to every decodable channel and decodes TF, a cdr PointCloud2 and a protobuf SceneUpdate to the values written', async () => {
    const server = await fx.server({ recording: await liveRecording({ tf: 5, points: 1, scene: 1, chatter: 2 }) });
    const client = fx.client(server.url);
    const states: string[] = [];
    client.on('state', (s) => states.push(s.state));
    let advertised: LiveTopic[] = [];
    client.on('advertise', (a) => { advertised = a.topics; });
    await server.whenSubscribed(3);
    expect(await server.play()).toBe(9);
    const messages = await drainUntil(client, 7);

    expect(states).toEqual(['connected']);
    expect(advertised.map((t) => [t.topic, t.subscribed])).toEqual([['/chatter', false], ['/points', true], ['/scene', true], ['/tf', true]]);
    expect(client.skipped()).toEqual([{ topic: '/chatter', schemaName: 'std_msgs/String', reason: 'std_msgs/String is only read on a robot_description topic' }]);
    expect(client.serverInfo()?.capabilities).toContain('time');
    // The server broadcasts its time every 50 ms of log time; these 40 ms get one broadcast.
    expect(client.serverTime()).toBe(T0);

    const tf = messages.filter((m) => m.topic === '/tf');
    expect(tf.map((m) => m.logTime)).toEqual([0n, 1n, 2n, 3n, 4n].map((i) => T0 + i * STEP));
    tf.forEach((m, i) => expectSame(m.message, {
      kind: 'frame-transforms', isStatic: false,
      transforms: [{ stamp: T0 + BigInt(i) * STEP, parentFrameId: 'odom', childFrameId: 'base_link', translation: { x: i, y: 0.5, z: -1 }, rotation: { x: 0, y: 0, z: 0, w: 1 } }],
    }, `/tf[${i}]`));
    const [cloud] = messages.filter((m) => m.topic === '/points');
    expect(cloud.logTime).toBe(T0);
    expectSame(cloud.message, expectedCloud(), '/points');
    const [scene] = messages.filter((m) => m.topic === '/scene');
    expectSame(scene.message, expectedScene(), '/scene');
    expect(messages.some((m) => m.topic === '/chatter')).toBe(false);

    const stats = client.stats();
    expect(stats.received).toBe(7);
    expect(stats.dropped).toBe(0);
    expect(stats.queued).toBe(0);
    expect(stats.topics.find((t) => t.topic === '/tf')).toMatchObject({ received: 5, dropped: 0, decodeErrors: 0 });
    expect(client.topics().find((t) => t.topic === '/tf')).toMatchObject({ schemaName: 'tf2_msgs/msg/TFMessage', messageEncoding: 'cdr', messageCount: 5 });
    expect(client.topics().find((t) => t.topic === '/tf')!.rateHz).toBeGreaterThan(0);
  });

  test('a topic list limits the subscriptions; setTopics and an unadvertise change them', async () => {
    const server = await fx.server({ recording: await liveRecording({ tf: 3 }) });
    const client = fx.client(server.url, { topics: ['/tf'] });
    await server.whenSubscribed(1);
    await waitFor(() => client.topics().length === 4, 'the advertisement');
    expect(client.topics().filter((t) => t.subscribed).map((t) => t.topic)).toEqual(['/tf']);

    client.setTopics(['/tf', '/points']);
    await server.whenSubscribed(2);
    expect(client.topics().filter((t) => t.subscribed).map((t) => t.topic)).toEqual(['/points', '/tf']);

    let last: LiveTopic[] = [];
    client.on('advertise', (a) => { last = a.topics; });
    server.unadvertise('/points');
    await waitFor(() => last.length === 3, 'the unadvertise');
    expect(last.map((t) => t.topic)).toEqual(['/chatter', '/scene', '/tf']);
    await server.play();
    const messages = await drainUntil(client, 3);
    expect(new Set(messages.map((m) => m.topic))).toEqual(new Set(['/tf']));
  });

  test('server status messages are kept in a bounded list, newest last', async () => {
    const server = await fx.server({ recording: await liveRecording() });
    const client = fx.client(server.url, { maxStatuses: 3 });
    await server.whenSubscribed(3);
    for (let i = 1; i <= 5; i++) server.sendStatus(i === 5 ? 'error' : 'warning', `status ${i}`);
    await waitFor(() => client.statuses().some((s) => s.message === 'status 5'), 'the statuses');
    expect(client.statuses().map((s) => [s.source, s.level, s.message])).toEqual([
      ['server', 'warning', 'status 3'], ['server', 'warning', 'status 4'], ['server', 'error', 'status 5'],
    ]);
  });

  test('a key in the URL never reaches a status or a state change', async () => {
    const server = await fx.server({ recording: await liveRecording() });
    const port = server.port;
    await fx.stopServer(server);
    const client = fx.client(`ws://127.0.0.1:${port}/?key=SECRET123`);
    const reasons: string[] = [];
    client.on('state', (s) => reasons.push(s.reason ?? ''));
    await waitFor(() => reasons.length >= 2, 'two failed attempts');
    const text = [...reasons, ...client.statuses().map((s) => s.message), client.displayUrl].join('\n');
    expect(text).toMatch(/could not connect to ws:\/\/127\.0\.0\.1:\d+\/\?key=…/);
    expect(text).not.toContain('SECRET123');
  });
});
