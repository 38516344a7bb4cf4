// Backward-seek latency with the real Player on the large recording. Each trial starts from an
// empty decoded-batch cache at its own time t, so "cold" means that time was never loaded by
// this player (the file itself is in the OS page cache: it was just written). Timed: from
// player.seek(target) until player.settled() resolves and latest(lidar) is the scan at or just
// before the target; a wrong or missing scan is counted, not timed away.

import type { Player } from '../../core/player/player.js';
import { performance } from 'node:perf_hooks';
import { LIDAR_PERIOD_NS, LIDAR_TOPIC } from './robot-log.js';

const S = 1_000_000_000n;

export type SeekKind = 'back 1 s' | 'back 10 s' | 'to start';
export type SeekState = 'warm, played through' | 'cold' | 'warm';

export interface SeekSample {
  kind: SeekKind;
  state: SeekState;
  ms: number;
  ok: boolean;
  /** File bytes the seek read (when the source counts them). */
  bytesRead: number;
}

export interface SeekOptions {
  trials: number;
  /** Start of the lidar stamps (scan k at lidarStartNs + k × 100 ms). */
  lidarStartNs: bigint;
  /** Seconds of playback before the first measurement of a trial. */
  playS?: number;
  /** Bytes read from the file so far, for the bytes each seek reads. */
  bytesRead?: () => number;
}

/** The lidar stamp latest() must return at `t`. */
export function expectedScan(t: bigint, lidarStartNs: bigint): bigint {
  return lidarStartNs + ((t - lidarStartNs) / LIDAR_PERIOD_NS) * LIDAR_PERIOD_NS;
}

async function settleAt(p: Player, t: bigint): Promise<void> {
  p.seek(t);
  await p.settled();
}

export async function measureSeeks(p: Player, opts: SeekOptions): Promise<SeekSample[]> {
  const { startNs, endNs } = p.clock;
  const samples: SeekSample[] = [];
  const measure = async (kind: SeekKind, state: SeekState, target: bigint) => {
    const b0 = opts.bytesRead?.() ?? 0;
    const t0 = performance.now();
    p.seek(target);
    await p.settled();
    const m = p.latest(LIDAR_TOPIC);
    const ms = performance.now() - t0;
    const ok = m?.message.kind === 'point-cloud' && m.logTime === expectedScan(p.timeNs, opts.lidarStartNs);
    samples.push({ kind, state, ms, ok, bytesRead: (opts.bytesRead?.() ?? 0) - b0 });
  };
  const playS = opts.playS ?? 3;
  if (endNs - startNs < 14n * S) throw new Error('the recording is too short for the seek trials (14 s of log needed: --size-gb 0.1 or more)');
  for (let k = 0; k < opts.trials; k++) {
    // Trials spread over the middle of the recording, each at least 10 s from its start.
    const frac = opts.trials > 1 ? 0.3 + (0.6 * k) / (opts.trials - 1) : 0.5;
    const t = startNs + 11n * S + BigInt(Math.round(Number(endNs - startNs - 12n * S) * frac));
    p.cache.clear();
    // Play forward to t at 10 frames per second of playback, as the viewer's loop would.
    await settleAt(p, t - BigInt(playS) * S);
    p.clock.play();
    while (p.timeNs < t && p.clock.playing) { p.tick(100); await p.settled(); }
    p.clock.pause();
    // Let the read-ahead finish so it does not run under the next measurements.
    await settleAt(p, t + S);
    await settleAt(p, t);
    await measure('back 1 s', 'warm, played through', t - S);
    // Jumped to t without playing: only t's own window is loaded.
    p.cache.clear();
    await settleAt(p, t);
    await measure('back 1 s', 'cold', t - S);
    await measure('back 10 s', 'cold', t - 10n * S);
    await settleAt(p, t);
    await measure('back 10 s', 'warm', t - 10n * S);
    await measure('to start', 'cold', startNs);
    await settleAt(p, t);
    await measure('to start', 'warm', startNs);
  }
  return samples;
}
