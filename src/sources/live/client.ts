// A live Foxglove WebSocket (protocol v1) connection as the player sees it: decoded messages
// drained once per frame, a reset when time jumps back, and a connection that comes back by
// itself. Each socket gets its own FoxgloveClient (the library binds one to one socket);
// events from a socket that is no longer current are ignored, so a late close or message of
// an old connection can never touch the new one.

import { ServerCapability, StatusLevel, type IWebSocket, type ServerInfo } from '@foxglove/ws-protocol';
import type { Time } from '../../core/messages/index.js';
import type { TimedMessage } from '../../core/player/source.js';
import { redactSecrets } from '../../core/redact.js';
import { Emitter } from '../../engine/events.js';
import { MessageDecoder } from '../decode/message-decoder.js';
import { AssetFetchError, AssetRequests } from './asset-requests.js';
import { backoffDelayMs } from './backoff.js';
import { ChannelTable } from './channel-table.js';
import { MessageQueue } from './message-queue.js';
import { StatusLog, type LiveStatus, type LiveStatusLevel } from './status-log.js';
import { TimeResetDetector } from './time-reset.js';
import { TopicStats } from './topic-stats.js';
import { FoxgloveClient } from './ws-protocol.js';
import type {
  LiveClientEvents, LiveClientOptions, LiveReset, LiveServerInfo, LiveState, LiveStateChange, LiveStats, LiveTopic, WebSocketConstructor,
} from './types.js';

export const SUBPROTOCOL = FoxgloveClient.SUPPORTED_SUBPROTOCOL;

interface Connection {
  ws: IWebSocket;
  fox: FoxgloveClient;
  opened: boolean;
  info?: ServerInfo;
  lastError?: string;
}

const LEVELS: Record<number, LiveStatusLevel> = { [StatusLevel.INFO]: 'info', [StatusLevel.WARNING]: 'warning', [StatusLevel.ERROR]: 'error' };
const describe = (e: unknown) => redactSecrets(e instanceof Error ? e.message : String(e));
const defaultNow = () => performance.timeOrigin + performance.now();

export class LiveClient {
  /** The URL with credentials masked: safe for logs and panels. */
  readonly displayUrl: string;
  private readonly events = new Emitter<LiveClientEvents>();
  private readonly WebSocketImpl: WebSocketConstructor;
  private readonly decoder: MessageDecoder;
  private readonly queue: MessageQueue;
  private readonly counters: TopicStats;
  private readonly statusLog: StatusLog;
  private readonly detector: TimeResetDetector;
  private readonly assets = new AssetRequests();
  private readonly now: () => number;
  private wanted: ReadonlySet<string> | undefined;
  private conn: Connection | undefined;
  private table: ChannelTable | undefined;
  private info: LiveServerInfo | undefined;
  private timeNs: Time | undefined;
  private _state: LiveState = 'connecting';
  private attempt = 0;
  private retryTimer: ReturnType<typeof setTimeout> | undefined;
  private openTimer: ReturnType<typeof setTimeout> | undefined;
  private totals = { connects: 0, reconnectAttempts: 0, resets: 0, discardedOnReset: 0, received: 0, dropped: 0, decodeErrors: 0, receivedBytes: 0 };

  constructor(private readonly url: string, private readonly options: LiveClientOptions = {}) {
    this.displayUrl = redactSecrets(url);
    const impl = options.WebSocket ?? (globalThis as { WebSocket?: WebSocketConstructor }).WebSocket;
    if (!impl) throw new Error('LiveClient: no WebSocket implementation here; pass options.WebSocket (in Node, the ws package)');
    this.WebSocketImpl = impl;
    this.decoder = options.decoder ?? new MessageDecoder();
    this.queue = new MessageQueue(options.queue);
    this.now = options.now ?? defaultNow;
    this.counters = new TopicStats(this.now);
    this.statusLog = new StatusLog(options.maxStatuses);
    this.detector = new TimeResetDetector(BigInt(Math.round((options.resetThresholdMs ?? 1000) * 1e6)));
    this.wanted = options.topics ? new Set(options.topics) : undefined;
    this.connect();
  }

  get state(): LiveState { return this._state; }

  on<K extends keyof LiveClientEvents>(type: K, fn: (payload: LiveClientEvents[K]) => void): () => void {
    return this.events.on(type, fn);
  }

  /** Decoded messages since the last call, in arrival order. Call once per frame. */
  drain(): TimedMessage[] {
    const out: TimedMessage[] = [];
    for (const m of this.queue.drain()) {
      const r = this.decoder.decode(m.channel, m.data);
      if (r.status === 'ok') { out.push({ topic: m.topic, logTime: m.logTime, message: r.message }); continue; }
      this.totals.decodeErrors++;
      if (this.counters.decodeError(m.topic)) this.note('warning', r.reason, `decode:${m.topic}`);
    }
    return out;
  }

  /** The advertised topics with their counts and rates. */
  topics(): LiveTopic[] {
    const byTopic = new Map<string, LiveTopic>();
    for (const c of this.table?.list() ?? []) {
      const t = byTopic.get(c.topic);
      if (t) { t.subscribed ||= c.subscriptionId !== undefined; continue; }
      const s = this.counters.get(c.topic);
      byTopic.set(c.topic, {
        topic: c.topic, schemaName: c.schemaName, messageEncoding: c.messageEncoding, subscribed: c.subscriptionId !== undefined,
        ...(c.skippedReason !== undefined ? { skippedReason: c.skippedReason } : {}), messageCount: s.received, rateHz: s.rateHz,
      });
    }
    return [...byTopic.values()].sort((a, b) => a.topic.localeCompare(b.topic));
  }

  /** Advertised channels that cannot be shown, with the reason. */
  skipped(): { topic: string; schemaName: string; reason: string }[] {
    return (this.table?.list() ?? []).flatMap((c) => (c.skippedReason === undefined ? [] : [{ topic: c.topic, schemaName: c.schemaName, reason: c.skippedReason }]));
  }

  stats(): LiveStats {
    return {
      state: this._state, ...this.totals,
      queued: this.queue.length(), queuedBytes: this.queue.bytes(), assetsInFlight: this.assets.inFlight,
      topics: this.counters.all().map((t) => ({ ...t, queued: this.queue.length(t.topic) })),
    };
  }

  statuses(): readonly LiveStatus[] { return this.statusLog.list(); }
  serverInfo(): LiveServerInfo | undefined { return this.info; }
  /** The latest `time` op of a server with the time capability. */
  serverTime(): Time | undefined { return this.timeNs; }

  /** Subscribe to these topics only, or (undefined) to every topic that decodes. */
  setTopics(topics: readonly string[] | undefined): void {
    this.wanted = topics ? new Set(topics) : undefined;
    this.table?.setWanted(this.wanted);
  }

  /** An asset (a package:// mesh) from a server with the assets capability. */
  fetchAsset(uri: string, options: { timeoutMs?: number } = {}): Promise<Uint8Array> {
    const conn = this.conn;
    if (!conn?.opened) return Promise.reject(new AssetFetchError(uri, `not connected to ${this.displayUrl}`));
    if (!conn.info?.capabilities.includes(ServerCapability.assets)) {
      return Promise.reject(new AssetFetchError(uri, "the server does not serve assets (no 'assets' capability)"));
    }
    return this.assets.request(uri, options.timeoutMs ?? this.options.assetTimeoutMs ?? 10_000, (id) => conn.fox.fetchAsset(uri, id));
  }

  /** Disconnects for good: no more reconnect attempts; pending asset requests fail. */
  close(): void {
    if (this._state === 'closed') return;
    clearTimeout(this.retryTimer);
    const conn = this.conn;
    this.dropConnection();
    this.assets.failAll('the client was closed');
    this.setState({ state: 'closed', attempt: 0 });
    try { conn?.ws.close(); } catch { /* already closing */ }
  }

  private connect(): void {
    let ws: IWebSocket;
    try {
      ws = new this.WebSocketImpl(this.url, [SUBPROTOCOL]);
    } catch (e) {
      this.retry(`could not open a socket to ${this.displayUrl}: ${describe(e)}`);
      return;
    }
    const conn: Connection = { ws, fox: new FoxgloveClient({ ws }), opened: false };
    this.conn = conn;
    this.openTimer = setTimeout(() => {
      conn.lastError = `no answer within ${this.options.connectTimeoutMs ?? 10_000} ms`;
      ws.close();
    }, this.options.connectTimeoutMs ?? 10_000);
    const live = () => this.conn === conn;
    const fox = conn.fox;
    fox.on('open', () => live() && this.opened(conn));
    fox.on('error', (e) => { if (live()) conn.lastError = describe(e); });
    fox.on('close', (ev: { code?: number; reason?: string }) => live() && this.closed(conn, ev));
    fox.on('serverInfo', (info) => live() && this.serverInfoArrived(conn, info));
    fox.on('status', (s) => live() && this.note(LEVELS[s.level] ?? 'info', s.message, s.id, 'server'));
    fox.on('removeStatus', (r) => live() && this.statusLog.remove(r.statusIds));
    fox.on('advertise', (chs) => { if (live()) { this.table?.advertise(chs); this.advertised(); } });
    fox.on('unadvertise', (ids) => { if (live()) { this.table?.unadvertise(ids); this.advertised(); } });
    fox.on('time', (t) => { if (live()) { this.timeNs = t.timestamp; this.observeTime(t.timestamp); } });
    fox.on('fetchAssetResponse', (r) => live() && this.assets.answer(r));
    fox.on('message', (m) => {
      if (!live()) return;
      const ch = this.table?.bySubscription(m.subscriptionId);
      if (!ch) return;
      const data = new Uint8Array(m.data.buffer, m.data.byteOffset, m.data.byteLength);
      // The server's timestamp when it gives one; else its clock; else our receive time.
      const logTime = m.timestamp > 0n ? m.timestamp : this.timeNs ?? BigInt(Math.round(this.now() * 1e6));
      this.observeTime(logTime);
      const wasEmpty = this.queue.length() === 0;
      this.counters.received(ch.topic, data.byteLength);
      this.totals.received++;
      this.totals.receivedBytes += data.byteLength;
      const dropped = this.queue.push({ topic: ch.topic, channel: ch.description, logTime, data });
      this.counters.dropped(ch.topic, dropped);
      this.totals.dropped += dropped;
      if (wasEmpty) this.events.emit('data', { queued: this.queue.length() });
    });
  }

  private opened(conn: Connection): void {
    clearTimeout(this.openTimer);
    if (conn.ws.protocol !== SUBPROTOCOL) {
      conn.lastError = `the server speaks '${conn.ws.protocol || 'no subprotocol'}', not ${SUBPROTOCOL}`;
      conn.ws.close();
      return;
    }
    conn.opened = true;
    this.attempt = 0;
    this.totals.connects++;
    // The server advertises everything again on every connection.
    this.table = new ChannelTable(this.decoder, this.wanted, conn.fox);
    this.note('info', `connected to ${this.displayUrl}`, 'connection');
    this.setState({ state: 'connected', attempt: 0 });
  }

  private serverInfoArrived(conn: Connection, info: ServerInfo): void {
    conn.info = info;
    this.info = {
      name: info.name, capabilities: info.capabilities,
      ...(info.supportedEncodings ? { supportedEncodings: info.supportedEncodings } : {}),
      ...(info.metadata ? { metadata: info.metadata } : {}),
      ...(info.sessionId !== undefined ? { sessionId: info.sessionId } : {}),
    };
    if (this.detector.observeSession(info.sessionId)) this.reset({ reason: 'new-session' });
  }

  private closed(conn: Connection, ev: { code?: number; reason?: string }): void {
    const wasOpen = conn.opened;
    this.dropConnection();
    this.assets.failAll('the connection closed before the asset arrived');
    const why = wasOpen
      ? `connection to ${this.displayUrl} lost (code ${ev.code ?? '?'}${ev.reason ? `: ${ev.reason}` : ''})`
      : `could not connect to ${this.displayUrl}${conn.lastError ? `: ${conn.lastError}` : ''}`;
    this.retry(redactSecrets(why));
  }

  private dropConnection(): void {
    clearTimeout(this.openTimer);
    this.conn = undefined;
  }

  private retry(reason: string): void {
    if (this._state === 'closed') return;
    const delayMs = backoffDelayMs(this.attempt, this.options.backoff);
    this.attempt++;
    this.totals.reconnectAttempts++;
    this.note('warning', `${reason}; retrying in ${(delayMs / 1000).toFixed(1)} s`, 'connection');
    this.setState({ state: 'reconnecting', attempt: this.attempt, delayMs, reason });
    this.retryTimer = setTimeout(() => this.connect(), delayMs);
  }

  private observeTime(t: Time): void {
    const jump = this.detector.observe(t);
    if (jump) this.reset({ reason: 'time-backwards', ...jump });
  }

  private reset(r: Pick<LiveReset, 'reason' | 'fromNs' | 'toNs'>): void {
    const discarded = this.queue.clear();
    this.totals.resets++;
    this.totals.discardedOnReset += discarded;
    const what = r.reason === 'new-session' ? 'the server restarted' : `time went back from ${r.fromNs} to ${r.toNs} ns`;
    this.note('info', `${what}: live state starts over`, 'reset');
    this.events.emit('reset', { ...r, resets: this.totals.resets, discarded });
  }

  private advertised(): void {
    const skipped = this.skipped();
    if (skipped.length > 0) {
      this.note('warning', `${skipped.length} channel(s) cannot be shown: ${skipped.map((s) => `${s.topic} (${s.reason})`).join('; ')}`, 'skipped-channels');
    }
    this.events.emit('advertise', { topics: this.topics() });
  }

  private note(level: LiveStatusLevel, message: string, id?: string, source: LiveStatus['source'] = 'client'): void {
    this.events.emit('status', this.statusLog.add({ level, message, source, ...(id !== undefined ? { id } : {}), atMs: Date.now() }));
  }

  private setState(change: Omit<LiveStateChange, 'previous'>): void {
    const previous = this._state;
    this._state = change.state;
    this.events.emit('state', { ...change, previous });
  }
}
