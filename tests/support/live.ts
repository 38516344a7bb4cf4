// Shared pieces of the live-client tests: a recording with TF (cdr), a point cloud (cdr), a
// scene update (protobuf) and a channel with no canonical form, a replay server on an
// ephemeral loopback port, a client over the `ws` package, and waiting with a deadline.

import WebSocket from 'ws';
import { LiveClient, type LiveClientOptions, type WebSocketConstructor } from '../../src/sources/live/index';
import { LiveReplayServer, type LiveReplayOptions } from '../../src/cli/live-replay';
import { openMcap, type McapRecording } from '../../src/sources/mcap/index';
import { McapBuilder } from '../../src/sources/mcap/write';
import { pointCloud2, sceneUpdate } from '../fixtures/mcap/samples';

export const NodeWebSocket = WebSocket as unknown as WebSocketConstructor;

export const T0 = 1_700_000_000_000_000_000n;
export const STEP = 10_000_000n;

/** The i-th TF message: odom → base_link moved i metres along x at T0 + i·STEP. */
export function tfMessage(i: number): object {
  const t = T0 + BigInt(i) * STEP;
  return {
    transforms: [{
      header: { stamp: { sec: Number(t / 1_000_000_000n), nsec: Number(t % 1_000_000_000n) }, frame_id: 'odom' },
      child_frame_id: 'base_link',
      transform: { translation: { x: i, y: 0.5, z: -1 }, rotation: { x: 0, y: 0, z: 0, w: 1 } },
    }],
  };
}

export interface RecordingCounts { tf?: number; points?: number; scene?: number; chatter?: number }

/** Messages at T0 + i·STEP per topic; every topic starts at T0. */
export async function liveRecording(counts: RecordingCounts = {}): Promise<McapRecording> {
  const b = await McapBuilder.create();
  const tf = await b.addChannel({ topic: '/tf', encoding: 'cdr', schemaName: 'tf2_msgs/msg/TFMessage' });
  const points = await b.addChannel({ topic: '/points', encoding: 'cdr', schemaName: 'sensor_msgs/msg/PointCloud2' });
  const scene = await b.addChannel({ topic: '/scene', encoding: 'protobuf', schemaName: 'foxglove.SceneUpdate' });
  const chatter = await b.addChannel({ topic: '/chatter', encoding: 'ros1', schemaName: 'std_msgs/String' });
  const n = Math.max(counts.tf ?? 5, counts.points ?? 1, counts.scene ?? 1, counts.chatter ?? 1);
  for (let i = 0; i < n; i++) {
    const t = T0 + BigInt(i) * STEP;
    if (i < (counts.tf ?? 5)) await b.write(tf, t, tfMessage(i));
    if (i < (counts.points ?? 1)) await b.write(points, t, pointCloud2());
    if (i < (counts.scene ?? 1)) await b.write(scene, t, sceneUpdate());
    if (i < (counts.chatter ?? 1)) await b.write(chatter, t, { data: `hello ${i}` });
  }
  return openMcap(await b.finish());
}

/** Polls `check` every 5 ms until it is true; fails with `what` after `timeoutMs`. */
export async function waitFor(check: () => boolean, what: string, timeoutMs = 3000): Promise<void> {
  const end = Date.now() + timeoutMs;
  while (!check()) {
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 5));
  }
}

/** Servers and clients a test made, to be stopped and closed after it. */
export class LiveFixture {
  private readonly servers = new Set<LiveReplayServer>();
  private readonly clients: LiveClient[] = [];

  async server(options: LiveReplayOptions): Promise<LiveReplayServer> {
    const s = await LiveReplayServer.start({ autoplay: false, speed: Infinity, ...options });
    this.servers.add(s);
    return s;
  }

  async stopServer(s: LiveReplayServer): Promise<void> {
    this.servers.delete(s);
    await s.stop();
  }

  client(url: string, options: LiveClientOptions = {}): LiveClient {
    const c = new LiveClient(url, { WebSocket: NodeWebSocket, backoff: { initialMs: 20, maxMs: 200, random: () => 1 }, ...options });
    this.clients.push(c);
    return c;
  }

  async cleanup(): Promise<void> {
    for (const c of this.clients) c.close();
    await Promise.all([...this.servers].map((s) => s.stop()));
    this.servers.clear();
    this.clients.length = 0;
  }
}
