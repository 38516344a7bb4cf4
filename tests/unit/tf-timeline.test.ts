import { describe, expect, test } from 'vitest';
import { TfTimeline } from '../../src/core/tf/timeline';
import { createTransform } from '../../src/core/tf/transform';

const ID_Q = [0, 0, 0, 1];
const S = Math.SQRT1_2;

/** A timeline whose sample at stamp s has translation x = value(s). */
function filled(stamps: bigint[], value: (s: bigint) => number = (s) => Number(s)): TfTimeline {
  const tl = new TfTimeline();
  for (const s of stamps) tl.insert(s, [value(s), 0, 0], ID_Q);
  return tl;
}

function readX(tl: TfTimeline, t: bigint, interpolate = false, maxHold: bigint | null = null): number | string {
  const out = createTransform();
  const r = tl.read(out, t, interpolate, maxHold);
  return r === 'ok' ? out.translation[0] : r;
}

function stamps(tl: TfTimeline): bigint[] {
  return Array.from({ length: tl.size }, (_, i) => tl.stampAt(i));
}

describe('insert', () => {
  test('keeps time order whatever the arrival order; equal stamps replace', () => {
    const tl = new TfTimeline();
    expect(tl.insert(10n, [1, 0, 0], ID_Q)).toBe('appended');
    expect(tl.insert(30n, [3, 0, 0], ID_Q)).toBe('appended');
    expect(tl.insert(20n, [2, 0, 0], ID_Q)).toBe('inserted');
    expect(tl.insert(5n, [0.5, 0, 0], ID_Q)).toBe('inserted');
    expect(tl.insert(20n, [22, 0, 0], ID_Q)).toBe('replaced');
    expect(stamps(tl)).toEqual([5n, 10n, 20n, 30n]);
    expect([readX(tl, 5n), readX(tl, 10n), readX(tl, 20n), readX(tl, 30n)]).toEqual([0.5, 1, 22, 3]);
    expect(tl.firstStamp).toBe(5n);
    expect(tl.latestStamp).toBe(30n);
  });

  test('grows past its initial storage without corrupting values', () => {
    const tl = new TfTimeline();
    // Reverse order exercises the shifting insert on every sample.
    for (let i = 99; i >= 0; i--) tl.insert(BigInt(i), [i, -i, 2 * i], [0, 0, Math.sin(i / 100), Math.cos(i / 100)]);
    const out = createTransform();
    for (let i = 0; i < 100; i++) {
      expect(tl.read(out, BigInt(i), false, null)).toBe('ok');
      expect(Array.from(out.translation)).toEqual([i, -i, 2 * i]);
      expect(out.rotation[2]).toBeCloseTo(Math.sin(i / 100), 15);
    }
  });
});

describe('read', () => {
  const tl = filled([100n, 200n, 400n]);

  test('zero-order hold: the newest sample at or before t', () => {
    expect(readX(tl, 100n)).toBe(100);
    expect(readX(tl, 150n)).toBe(100);
    expect(readX(tl, 199n)).toBe(100);
    expect(readX(tl, 200n)).toBe(200);
    expect(readX(tl, 399n)).toBe(200);
  });

  test('before the first sample there is no answer, in both modes', () => {
    expect(readX(tl, 99n)).toBe('before-first');
    expect(readX(tl, 99n, true)).toBe('before-first');
    expect(readX(new TfTimeline(), 0n)).toBe('empty');
  });

  test('after the last sample both modes hold it (no extrapolation), limited by maxHold', () => {
    expect(readX(tl, 10_000n)).toBe(400);
    expect(readX(tl, 10_000n, true)).toBe(400);
    expect(readX(tl, 450n, false, 50n)).toBe(400);
    expect(readX(tl, 451n, false, 50n)).toBe('stale');
    expect(readX(tl, 451n, true, 50n)).toBe('stale');
    // maxHold does not apply inside the recorded span.
    expect(readX(tl, 399n, false, 50n)).toBe(200);
  });

  test('interpolation: linear between samples, exact at samples', () => {
    expect(readX(tl, 150n, true)).toBeCloseTo(150, 12);
    expect(readX(tl, 300n, true)).toBeCloseTo(300, 12);
    expect(readX(tl, 350n, true)).toBeCloseTo(350, 12);
    expect(readX(tl, 200n, true)).toBe(200);
  });

  test('interpolation slerps rotation', () => {
    const r = new TfTimeline();
    r.insert(0n, [0, 0, 0], ID_Q);
    r.insert(1000n, [0, 0, 0], [0, 0, S, S]);
    const out = createTransform();
    expect(r.read(out, 500n, true, null)).toBe('ok');
    expect(out.rotation[2]).toBeCloseTo(Math.sin(Math.PI / 8), 14);
    expect(out.rotation[3]).toBeCloseTo(Math.cos(Math.PI / 8), 14);
    expect(r.read(out, 500n, false, null)).toBe('ok');
    expect(Array.from(out.rotation)).toEqual(ID_Q);
  });

  test('the fraction is exact for epoch-sized stamps', () => {
    const base = 1_700_000_000_000_000_000n;
    const r = new TfTimeline();
    r.insert(base, [0, 0, 0], ID_Q);
    r.insert(base + 4n, [4, 0, 0], ID_Q);
    // As numbers, base and base + 1 are the same value; bigint keeps them apart.
    expect(readX(r, base + 1n, true)).toBeCloseTo(1, 12);
    expect(readX(r, base + 3n)).toBe(0);
  });

  test('random reads agree with a brute-force reference (the read-position hint never lies)', () => {
    let seed = 11;
    const rnd = () => ((seed = (seed * 1664525 + 1013904223) >>> 0) / 2 ** 32);
    const ss = Array.from({ length: 200 }, (_, i) => BigInt(i * 10 + Math.floor(rnd() * 5)));
    const t = filled(ss);
    const ref = (q: bigint) => {
      let best: bigint | null = null;
      for (const s of ss) if (s <= q) best = s;
      return best === null ? 'before-first' : Number(best);
    };
    // Mostly forward steps (playback) with jumps both ways (seeks).
    let q = 0n;
    for (let k = 0; k < 2000; k++) {
      q = rnd() < 0.9 ? q + BigInt(Math.floor(rnd() * 15)) : BigInt(Math.floor(rnd() * 2100) - 50);
      expect(readX(t, q), `t=${q}`).toBe(ref(q));
    }
  });
});

describe('evictBefore', () => {
  test('keeps the newest sample at or before the cutoff, drops older ones', () => {
    const tl = filled([0n, 10n, 20n, 30n, 40n]);
    expect(tl.evictBefore(25n)).toBe(2);
    expect(stamps(tl)).toEqual([20n, 30n, 40n]);
    // A hold at the cutoff still reads the sample it would have read before.
    expect(readX(tl, 25n)).toBe(20);
    expect(readX(tl, 19n)).toBe('before-first');
  });

  test('always keeps the latest sample, and is a no-op when nothing is old', () => {
    const tl = filled([0n, 10n]);
    expect(tl.evictBefore(1000n)).toBe(1);
    expect(stamps(tl)).toEqual([10n]);
    expect(tl.evictBefore(1000n)).toBe(0);
    expect(tl.evictBefore(-5n)).toBe(0);
    expect(tl.size).toBe(1);
  });

  test('a long stream with rolling eviction stays small and reads correctly (compaction)', () => {
    const tl = new TfTimeline();
    for (let i = 0; i < 5000; i++) {
      tl.insert(BigInt(i), [i, 0, 0], ID_Q);
      tl.evictBefore(BigInt(i - 50));
      expect(tl.size).toBeLessThanOrEqual(52);
      if (i % 97 === 0 && i >= 25) {
        expect(readX(tl, BigInt(i - 25))).toBe(i - 25);
        expect(readX(tl, BigInt(i))).toBe(i);
      }
    }
    expect(tl.firstStamp).toBe(4949n);
    expect(tl.approxBytes).toBeLessThan(64 * 1024);
  });

  test('clear empties it', () => {
    const tl = filled([1n, 2n]);
    tl.clear();
    expect(tl.size).toBe(0);
    expect(tl.latestStamp).toBeUndefined();
    expect(readX(tl, 5n)).toBe('empty');
    expect(tl.readLatest(createTransform())).toBe(false);
  });
});
