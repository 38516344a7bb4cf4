// Repaint gating. Each layer supplies a cheap fingerprint of what it would draw at a time,
// derived from message indices/stamps only (never from decoding): e.g. "index of the last
// message at or before t". The tracker re-evaluates fingerprints on each tick and reports
// which layers changed; an unchanged tick (paused, or playing between messages) draws nothing.
// Each layer's key is a generation counter, so keys only ever increase, even on a backward
// seek, and a renderer can cache "last drawn key" per layer.

import type { Time } from '../messages/index.js';
import { countAtOrBefore } from './time-search.js';

export type Fingerprint = number | bigint | string;
export type FingerprintAt = (t: Time) => Fingerprint;

/** Fingerprint for a topic whose drawn state is "the last message at or before t". */
export function indexFingerprint(sortedTimes: () => readonly Time[]): FingerprintAt {
  return (t) => countAtOrBefore(sortedTimes(), t);
}

interface LayerState { at: FingerprintAt; last: Fingerprint | undefined; key: number }

export interface RenderKeyUpdate {
  /** True when any layer's key changed: the frame must be drawn. */
  changed: boolean;
  changedLayers: string[];
}

export class RenderKeyTracker {
  private readonly layers = new Map<string, LayerState>();
  private _frameKey = 0;

  register(layer: string, fingerprintAt: FingerprintAt): void {
    this.layers.set(layer, { at: fingerprintAt, last: undefined, key: 0 });
    this._frameKey++; // a new layer must be drawn once
  }

  unregister(layer: string): void { if (this.layers.delete(layer)) this._frameKey++; }

  /** Evaluates every layer at t; bumps the keys of those whose fingerprint moved. */
  update(t: Time): RenderKeyUpdate {
    const changedLayers: string[] = [];
    for (const [name, s] of this.layers) {
      const fp = s.at(t);
      if (s.last === undefined || fp !== s.last) { s.last = fp; s.key++; changedLayers.push(name); }
    }
    if (changedLayers.length) this._frameKey++;
    return { changed: changedLayers.length > 0, changedLayers };
  }

  /** The layer's monotonically increasing key (0 until first evaluated). */
  key(layer: string): number { return this.layers.get(layer)?.key ?? 0; }

  /** Monotonic key of the whole view: changes exactly when some layer's key changes. */
  get frameKey(): number { return this._frameKey; }
}
