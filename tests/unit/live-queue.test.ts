import { afterEach, describe, expect, test } from 'vitest';
import { MessageQueue, type QueuedMessage } from '../../src/sources/live/message-queue';
import { TopicStats } from '../../src/sources/live/topic-stats';
import { LiveFixture, STEP, T0, liveRecording, waitFor } from '../support/live';

// Bounded queues: a consumer that falls behind loses the oldest messages of a topic, never
// memory, and every loss is counted.

const fx = new LiveFixture();
afterEach(() => fx.cleanup());

const channel = { topic: '/x', messageEncoding: 'json', schemaName: 'x', schemaEncoding: '' };
const msg = (topic: string, i: number, bytes = 10): QueuedMessage => ({ topic, channel, logTime: BigInt(i), data: new Uint8Array(bytes) });

describe('a burst into a consumer that does not drain', () => {
  test('5000 messages: each topic holds its cap, drops equal sent − kept, and drain gives the newest in order', async () => {
    const recording = await liveRecording({ tf: 4000, points: 1000, scene: 0, chatter: 0 });
    const server = await fx.server({ recording });
    const client = fx.client(server.url, { queue: { maxMessagesPerTopic: 100 } });
    let wakeUps = 0;
    client.on('data', () => wakeUps++);
    await server.whenSubscribed(2);
    expect(await server.play()).toBe(5000);
    await waitFor(() => client.stats().received === 5000, 'all 5000 messages', 4000);

    const stats = client.stats();
    expect(stats).toMatchObject({ received: 5000, dropped: 4800, queued: 200 });
    expect(stats.topics.map((t) => [t.topic, t.received, t.dropped, t.queued])).toEqual([['/points', 1000, 900, 100], ['/tf', 4000, 3900, 100]]);
    expect(wakeUps).toBe(1);

    const out = client.drain();
    expect(out).toHaveLength(200);
    const tf = out.filter((m) => m.topic === '/tf');
    expect(tf.map((m) => m.logTime)).toEqual(Array.from({ length: 100 }, (_, k) => T0 + BigInt(3900 + k) * STEP));
    const last = tf.at(-1)!.message;
    expect(last.kind === 'frame-transforms' && last.transforms[0].translation.x).toBe(3999);
    for (let i = 1; i < out.length; i++) expect(out[i].logTime >= out[i - 1].logTime).toBe(true);
    expect(client.stats().queued).toBe(0);
  });
});

describe('MessageQueue', () => {
  test('caps by count per topic, dropping the oldest, and drains across topics in arrival order', () => {
    const q = new MessageQueue({ maxMessagesPerTopic: 2 });
    const dropped = [msg('/a', 1), msg('/b', 2), msg('/a', 3), msg('/a', 4), msg('/b', 5), msg('/b', 6)].map((m) => q.push(m));
    expect(dropped).toEqual([0, 0, 0, 1, 0, 1]);
    expect([q.length('/a'), q.length('/b'), q.length()]).toEqual([2, 2, 4]);
    expect(q.drain().map((m) => `${m.topic}${m.logTime}`)).toEqual(['/a3', '/a4', '/b5', '/b6']);
    expect(q.length()).toBe(0);
  });

  test('caps by bytes per topic but always keeps the newest message, even one larger than the cap', () => {
    const q = new MessageQueue({ maxBytesPerTopic: 25 });
    expect(q.push(msg('/c', 1, 10))).toBe(0);
    expect(q.push(msg('/c', 2, 10))).toBe(0);
    expect(q.push(msg('/c', 3, 10))).toBe(1);
    expect(q.bytes('/c')).toBe(20);
    expect(q.push(msg('/c', 4, 100))).toBe(2);
    expect(q.drain().map((m) => m.logTime)).toEqual([4n]);
  });

  test('holds a long run at its cap and clear() reports what it discarded', () => {
    const q = new MessageQueue({ maxMessagesPerTopic: 3 });
    let dropped = 0;
    for (let i = 0; i < 10_000; i++) dropped += q.push(msg('/d', i));
    expect(dropped).toBe(9997);
    expect(q.clear()).toBe(3);
    expect(q.drain()).toEqual([]);
  });
});

describe('TopicStats', () => {
  test('rates over the last two seconds, counters per topic', () => {
    let now = 10_000;
    const s = new TopicStats(() => now);
    for (let i = 0; i < 40; i++) { s.received('/tf', 100); now += 50; } // 20 Hz for 2 s
    expect(s.get('/tf').rateHz).toBeCloseTo(20, 0);
    s.dropped('/tf', 3);
    expect(s.decodeError('/tf')).toBe(true);
    expect(s.decodeError('/tf')).toBe(false);
    expect(s.get('/tf')).toMatchObject({ received: 40, dropped: 3, decodeErrors: 2, bytes: 4000 });
    now += 5000;
    expect(s.get('/tf').rateHz).toBe(0);
  });
});
