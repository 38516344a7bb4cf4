// Live time must only move forward for the TF buffer and entity lifetimes to make sense. A
// restarted or looping server (or a simulation reset) sends times from the past; rather than
// letting the consumer's state freeze at the old high-water mark, such a jump is reported as a
// reset so the consumer starts over. Small reorderings between topics stay under the threshold.

import type { Time } from '../../core/messages/index.js';

export interface TimeJump {
  fromNs: Time;
  toNs: Time;
}

export class TimeResetDetector {
  private highWater: Time | undefined;
  private session: string | undefined;

  constructor(private readonly thresholdNs: Time = 1_000_000_000n) {}

  /** Notes a time; returns the jump when it lies more than the threshold behind the latest. */
  observe(t: Time): TimeJump | undefined {
    const last = this.highWater;
    if (last !== undefined && last - t > this.thresholdNs) {
      this.highWater = t;
      return { fromNs: last, toNs: t };
    }
    if (last === undefined || t > last) this.highWater = t;
    return undefined;
  }

  /** True when a (re)connection reports a session other than the last one: a restarted server. */
  observeSession(sessionId: string | undefined): boolean {
    const changed = sessionId !== undefined && this.session !== undefined && sessionId !== this.session;
    if (sessionId !== undefined) this.session = sessionId;
    if (changed) this.highWater = undefined;
    return changed;
  }

  get latestNs(): Time | undefined { return this.highWater; }
}
