// The state a live stream builds: the same TF buffer, scene-entity store and latest-state index
// the file player uses, fed in arrival order, with TF kept to a bounded window (10 s) and the
// playhead always at the newest message. A server restart (time going back) resets everything
// rather than leaving TF frozen at the old, later stamps.

import type { GnssFix, Time } from '../messages/index.js';
import { TfBuffer, DEFAULT_TF_WINDOW_NS } from '../tf/buffer.js';
import { ingestFrameTransforms } from '../tf/ingest.js';
import { LatestStateIndex } from './latest-state.js';
import { SceneEntityStore } from './scene-entity-store.js';
import type { TimedMessage } from './source.js';

export interface LiveStateOptions {
  tfWindowNs?: Time;
  /** Per-topic history kept for decay displays and the latest-state index (default 5 s). */
  historyNs?: Time;
  /** GNSS fixes kept for anchoring (default 200, oldest dropped). */
  maxGnssFixes?: number;
}

export class LiveState {
  readonly tf: TfBuffer;
  readonly entities = new SceneEntityStore();
  state = new LatestStateIndex();
  private readonly historyNs: Time;
  private readonly maxFixes: number;
  private fixes: GnssFix[] = [];
  private newest: Time | undefined;
  private tfCount = 0;
  private ingested = 0;
  private lastPrune: Time | undefined;
  resets = 0;

  constructor(opts: LiveStateOptions = {}) {
    this.tf = new TfBuffer({ windowNs: opts.tfWindowNs ?? DEFAULT_TF_WINDOW_NS });
    this.historyNs = opts.historyNs ?? 5_000_000_000n;
    this.maxFixes = opts.maxGnssFixes ?? 200;
  }

  /** The newest log time seen: the live playhead. */
  get timeNs(): Time | undefined { return this.newest; }

  ingest(messages: readonly TimedMessage[]): void {
    for (const m of messages) {
      this.ingested++;
      if (this.newest === undefined || m.logTime > this.newest) this.newest = m.logTime;
      const msg = m.message;
      if (msg.kind === 'frame-transforms') { ingestFrameTransforms(this.tf, msg); this.tfCount++; continue; }
      if (msg.kind === 'scene-update') { this.entities.ingest(m.logTime, msg); continue; }
      if (msg.kind === 'gnss-fix') { this.fixes.push(msg); if (this.fixes.length > this.maxFixes) this.fixes.shift(); }
      this.state.add(m);
    }
    this.prune();
  }

  /** Clears everything: the stream started a new timeline. */
  reset(): void {
    this.tf.clear();
    this.entities.clear();
    this.state = new LatestStateIndex();
    this.fixes = [];
    this.newest = undefined;
    this.lastPrune = undefined;
    this.resets++;
  }

  gnssFixes(max: number): GnssFix[] { return this.fixes.slice(-max); }

  /** Changes whenever anything drawn may have changed. */
  fingerprint(): string { return `${this.resets}:${this.ingested}:${this.tfCount}:${this.tf.structureVersion}`; }

  /** Drops per-topic history older than the window (once per second of stream time). */
  private prune(): void {
    const t = this.newest;
    if (t === undefined || (this.lastPrune !== undefined && t - this.lastPrune < 1_000_000_000n)) return;
    this.lastPrune = t;
    const keepFrom = t - this.historyNs;
    const next = new LatestStateIndex();
    for (const topic of this.state.topicNames()) {
      const list = this.state.between(topic, keepFrom, t);
      // The current message of a rarely published topic (a map, a description) stays.
      const current = list.length ? list : [this.state.latestAt(topic, t)].filter((m) => m !== undefined);
      for (const m of current) next.add(m);
    }
    this.state = next;
  }
}
