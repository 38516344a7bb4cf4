import { describe, expect, test } from 'vitest';
import { TfBuffer } from '../../src/core/tf/buffer';
import { ingestFrameTransforms, type TfMessage } from '../../src/core/tf/ingest';

const S = Math.SQRT1_2;
const SEC = 1_000_000_000n;

const tr = (parent: string, child: string, stamp: bigint, x: number, rotZ = 0, rotW = 1) => ({
  stamp, parentFrameId: parent, childFrameId: child, translation: { x, y: 0, z: 0 }, rotation: { x: 0, y: 0, z: rotZ, w: rotW },
});

describe('ingestFrameTransforms', () => {
  test('feeds static and dynamic messages with {x, y, z, w} vectors', () => {
    const b = new TfBuffer();
    const stat: TfMessage = { isStatic: true, transforms: [tr('base_link', 'laser', 0n, 0.5)] };
    const dyn: TfMessage = { isStatic: false, transforms: [tr('odom', 'base_link', SEC, 2, S, S), tr('map', 'odom', SEC, 1)] };
    expect(ingestFrameTransforms(b, stat)).toEqual({ accepted: 1, rejected: 0 });
    expect(ingestFrameTransforms(b, dyn)).toEqual({ accepted: 2, rejected: 0 });
    const r = b.lookup('map', 'laser', 2n * SEC);
    if (!r.ok) throw new Error(r.message);
    // Same hand-computed chain as the buffer tests: (1,0,0) + (2,0,0) + Rz90·(0.5,0,0)
    expect(Array.from(r.transform.translation).map((v) => +v.toFixed(12))).toEqual([3, 0.5, 0]);
    expect(b.frames().find((f) => f.name === 'laser')?.isStatic).toBe(true);
    expect(b.frames().find((f) => f.name === 'odom')?.isStatic).toBe(false);
    // Static means time-independent: it answers before any stamp.
    expect(b.lookup('base_link', 'laser', -SEC).ok).toBe(true);
  });

  test('counts rejections (accumulating into a given counter) and keeps the good ones', () => {
    const b = new TfBuffer();
    const counts = { accepted: 0, rejected: 0 };
    ingestFrameTransforms(b, { isStatic: false, transforms: [tr('a', 'b', 0n, 1), tr('b', 'a', 0n, 1), tr('c', 'b', 0n, 1)] }, counts);
    ingestFrameTransforms(b, {
      isStatic: false,
      transforms: [{ ...tr('b', 'd', 0n, 1), translation: undefined as unknown as { x: number; y: number; z: number } }, tr('b', 'e', 0n, 3)],
    }, counts);
    expect(counts).toEqual({ accepted: 2, rejected: 3 });
    expect(b.statusList().map((s) => s.code)).toEqual(['loop-rejected', 'reparent-rejected', 'invalid-transform']);
    expect(b.lookup('a', 'e', 0n).ok).toBe(true);
  });

  test('the buffer keeps values, not the reused input arrays', () => {
    const b = new TfBuffer();
    ingestFrameTransforms(b, { isStatic: false, transforms: [tr('a', 'b', 0n, 1), tr('a', 'c', 0n, 7)] });
    const r = b.lookup('a', 'b', 0n);
    expect(r.ok && r.transform.translation[0]).toBe(1);
  });
});
