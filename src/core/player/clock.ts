// Playback time as pure arithmetic: the UI ticks `advance(wallDtMs)` from its frame loop and
// reads the time back. Nothing here schedules or emits, so it is trivially testable and the
// same clock serves a file, a test or a profiling autoplay loop.

import type { Time } from '../messages/index.js';

export const MIN_SPEED = 0.1;
export const MAX_SPEED = 16;

export interface PlaybackClockOptions {
  startNs: Time;
  endNs: Time;
  loop?: boolean;
  speed?: number;
}

export class PlaybackClock {
  readonly startNs: Time;
  readonly endNs: Time;
  loop: boolean;
  private t: Time;
  private _playing = false;
  private _speed = 1;

  constructor(opts: PlaybackClockOptions) {
    if (opts.endNs < opts.startNs) throw new RangeError('PlaybackClock: endNs < startNs');
    this.startNs = opts.startNs;
    this.endNs = opts.endNs;
    this.loop = opts.loop ?? false;
    this.t = opts.startNs;
    if (opts.speed !== undefined) this.speed = opts.speed;
  }

  get timeNs(): Time { return this.t; }
  get playing(): boolean { return this._playing; }
  /** True when stopped at the end of a non-looping range. */
  get atEnd(): boolean { return this.t >= this.endNs; }

  get speed(): number { return this._speed; }
  set speed(s: number) {
    // NaN would poison every later advance; fall back to real time.
    this._speed = Number.isFinite(s) ? Math.min(MAX_SPEED, Math.max(MIN_SPEED, s)) : 1;
  }

  /** Playing from the end of a non-looping range restarts it, like every media player. */
  play(): void {
    if (!this.loop && this.t >= this.endNs) this.t = this.startNs;
    this._playing = true;
  }

  pause(): void { this._playing = false; }

  /** Jumps to tNs clamped into [start, end]; keeps the play/pause state. */
  seek(tNs: Time): Time {
    this.t = tNs < this.startNs ? this.startNs : tNs > this.endNs ? this.endNs : tNs;
    return this.t;
  }

  /**
   * Moves time by wall-clock milliseconds times speed. Past the end it wraps to the start when
   * looping (keeping the overshoot), else clamps at the end and pauses.
   */
  advance(wallDtMs: number): Time {
    if (!this._playing || !(wallDtMs > 0)) return this.t;
    // The delta is small, so a double is exact enough; absolute times stay bigint.
    const dt = BigInt(Math.round(wallDtMs * 1e6 * this._speed));
    let next = this.t + dt;
    if (next > this.endNs) {
      const span = this.endNs - this.startNs;
      if (this.loop && span > 0n) next = this.startNs + ((next - this.startNs) % span);
      else if (this.loop) next = this.startNs;
      else { next = this.endNs; this._playing = false; }
    }
    this.t = next;
    return next;
  }
}
