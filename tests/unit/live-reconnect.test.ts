import { afterEach, describe, expect, test } from 'vitest';
import type { TimedMessage } from '../../src/core/player/source';
import type { LiveReset, LiveStateChange } from '../../src/sources/live/index';
import { LiveFixture, NodeWebSocket, STEP, T0, liveRecording, waitFor } from '../support/live';

// Connection lifecycle over real loopback sockets: a server that goes away and comes back
// with an earlier clock, a server whose time loops back, and a client that is closed.

const fx = new LiveFixture();
afterEach(() => fx.cleanup());

const HOUR = 3_600_000_000_000n;

describe('reconnect and reset', () => {
  test('a restarted server with an earlier clock: the client retries with backoff, resets, and receives again', async () => {
    const recording = await liveRecording({ tf: 3, points: 0, scene: 0, chatter: 0 });
    const first = await fx.server({ recording, timeOffsetNs: HOUR });
    const client = fx.client(first.url);
    const states: LiveStateChange[] = [];
    const resets: LiveReset[] = [];
    client.on('state', (s) => states.push(s));
    client.on('reset', (r) => resets.push(r));
    await first.whenSubscribed(1);
    await first.play();
    const before: TimedMessage[] = [];
    await waitFor(() => { before.push(...client.drain()); return before.length === 3; }, 'the first server\'s messages');
    expect(before.map((m) => m.logTime)).toEqual([0n, 1n, 2n].map((i) => T0 + HOUR + i * STEP));

    const port = first.port;
    await fx.stopServer(first);
    // Let a few attempts fail against the closed port: 20, 40, 80 ms with random() = 1.
    await waitFor(() => states.filter((s) => s.state === 'reconnecting').length >= 3, 'three failed attempts');
    const second = await fx.server({ recording, port });
    expect(second.sessionId).not.toBe(first.sessionId);
    await second.whenSubscribed(1);
    await second.play();
    const after: TimedMessage[] = [];
    await waitFor(() => { after.push(...client.drain()); return after.length === 3; }, 'the second server\'s messages');

    expect(after.map((m) => m.logTime)).toEqual([0n, 1n, 2n].map((i) => T0 + i * STEP));
    expect(resets).toHaveLength(1);
    expect(resets[0]).toMatchObject({ reason: 'new-session', resets: 1, discarded: 0 });
    const waits = states.filter((s) => s.state === 'reconnecting');
    expect(waits.slice(0, 3).map((s) => [s.attempt, s.delayMs])).toEqual([[1, 20], [2, 40], [3, 80]]);
    expect(waits[0].reason).toMatch(/^connection to ws:\/\/127\.0\.0\.1:\d+ lost/);
    expect(waits[1].reason).toMatch(/^could not connect to ws:\/\/127\.0\.0\.1:\d+: .*ECONNREFUSED/);
    expect(states.at(-1)).toMatchObject({ state: 'connected', previous: 'reconnecting' });
    expect(client.stats()).toMatchObject({ connects: 2, resets: 1, received: 6 });
  });

  test('time going back more than the threshold within one session resets; the discarded old messages are counted', async () => {
    const recording = await liveRecording({ tf: 3, points: 0, scene: 0, chatter: 0 });
    const server = await fx.server({ recording });
    const client = fx.client(server.url, { resetThresholdMs: 5 });
    const resets: LiveReset[] = [];
    client.on('reset', (r) => resets.push(r));
    await server.whenSubscribed(1);
    await server.play();
    await waitFor(() => client.stats().received === 3, 'the first pass');
    await server.play(); // the same 20 ms again: a jump back of 20 ms > 5 ms
    await waitFor(() => client.stats().received === 6, 'the second pass');
    expect(resets).toEqual([{ reason: 'time-backwards', fromNs: T0 + 2n * STEP, toNs: T0, resets: 1, discarded: 3 }]);
    expect(client.drain().map((m) => m.logTime)).toEqual([0n, 1n, 2n].map((i) => T0 + i * STEP));
    expect(client.stats()).toMatchObject({ resets: 1, discardedOnReset: 3, connects: 1 });
  });

  test('close() stops the reconnect attempts', async () => {
    const server = await fx.server({ recording: await liveRecording() });
    const port = server.port;
    await fx.stopServer(server);
    let sockets = 0;
    const Counting = class extends (NodeWebSocket as unknown as typeof import('ws').default) {
      constructor(url: string, protocols?: string | string[]) { super(url, protocols); sockets++; }
    };
    const client = fx.client(`ws://127.0.0.1:${port}`, { WebSocket: Counting as never });
    await waitFor(() => sockets >= 3, 'three attempts');
    client.close();
    const atClose = sockets;
    expect(client.state).toBe('closed');
    await new Promise((r) => setTimeout(r, 400)); // two max-length (200 ms) backoffs
    expect(sockets).toBe(atClose);
    expect(client.stats().state).toBe('closed');
  });
});
