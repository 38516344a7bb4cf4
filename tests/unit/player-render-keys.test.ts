import { describe, expect, test } from 'vitest';
import { RenderKeyTracker, indexFingerprint } from '../../src/core/player/render-keys';
import { PlaybackClock } from '../../src/core/player/clock';
import { SceneEntityStore } from '../../src/core/player/scene-entity-store';
import { emptyEntity } from '../../src/core/messages';

const S = 1_000_000_000n;
const MS = 1_000_000n;

describe('RenderKeyTracker', () => {
  test('paused view: keys never change across ticks, so no frames are drawn', () => {
    const clock = new PlaybackClock({ startNs: 0n, endNs: 10n * S });
    const times = [1n * S, 2n * S, 3n * S];
    const keys = new RenderKeyTracker();
    keys.register('/cloud', indexFingerprint(() => times));
    clock.seek(2500n * MS);
    expect(keys.update(clock.timeNs).changed).toBe(true); // first evaluation draws once
    const k = keys.key('/cloud');
    const frame = keys.frameKey;
    for (let i = 0; i < 100; i++) {
      clock.advance(16.7); // paused: no motion
      expect(keys.update(clock.timeNs)).toEqual({ changed: false, changedLayers: [] });
    }
    expect(keys.key('/cloud')).toBe(k);
    expect(keys.frameKey).toBe(frame);
  });

  test('playing: the key changes only when a new message becomes current', () => {
    const clock = new PlaybackClock({ startNs: 0n, endNs: 10n * S });
    const times = [1n * S, 2n * S];
    const keys = new RenderKeyTracker();
    keys.register('/scan', indexFingerprint(() => times));
    keys.update(clock.timeNs);
    clock.play();
    const drawn: bigint[] = [];
    for (let i = 0; i < 30; i++) { // 30 ticks of 100 ms: 0.1 s .. 3.0 s
      const t = clock.advance(100);
      if (keys.update(t).changed) drawn.push(t);
    }
    expect(drawn).toEqual([1n * S, 2n * S]);
    expect(keys.key('/scan')).toBe(3);
  });

  test('keys only increase, even on a backward seek; only the changed layer bumps', () => {
    const a = [1n * S, 5n * S];
    const b = [3n * S];
    const keys = new RenderKeyTracker();
    keys.register('a', indexFingerprint(() => a));
    keys.register('b', indexFingerprint(() => b));
    keys.update(6n * S);
    expect([keys.key('a'), keys.key('b')]).toEqual([1, 1]);
    expect(keys.update(4n * S).changedLayers).toEqual(['a']); // a: 2 -> 1 message; b unchanged
    expect([keys.key('a'), keys.key('b')]).toEqual([2, 1]);
    expect(keys.update(2n * S).changedLayers).toEqual(['b']);
    expect([keys.key('a'), keys.key('b')]).toEqual([2, 2]);
  });

  test('a live message arriving at or before the playhead changes the key', () => {
    const times: bigint[] = [1n * S];
    const keys = new RenderKeyTracker();
    keys.register('/live', indexFingerprint(() => times));
    keys.update(2n * S);
    expect(keys.update(2n * S).changed).toBe(false);
    times.push(2n * S);
    expect(keys.update(2n * S).changed).toBe(true);
  });

  test('scene entities: an expiry repaints even though no message arrives', () => {
    const store = new SceneEntityStore();
    const e = emptyEntity(0n, 'map', 'car');
    e.lifetime = 2n * S;
    store.ingest(1n * S, { kind: 'scene-update', deletions: [], entities: [e] });
    const keys = new RenderKeyTracker();
    keys.register('/markers', indexFingerprint(() => store.changeTimes()));
    const changedAt = [500n * MS, 1500n * MS, 2500n * MS, 3500n * MS, 4500n * MS]
      .filter((t) => keys.update(t).changed);
    expect(changedAt).toEqual([500n * MS, 1500n * MS, 3500n * MS]); // first draw, add, expiry
  });

  test('register and unregister bump the frame key; unknown layers read 0', () => {
    const keys = new RenderKeyTracker();
    const f0 = keys.frameKey;
    keys.register('x', () => 0);
    expect(keys.frameKey).toBe(f0 + 1);
    keys.unregister('x');
    expect(keys.frameKey).toBe(f0 + 2);
    keys.unregister('x');
    expect(keys.frameKey).toBe(f0 + 2);
    expect(keys.key('nope')).toBe(0);
  });
});
