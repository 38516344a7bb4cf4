import { describe, expect, test } from 'vitest';
import { MAX_SPEED, MIN_SPEED, PlaybackClock } from '../../src/core/player/clock';

const S = 1_000_000_000n;
const MS = 1_000_000n;

describe('PlaybackClock', () => {
  test('starts paused at the start; advance does nothing while paused', () => {
    const c = new PlaybackClock({ startNs: 5n * S, endNs: 15n * S });
    expect(c.timeNs).toBe(5n * S);
    expect(c.playing).toBe(false);
    expect(c.advance(1000)).toBe(5n * S);
    c.play();
    expect(c.advance(250)).toBe(5n * S + 250n * MS);
    c.pause();
    expect(c.advance(10_000)).toBe(5n * S + 250n * MS);
    expect(c.timeNs).toBe(5n * S + 250n * MS);
  });

  test('speed scales wall time and is clamped to [0.1, 16]', () => {
    const c = new PlaybackClock({ startNs: 0n, endNs: 100n * S, speed: 2 });
    c.play();
    expect(c.advance(500)).toBe(1n * S); // 500 ms * 2
    c.speed = 0.5;
    expect(c.advance(1000)).toBe(1n * S + 500n * MS);
    c.speed = 100;
    expect(c.speed).toBe(MAX_SPEED);
    expect(c.advance(1000)).toBe(17n * S + 500n * MS);
    c.speed = 0.001;
    expect(c.speed).toBe(MIN_SPEED);
    expect(c.advance(1000)).toBe(17n * S + 600n * MS);
    c.speed = Number.NaN;
    expect(c.speed).toBe(1);
  });

  test('bigint time keeps nanosecond precision at epoch-sized stamps', () => {
    const start = 1_700_000_000_123_456_789n; // > 2^53
    const c = new PlaybackClock({ startNs: start, endNs: start + 10n * S });
    c.play();
    expect(c.advance(1)).toBe(start + 1n * MS);
    expect(c.advance(0.000001)).toBe(start + 1n * MS + 1n);
  });

  test('clamps at the end and pauses when not looping; play restarts from the start', () => {
    const c = new PlaybackClock({ startNs: 0n, endNs: 10n * S });
    c.play();
    c.seek(9n * S);
    expect(c.advance(3000)).toBe(10n * S);
    expect(c.playing).toBe(false);
    expect(c.atEnd).toBe(true);
    c.play();
    expect(c.timeNs).toBe(0n);
    expect(c.advance(1000)).toBe(1n * S);
  });

  test('loop wraps past the end keeping the overshoot', () => {
    const c = new PlaybackClock({ startNs: 2n * S, endNs: 12n * S, loop: true });
    c.play();
    c.seek(11n * S);
    // 11 s + 3 s = 14 s; span 10 s -> 2 s + (12 s % 10 s) = 4 s
    expect(c.advance(3000)).toBe(4n * S);
    expect(c.playing).toBe(true);
    // a jump of more than one span wraps by the remainder: 4 s + 25 s = 29 s -> 2 + 27 % 10 = 9 s
    expect(c.advance(25_000)).toBe(9n * S);
  });

  test('seek clamps into the range and keeps the play state', () => {
    const c = new PlaybackClock({ startNs: 1n * S, endNs: 3n * S });
    expect(c.seek(0n)).toBe(1n * S);
    expect(c.seek(10n * S)).toBe(3n * S);
    expect(c.seek(2n * S)).toBe(2n * S);
    expect(c.playing).toBe(false);
    c.play();
    c.seek(1n * S);
    expect(c.playing).toBe(true);
  });

  test('negative or NaN wall deltas do not move time', () => {
    const c = new PlaybackClock({ startNs: 0n, endNs: 10n * S });
    c.play();
    c.seek(5n * S);
    expect(c.advance(-100)).toBe(5n * S);
    expect(c.advance(Number.NaN)).toBe(5n * S);
  });

  test('rejects an inverted range', () => {
    expect(() => new PlaybackClock({ startNs: 2n, endNs: 1n })).toThrow(RangeError);
  });
});
