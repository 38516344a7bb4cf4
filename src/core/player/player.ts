// The player: one object that joins the clock, the data and the state a view draws at the
// playhead. Two kinds of topic:
//  - preloaded (TF, scene updates, grids, descriptions, GNSS, paths: small, stateful): read
//    once, front to back, into the TF buffer, the scene-entity store and the latest-state
//    index, so any seek is a lookup and TF can be asked for any header stamp;
//  - streamed (clouds, scans, images: large): only the buckets around the playhead are
//    decoded, through the byte-budgeted batch cache, so scrubbing back re-uses them.
// Time only moves through tick()/seek(); a view asks `keys.update(t)` whether to draw at all.

import type { CanonicalMessage, GnssFix, Time } from '../messages/index.js';
import { TfBuffer } from '../tf/buffer.js';
import { ingestFrameTransforms } from '../tf/ingest.js';
import { DecodedBatchCache } from './batch-cache.js';
import { PlaybackClock } from './clock.js';
import { LatestStateIndex } from './latest-state.js';
import { RenderKeyTracker } from './render-keys.js';
import { SceneEntityStore } from './scene-entity-store.js';
import type { MessageSource, TimedMessage } from './source.js';
import { StreamLoader } from './stream-loader.js';
import { countAtOrBefore } from './time-search.js';

export type TopicMode = 'preload' | 'stream';

export interface PlayerTopic { topic: string; mode: TopicMode }

export interface PlayerOptions {
  source: MessageSource;
  topics: readonly PlayerTopic[];
  cacheBudgetBytes?: number;
  /** How far back a streamed topic's "latest message" may be (default 1 s). */
  lookbackNs?: Time;
  /** Streamed messages kept for decay displays, e.g. the clouds of the last N seconds (default 0). */
  decayNs?: Time;
  /** Read ahead of the playhead while playing (default 1 s). */
  prefetchNs?: Time;
  loop?: boolean;
  /** Errors while reading (a truncated file): named, never thrown from tick(). */
  onError?: (reason: string) => void;
}

export interface PlayerStats {
  preloadedMessages: number;
  /** Preloaded topics are complete up to here (ns); the whole range once preload() resolves. */
  preloadedUntilNs: Time | undefined;
  streamedBucketsLoaded: number;
  cache: DecodedBatchCache['stats'];
  errors: string[];
}

const MAX_ERRORS = 20;

export class Player {
  readonly clock: PlaybackClock;
  readonly tf = TfBuffer.forFile();
  readonly entities = new SceneEntityStore();
  readonly state = new LatestStateIndex();
  readonly cache: DecodedBatchCache;
  readonly keys = new RenderKeyTracker();
  readonly streamTopics: readonly string[];
  readonly preloadTopics: readonly string[];
  private readonly loader: StreamLoader;
  private readonly lookbackNs: Time;
  private decayNs: Time;
  private readonly prefetchNs: Time;
  /** Log times per preloaded topic, in order: render keys and the density strip. */
  private readonly times = new Map<string, Time[]>();
  /** Log times of every TF message (all TF topics), in order. */
  private readonly tfTimes: Time[] = [];
  private readonly errors: string[] = [];
  private preloadCount = 0;
  private preloadedUntil: Time | undefined;
  private preloadPromise: Promise<void> | undefined;
  private pending: Promise<void> = Promise.resolve();

  constructor(private readonly opts: PlayerOptions) {
    const range = opts.source.timeRange ?? { startNs: 0n, endNs: 0n };
    this.clock = new PlaybackClock({ ...range, loop: opts.loop ?? false });
    this.cache = new DecodedBatchCache({ originNs: range.startNs, budgetBytes: opts.cacheBudgetBytes });
    this.streamTopics = opts.topics.filter((t) => t.mode === 'stream').map((t) => t.topic);
    this.preloadTopics = opts.topics.filter((t) => t.mode === 'preload').map((t) => t.topic);
    this.lookbackNs = opts.lookbackNs ?? 1_000_000_000n;
    this.decayNs = opts.decayNs ?? 0n;
    this.prefetchNs = opts.prefetchNs ?? 1_000_000_000n;
    this.loader = new StreamLoader(opts.source, this.cache, this.streamTopics, (r) => this.error(r));
  }

  get timeNs(): Time { return this.clock.timeNs; }

  /** How much streamed history `window()` and the loader keep around the playhead. */
  get decay(): Time { return this.decayNs; }
  setDecay(ns: Time): void {
    this.decayNs = ns > 0n ? ns : 0n;
    this.request(this.timeNs);
  }

  get stats(): PlayerStats {
    return {
      preloadedMessages: this.preloadCount, preloadedUntilNs: this.preloadedUntil,
      streamedBucketsLoaded: this.loader.loadedBuckets, cache: this.cache.stats, errors: [...this.errors],
    };
  }

  /** Reads every preloaded topic once; safe to call again (returns the same promise). */
  preload(onProgress?: (untilNs: Time) => void): Promise<void> {
    this.preloadPromise ??= this.runPreload(onProgress);
    return this.preloadPromise;
  }

  /** Advances by wall-clock ms (the frame loop calls this) and fetches what the new time needs. */
  tick(wallDtMs: number): Time {
    const before = this.clock.timeNs;
    const t = this.clock.advance(wallDtMs);
    if (t !== before || this.clock.playing) this.request(t);
    return t;
  }

  seek(tNs: Time): Time {
    const t = this.clock.seek(tNs);
    this.request(t);
    return t;
  }

  /** Resolves when the streamed data for the current time is loaded (tests, offline renders). */
  async settled(): Promise<void> {
    for (let i = 0; i < 8; i++) {
      const p = this.pending;
      await p;
      if (p === this.pending) return;
    }
  }

  /** The message current at t: last one at or before t (streamed: within the lookback). */
  latest(topic: string, t: Time = this.timeNs): TimedMessage | undefined {
    if (!this.streamTopics.includes(topic)) return this.state.latestAt(topic, t);
    const msgs = this.loader.cached(topic, t - this.lookbackNs, t);
    return msgs[msgs.length - 1];
  }

  /** Streamed messages in (t - windowNs, t], oldest first: decay displays. */
  window(topic: string, windowNs: Time = this.decayNs, t: Time = this.timeNs): TimedMessage[] {
    const s = windowNs > 0n ? t - windowNs + 1n : t;
    return this.streamTopics.includes(topic) ? this.loader.cached(topic, s, t) : this.state.between(topic, s, t);
  }

  /** Log times of a preloaded topic (density strip, render keys). */
  topicTimes(topic: string): readonly Time[] { return this.times.get(topic) ?? []; }

  /**
   * A fingerprint of what a topic shows at t, for the render-key tracker: changes when the
   * current message changes (or arrives from the loader), never merely because time moved.
   */
  fingerprint(topic: string): (t: Time) => string {
    if (!this.streamTopics.includes(topic)) {
      return (t) => `${countAtOrBefore(this.topicTimes(topic), t)}:${this.preloadCount}`;
    }
    // The latest message (and, with decay, the oldest one still shown) define what is drawn;
    // the mere passing of time between messages does not.
    return (t) => {
      const latest = this.latest(topic, t)?.logTime ?? -1n;
      if (this.decayNs === 0n) return `${latest}`;
      return `${this.window(topic, this.decayNs, t)[0]?.logTime ?? -1n}:${latest}`;
    };
  }

  /** Up to `max` GNSS fixes spread evenly over the recording (anchoring). */
  gnssFixes(max: number): GnssFix[] {
    const out: GnssFix[] = [];
    for (const topic of this.preloadTopics) {
      const times = this.topicTimes(topic);
      if (!times.length || this.state.latestAt(topic, times[0])?.message.kind !== 'gnss-fix') continue;
      const step = Math.max(1, Math.floor(times.length / max));
      for (let i = 0; i < times.length && out.length < max; i += step) {
        const m = this.state.latestAt(topic, times[i])?.message;
        if (m?.kind === 'gnss-fix') out.push(m);
      }
    }
    return out;
  }

  /** Fingerprint of the TF tree's state at t: the number of TF messages at or before it. */
  tfFingerprint(t: Time): string { return `${countAtOrBefore(this.tfTimes, t)}:${this.preloadCount}:${this.tf.structureVersion}`; }

  private request(t: Time): void {
    if (!this.streamTopics.length) return;
    const back = this.decayNs > this.lookbackNs ? this.decayNs : this.lookbackNs;
    const ahead = this.clock.playing ? this.prefetchNs : 0n;
    if (this.loader.has(t - back, t + ahead)) return;
    // The playhead's own window first; read-ahead after it, so a seek shows soonest.
    const now = this.loader.load(t - back, t);
    const next = ahead > 0n ? now.then(() => this.loader.load(t, t + ahead)) : now;
    this.pending = Promise.all([this.pending, now]).then(() => undefined);
    void next;
  }

  private async runPreload(onProgress?: (untilNs: Time) => void): Promise<void> {
    const range = this.opts.source.timeRange;
    if (!range || !this.preloadTopics.length) { this.preloadedUntil = range?.endNs; return; }
    let sinceYield = 0;
    try {
      for await (const m of this.opts.source.readMessages({ topics: this.preloadTopics, ...range })) {
        this.ingest(m);
        this.preloadedUntil = m.logTime;
        if (++sinceYield >= 2000) {
          sinceYield = 0;
          onProgress?.(m.logTime);
          await new Promise((r) => setTimeout(r, 0)); // keep the page responsive on big files
        }
      }
    } catch (err) {
      this.error(`preload stopped: ${err instanceof Error ? err.message : String(err)}`);
    }
    const order = (a: Time, b: Time) => (a < b ? -1 : a > b ? 1 : 0);
    for (const list of this.times.values()) list.sort(order);
    this.tfTimes.sort(order);
    this.preloadedUntil = range.endNs;
    onProgress?.(range.endNs);
  }

  private ingest(m: TimedMessage): void {
    this.preloadCount++;
    const list = this.times.get(m.topic) ?? [];
    if (!this.times.has(m.topic)) this.times.set(m.topic, list);
    list.push(m.logTime);
    const msg: CanonicalMessage = m.message;
    if (msg.kind === 'frame-transforms') { ingestFrameTransforms(this.tf, msg); this.tfTimes.push(m.logTime); }
    else if (msg.kind === 'scene-update') this.entities.ingest(m.logTime, msg);
    else this.state.add(m);
  }

  private error(reason: string): void {
    if (this.errors.includes(reason)) return;
    this.errors.push(reason);
    if (this.errors.length > MAX_ERRORS) this.errors.shift();
    this.opts.onError?.(reason);
  }
}
