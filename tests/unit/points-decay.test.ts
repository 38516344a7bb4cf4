import { describe, expect, test } from 'vitest';
import { cloudKey, DecayBufferCache, planDecay, type DecayCloud } from '../../src/layers/points/decay';

const s = (sec: number) => BigInt(Math.round(sec * 1e9));
const cloud = (sec: number, bytes = 100, frameId = 'lidar'): DecayCloud => ({ stamp: s(sec), frameId, data: new Uint8Array(bytes) });
const stamps = (p: ReturnType<typeof planDecay>) => p.keep.map((e) => Number(e.cloud.stamp) / 1e9);

describe('planDecay', () => {
  const clouds = [cloud(1), cloud(2), cloud(3), cloud(4)];
  test('the window before now, oldest first; later clouds are not drawn', () => {
    const p = planDecay(clouds, s(3.5), { decaySeconds: 1.6 });
    expect(stamps(p)).toEqual([2, 3]);
    expect(p.dropped).toEqual({ future: 1, expired: 1, duplicate: 0, overBudget: 0 });
    expect(p.keep.map((e) => e.ageSeconds)).toEqual([1.5, 0.5]);
    expect(p.bytes).toBe(200);
  });
  test('decay 0 keeps only the newest; an old newest cloud is still shown', () => {
    expect(stamps(planDecay(clouds, s(3.5), { decaySeconds: 0 }))).toEqual([3]);
    expect(stamps(planDecay(clouds, s(60), { decaySeconds: 1 }))).toEqual([4]);
    expect(stamps(planDecay(clouds, s(0.5), { decaySeconds: 5 }))).toEqual([]);
  });
  test('the window is open at its old end', () => {
    expect(stamps(planDecay(clouds, s(4), { decaySeconds: 2 }))).toEqual([3, 4]);
  });
  test('the byte budget keeps the newest clouds; the newest is kept even when over it', () => {
    const p = planDecay(clouds, s(4), { decaySeconds: 10, budgetBytes: 250 });
    expect(stamps(p)).toEqual([3, 4]);
    expect(p.dropped.overBudget).toBe(2);
    const big = planDecay([cloud(1), cloud(2, 1000)], s(2), { decaySeconds: 10, budgetBytes: 250 });
    expect(stamps(big)).toEqual([2]);
    expect(big.dropped.overBudget).toBe(1);
    // A declared upload size counts instead of the message bytes.
    const declared = planDecay([{ ...cloud(1), bytes: 10 }, { ...cloud(2), bytes: 10 }], s(2), { decaySeconds: 10, budgetBytes: 25 });
    expect(stamps(declared)).toEqual([1, 2]);
  });
  test('a re-delivered message counts once; the later copy is the one kept', () => {
    const again = cloud(2);
    const p = planDecay([cloud(1), cloud(2), again], s(2), { decaySeconds: 10 });
    expect(stamps(p)).toEqual([1, 2]);
    expect(p.keep[1].cloud).toBe(again);
    expect(p.dropped.duplicate).toBe(1);
  });
});

describe('cloudKey', () => {
  test('stable across re-decoded copies, distinct across frames, stamps and sizes', () => {
    expect(cloudKey(cloud(1))).toBe(cloudKey(cloud(1)));
    expect(cloudKey(cloud(1))).not.toBe(cloudKey(cloud(1, 100, 'radar')));
    expect(cloudKey(cloud(1))).not.toBe(cloudKey({ ...cloud(1), stamp: s(1) + 1n }));
    expect(cloudKey(cloud(1))).not.toBe(cloudKey(cloud(1, 101)));
  });
});

describe('DecayBufferCache', () => {
  const setup = (budget: number) => {
    const released: string[] = [];
    let made = 0;
    const cache = new DecayBufferCache<string>(budget, (v, key) => released.push(`${key}=${v}`));
    const get = (key: string, bytes = 100) => cache.acquire(key, bytes, () => `${key}#${++made}`);
    return { cache, released, get, made: () => made };
  };
  test('hits reuse the value; misses create it', () => {
    const { cache, get, made } = setup(1000);
    expect(get('a')).toBe('a#1');
    cache.endFrame();
    expect(get('a')).toBe('a#1');
    expect(made()).toBe(1);
    expect(cache.bytes).toBe(100);
  });
  test('evicts the least recently used entry that is not in use', () => {
    const { cache, released, get } = setup(250);
    get('a'); get('b'); cache.endFrame();
    get('b'); cache.endFrame(); // b is now more recent than a
    get('c');
    expect(released).toEqual(['a=a#1']);
    expect(cache.keys().sort()).toEqual(['b', 'c']);
    expect(cache.bytes).toBe(200);
    expect(cache.evictions).toBe(1);
  });
  test('entries in use this frame stay until the frame ends', () => {
    const { cache, released, get } = setup(150);
    get('x'); get('y'); get('z');
    expect(released).toEqual([]);
    expect(cache.bytes).toBe(300);
    cache.endFrame();
    expect(released).toEqual(['x=x#1', 'y=y#2']);
    expect(cache.keys()).toEqual(['z']);
  });
  test('clear releases everything', () => {
    const { cache, released, get } = setup(1000);
    get('a'); get('b');
    cache.clear();
    expect(released.sort()).toEqual(['a=a#1', 'b=b#2']);
    expect(cache.size).toBe(0);
    expect(cache.bytes).toBe(0);
  });
});
