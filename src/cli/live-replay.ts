// A Foxglove WebSocket server that plays an MCAP recording as if it were a live robot: for
// the live client's tests and for demos without a robot. Bound to 127.0.0.1 by default. It
// advertises the recording's channels with their schemas (binary ones base64, as the protocol
// wants), publishes messages paced by log time (or as fast as it can), broadcasts the time,
// sends status messages and serves fetchAsset from one folder, never outside it.

import { once } from 'node:events';
import { readFile, realpath, stat } from 'node:fs/promises';
import path from 'node:path';
import { BinaryOpcode, FetchAssetStatus, ServerCapability, StatusLevel, type IWebSocket } from '@foxglove/ws-protocol';
import { WebSocketServer } from 'ws';
import { FoxgloveServer } from '../sources/live/ws-protocol';
import type { McapRecording } from '../sources/mcap/types';

export interface LiveReplayOptions {
  recording: McapRecording;
  /** Default 127.0.0.1. */
  host?: string;
  /** Default 0 (an ephemeral port). */
  port?: number;
  /** 1 = real time (default); Infinity = as fast as possible. */
  speed?: number;
  /** Play again from the start after the end (time goes back: clients reset). */
  loop?: boolean;
  /** Added to every log time, e.g. to place a restarted server's time before the last one. */
  timeOffsetNs?: bigint;
  /** Folder served through fetchAsset (package://pkg/file → <root>/pkg/file). */
  assetsRoot?: string;
  /** Default true: start playing once a client subscribes. */
  autoplay?: boolean;
  name?: string;
  /** Default: unique per start, so clients can tell a restart. */
  sessionId?: string;
}

export type ReplayStatusLevel = 'info' | 'warning' | 'error';

const LEVEL = { info: StatusLevel.INFO, warning: StatusLevel.WARNING, error: StatusLevel.ERROR } as const;
const TIME_BROADCAST_NS = 50_000_000n;
/** Grace after the first subscription so a client's other subscriptions land before playback. */
const AUTOPLAY_DELAY_MS = 200;
const BURST_YIELD_EVERY = 500;
const BINARY_SCHEMAS = new Set(['protobuf', 'flatbuffer']);
const sleep = (ms: number) => new Promise<void>((r) => setTimeout(r, ms));
let starts = 0;

/** `package://pkg/rel` or a relative path → a file under `root`; throws when it would leave it. */
export async function resolveAssetPath(root: string, uri: string): Promise<string> {
  const rest = uri.startsWith('package://') ? uri.slice('package://'.length) : uri;
  if (/^[a-z][a-z0-9+.-]*:/i.test(rest)) throw new Error('only package:// URIs and relative paths are served');
  let rel: string;
  try { rel = decodeURIComponent(rest); } catch { throw new Error('the path is not valid percent-encoding'); }
  if (rel.includes('\0') || path.isAbsolute(rel)) throw new Error('the path is outside the asset folder');
  const realRoot = await realpath(root);
  const inside = (p: string) => { const r = path.relative(realRoot, p); return r !== '' && !r.startsWith('..') && !path.isAbsolute(r); };
  const full = path.resolve(realRoot, rel);
  if (!inside(full)) throw new Error('the path is outside the asset folder');
  // A link inside the folder must not lead out of it either.
  let real: string;
  try { real = await realpath(full); } catch { throw new Error('no such file'); }
  if (!inside(real)) throw new Error('the path is outside the asset folder');
  if (!(await stat(real)).isFile()) throw new Error('not a file');
  return real;
}

export class LiveReplayServer {
  readonly port: number;
  readonly url: string;
  readonly sessionId: string;
  private readonly channelIds = new Map<number, number>();
  private readonly subscribed = new Set<number>();
  private subscriptionWaiters: { count: number; resolve: () => void }[] = [];
  private playing: Promise<number> | undefined;
  private stopped = false;
  private _published = 0;

  private constructor(
    private readonly options: LiveReplayOptions,
    private readonly server: FoxgloveServer,
    private readonly wss: WebSocketServer,
  ) {
    const addr = wss.address();
    this.port = typeof addr === 'object' && addr ? addr.port : 0;
    this.url = `ws://${options.host ?? '127.0.0.1'}:${this.port}`;
    this.sessionId = server.sessionId ?? '';
  }

  static async start(options: LiveReplayOptions): Promise<LiveReplayServer> {
    const capabilities: string[] = [ServerCapability.time];
    if (options.assetsRoot !== undefined) capabilities.push(ServerCapability.assets);
    const sessionId = options.sessionId ?? `${process.pid}-${Date.now()}-${++starts}`;
    const server = new FoxgloveServer({ name: options.name ?? `worldframe replay: ${options.recording.description}`, capabilities, sessionId });
    const wss = new WebSocketServer({
      host: options.host ?? '127.0.0.1', port: options.port ?? 0,
      handleProtocols: (protocols) => server.handleProtocols(protocols),
    });
    await once(wss, 'listening');
    const replay = new LiveReplayServer(options, server, wss);
    replay.wire();
    return replay;
  }

  /** Messages sent to at least the server's send path (subscribed channels only reach clients). */
  get published(): number { return this._published; }

  /** Resolves once `count` channels have at least one subscriber; rejects after `timeoutMs`. */
  whenSubscribed(count: number, timeoutMs = 3000): Promise<void> {
    if (this.subscribed.size >= count) return Promise.resolve();
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error(`${this.subscribed.size} of ${count} channels subscribed after ${timeoutMs} ms`)), timeoutMs);
      this.subscriptionWaiters.push({ count, resolve: () => { clearTimeout(timer); resolve(); } });
    });
  }

  /** Plays the recording (all passes when looping); resolves with the messages published. */
  play(): Promise<number> {
    this.playing ??= this.run().finally(() => { this.playing = undefined; });
    return this.playing;
  }

  sendStatus(level: ReplayStatusLevel, message: string, id?: string): void {
    this.server.sendStatus({ level: LEVEL[level], message, ...(id !== undefined ? { id } : {}) });
  }

  /** Stops advertising a topic (its channels): clients see an unadvertise. */
  unadvertise(topic: string): void {
    for (const ch of this.options.recording.channels) {
      const id = this.channelIds.get(ch.id);
      if (ch.topic !== topic || id === undefined) continue;
      this.server.removeChannel(id);
      this.channelIds.delete(ch.id);
      this.subscribed.delete(id);
    }
  }

  /** Ends playback, drops every client and frees the port (a new start may take it again). */
  async stop(): Promise<void> {
    this.stopped = true;
    for (const c of this.wss.clients) c.terminate();
    await new Promise<void>((resolve, reject) => this.wss.close((err) => (err ? reject(err) : resolve())));
    await this.playing?.catch(() => undefined);
  }

  private wire(): void {
    const { recording } = this.options;
    for (const ch of recording.channels) {
      const schema = ch.schema;
      const text = !schema ? '' : BINARY_SCHEMAS.has(schema.encoding)
        ? Buffer.from(schema.data).toString('base64') : Buffer.from(schema.data).toString('utf8');
      this.channelIds.set(ch.id, this.server.addChannel({
        topic: ch.topic, encoding: ch.messageEncoding, schemaName: ch.schemaName, schema: text, schemaEncoding: schema?.encoding ?? '',
      }));
    }
    this.wss.on('connection', (conn, req) => {
      this.server.handleConnection(conn as unknown as IWebSocket, `${req.socket.remoteAddress}:${req.socket.remotePort}`);
    });
    this.server.on('subscribe', (id) => {
      this.subscribed.add(id);
      this.subscriptionWaiters = this.subscriptionWaiters.filter((w) => (this.subscribed.size >= w.count ? (w.resolve(), false) : true));
      if (this.options.autoplay ?? true) setTimeout(() => { if (!this.stopped) void this.play(); }, AUTOPLAY_DELAY_MS);
    });
    this.server.on('unsubscribe', (id) => this.subscribed.delete(id));
    this.server.on('fetchAsset', ({ uri, requestId }, conn) => void this.serveAsset(uri, requestId, conn));
    this.server.on('error', (err) => console.error(`live-replay: ${err.message}`));
  }

  private async serveAsset(uri: string, requestId: number, conn: IWebSocket): Promise<void> {
    const root = this.options.assetsRoot;
    try {
      if (root === undefined) throw new Error('no asset folder');
      const data = await readFile(await resolveAssetPath(root, uri));
      this.server.sendFetchAssetResponse({ op: BinaryOpcode.FETCH_ASSET_RESPONSE, requestId, status: FetchAssetStatus.SUCCESS, data }, conn);
    } catch (e) {
      const error = `${uri}: ${e instanceof Error ? e.message : String(e)}`;
      this.server.sendFetchAssetResponse({ op: BinaryOpcode.FETCH_ASSET_RESPONSE, requestId, status: FetchAssetStatus.ERROR, error }, conn);
    }
  }

  private async run(): Promise<number> {
    const { recording } = this.options;
    const speed = this.options.speed ?? 1;
    const offset = this.options.timeOffsetNs ?? 0n;
    let sent = 0;
    do {
      const wallStart = performance.now();
      let first: bigint | undefined;
      let lastTime: bigint | undefined;
      for await (const m of recording.readMessages()) {
        if (this.stopped) return sent;
        first ??= m.logTime;
        if (Number.isFinite(speed)) {
          const wait = wallStart + Number(m.logTime - first) / 1e6 / speed - performance.now();
          if (wait > 1) await sleep(wait);
          if (this.stopped) return sent;
        } else if (sent % BURST_YIELD_EVERY === BURST_YIELD_EVERY - 1) {
          await new Promise((r) => setImmediate(r)); // let sockets and stop() run
        }
        const t = m.logTime + offset;
        if (lastTime === undefined || t - lastTime >= TIME_BROADCAST_NS || t < lastTime) {
          this.server.broadcastTime(t);
          lastTime = t;
        }
        const id = this.channelIds.get(m.channel.id);
        if (id === undefined) continue;
        this.server.sendMessage(id, t, m.data as Uint8Array<ArrayBuffer>);
        sent++;
        this._published++;
      }
    } while ((this.options.loop ?? false) && !this.stopped);
    return sent;
  }
}
