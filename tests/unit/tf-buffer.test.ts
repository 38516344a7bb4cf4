import { describe, expect, test } from 'vitest';
import { Matrix4, Quaternion } from '@math.gl/core';
import { TfBuffer, DEFAULT_TF_WINDOW_NS, type TfLookupResult } from '../../src/core/tf/buffer';
import { applyTransform, createTransform, type Transform } from '../../src/core/tf/transform';
import type { TfStatus } from '../../src/core/tf/status';

const S = Math.SQRT1_2;
const ID = [0, 0, 0, 1];
const RZ90 = [0, 0, S, S];
const RZM90 = [0, 0, -S, S];
const SEC = 1_000_000_000n;

function ok(r: TfLookupResult): Transform {
  if (!r.ok) throw new Error(`lookup failed: ${r.reason}: ${r.message}`);
  return r.transform;
}

function expectClose(a: ArrayLike<number>, b: ArrayLike<number>, tol = 1e-12) {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) expect(Math.abs(a[i] - b[i]), `index ${i}: ${a[i]} vs ${b[i]}`).toBeLessThanOrEqual(tol);
}

function expectSameRotation(q: ArrayLike<number>, ref: ArrayLike<number>, tol = 1e-12) {
  const s = q[0] * ref[0] + q[1] * ref[1] + q[2] * ref[2] + q[3] * ref[3] < 0 ? -1 : 1;
  expectClose([q[0] * s, q[1] * s, q[2] * s, q[3] * s], ref, tol);
}

const pt = (t: Transform, p: number[]) => Array.from(applyTransform([0, 0, 0], t, p));

/**
 *   world ─ map (static: t=(10,0,0), Rz90) ─ odom (dynamic) ─ base_link (dynamic) ┬ laser  (static: t=(0.5,0,0))
 *        │                                                                        └ camera (static: t=(0,0.3,0), Rz-90)
 *        └ other (static: t=(0,0,7))
 * map_from_odom = (1,0,0); odom_from_base_link = (2,0,0)·Rz90, both at t = 1 s.
 */
function robot(buffer = new TfBuffer()): TfBuffer {
  const set = (parent: string, child: string, translation: number[], rotation: number[], isStatic: boolean, stampNs = SEC) =>
    expect(buffer.setTransform({ parent, child, stampNs, translation, rotation }, { isStatic })).toBe('ok');
  set('world', 'map', [10, 0, 0], RZ90, true, 0n);
  set('world', 'other', [0, 0, 7], ID, true, 0n);
  set('map', 'odom', [1, 0, 0], ID, false);
  set('odom', 'base_link', [2, 0, 0], RZ90, false);
  set('base_link', 'laser', [0.5, 0, 0], ID, true, 0n);
  set('base_link', 'camera', [0, 0.3, 0], RZM90, true, 0n);
  return buffer;
}

describe('lookups through the nearest common ancestor (hand-computed)', () => {
  const b = robot();

  test('descendant into ancestor: map_from_laser', () => {
    // laser origin → base_link (0.5,0,0) → odom Rz90·(0.5,0,0)+(2,0,0) = (2,0.5,0) → map +(1,0,0)
    const t = ok(b.lookup('map', 'laser', 2n * SEC));
    expectClose(t.translation, [3, 0.5, 0]);
    expectSameRotation(t.rotation, RZ90);
    expectClose(pt(t, [1, 0, 0]), [3, 1.5, 0]);
  });

  test('ancestor into descendant is the inverse: laser_from_map', () => {
    const t = ok(b.lookup('laser', 'map', 2n * SEC));
    expectClose(pt(t, [3, 0.5, 0]), [0, 0, 0]);
    expectClose(pt(t, [3, 1.5, 0]), [1, 0, 0]);
    expectSameRotation(t.rotation, RZM90);
  });

  test('siblings: laser_from_camera', () => {
    const t = ok(b.lookup('laser', 'camera', 2n * SEC));
    // camera origin in base_link (0,0.3,0); laser origin (0.5,0,0); same orientation axes except camera's Rz-90.
    expectClose(t.translation, [-0.5, 0.3, 0]);
    expectSameRotation(t.rotation, RZM90);
    // camera's x axis is base_link's -y.
    expectClose(pt(t, [1, 0, 0]), [-0.5, -0.7, 0]);
  });

  test('cousins across the root: other_from_laser', () => {
    // world_from_laser: map_from_laser = (3,0.5,0)·Rz90, then world_from_map = (10,0,0)·Rz90:
    // Rz90·(3,0.5,0) + (10,0,0) = (-0.5,3,0) + (10,0,0) = (9.5,3,0), rotation Rz180; other is world shifted up 7.
    const t = ok(b.lookup('other', 'laser', 2n * SEC));
    expectClose(t.translation, [9.5, 3, -7]);
    expectSameRotation(t.rotation, [0, 0, 1, 0]);
  });

  test('a frame into itself is identity, even one the buffer has never seen', () => {
    expectClose(ok(b.lookup('laser', 'laser', 0n)).translation, [0, 0, 0]);
    expectClose(ok(b.lookup('nowhere', 'nowhere', 0n)).rotation, ID);
  });

  test('leading slashes are the same frame (ROS 1 spelling)', () => {
    expectClose(ok(b.lookup('/map', '/laser', 2n * SEC)).translation, [3, 0.5, 0]);
    expect(b.setTransform({ parent: '/laser', child: '/tip', stampNs: 0n, translation: [1, 0, 0], rotation: ID }, { isStatic: true })).toBe('ok');
    expectClose(ok(b.lookup('map', 'tip', 2n * SEC)).translation, [3, 1.5, 0]);
    expect(b.parentOf('tip')).toBe('laser');
  });
});

describe('lookups against math.gl on a random tree', () => {
  test('every pair of frames, at several times, matches a Matrix4 chain', () => {
    let seed = 5;
    const r = () => ((seed = (seed * 1664525 + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
    const b = new TfBuffer();
    const parentOf: number[] = [-1];
    const world: Record<number, (tNs: bigint) => Matrix4> = { 0: () => new Matrix4() };
    const N = 14;
    for (let i = 1; i < N; i++) {
      const p = Math.floor(((r() + 1) / 2) * i);
      parentOf.push(p);
      const isStatic = i % 3 === 0;
      // Two samples per dynamic edge; zero-order hold picks the first before 2 s.
      const samples = [0, 1].map(() => ({ t: [r() * 5, r() * 5, r() * 5], q: Array.from(new Quaternion(r(), r(), r(), r()).normalize()) }));
      for (const [k, s] of (isStatic ? samples.slice(0, 1) : samples).entries()) {
        b.setTransform({ parent: `f${p}`, child: `f${i}`, stampNs: BigInt(k + 1) * SEC, translation: s.t, rotation: s.q }, { isStatic });
      }
      const local = (tNs: bigint) => {
        const s = !isStatic && tNs >= 2n * SEC ? samples[1] : samples[0];
        return new Matrix4().translate(s.t).multiplyRight(new Matrix4().fromQuaternion(s.q));
      };
      world[i] = (tNs) => world[p](tNs).clone().multiplyRight(local(tNs));
    }
    for (const tNs of [1n * SEC, 1_500_000_000n, 2n * SEC, 9n * SEC]) {
      for (let a = 0; a < N; a++) {
        for (let c = 0; c < N; c++) {
          const ref = world[a](tNs).clone().invert().multiplyRight(world[c](tNs));
          const got = ok(b.lookup(`f${a}`, `f${c}`, tNs));
          const m = new Matrix4().translate(Array.from(got.translation)).multiplyRight(new Matrix4().fromQuaternion(Array.from(got.rotation)));
          expectClose(m, ref, 1e-9);
        }
      }
    }
  });
});

describe('static vs dynamic, zero-order hold vs interpolation', () => {
  function moving() {
    const b = new TfBuffer();
    b.setTransform({ parent: 'map', child: 'base', stampNs: 1n * SEC, translation: [0, 0, 0], rotation: ID });
    b.setTransform({ parent: 'map', child: 'base', stampNs: 2n * SEC, translation: [10, 0, 0], rotation: RZ90 });
    b.setTransform({ parent: 'base', child: 'laser', stampNs: 5n * SEC, translation: [1, 0, 0], rotation: ID }, { isStatic: true });
    return b;
  }

  test('static transforms answer at any time, dynamic ones only from their first sample', () => {
    const b = moving();
    expectClose(ok(b.lookup('base', 'laser', -100n * SEC)).translation, [1, 0, 0]);
    expectClose(ok(b.lookup('base', 'laser', 0n)).translation, [1, 0, 0]);
    const before = b.lookup('map', 'laser', SEC - 1n);
    expect(before.ok).toBe(false);
    if (!before.ok) {
      expect(before.reason).toBe('no-data-at-time');
      expect(before.frame).toBe('base');
      expect(before.message).toContain('before its first sample');
    }
    expect(b.lookup('map', 'laser', SEC - 1n, { interpolate: true }).ok).toBe(false);
  });

  test('zero-order hold by default: the latest sample at or before t', () => {
    const b = moving();
    expectClose(ok(b.lookup('map', 'base', 1n * SEC)).translation, [0, 0, 0]);
    expectClose(ok(b.lookup('map', 'base', 1_500_000_000n)).translation, [0, 0, 0]);
    expectClose(ok(b.lookup('map', 'base', 2n * SEC - 1n)).translation, [0, 0, 0]);
    expectClose(ok(b.lookup('map', 'base', 2n * SEC)).translation, [10, 0, 0]);
  });

  test('interpolation: lerp + slerp between samples, exact at them', () => {
    const b = moving();
    const mid = ok(b.lookup('map', 'base', 1_500_000_000n, { interpolate: true }));
    expectClose(mid.translation, [5, 0, 0]);
    expectSameRotation(mid.rotation, [0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)]);
    const quarter = ok(b.lookup('map', 'laser', 1_250_000_000n, { interpolate: true }));
    // base at (2.5,0,0) rotated 22.5°; laser 1 m along base's x.
    const a = Math.PI / 8;
    expectClose(quarter.translation, [2.5 + Math.cos(a), Math.sin(a), 0]);
    expectClose(ok(b.lookup('map', 'base', 2n * SEC, { interpolate: true })).translation, [10, 0, 0]);
  });

  test('after the last sample both modes hold it; maxHoldNs limits how long', () => {
    const b = moving();
    expectClose(ok(b.lookup('map', 'laser', 100n * SEC)).translation, [10, 1, 0]);
    expectClose(ok(b.lookup('map', 'laser', 100n * SEC, { interpolate: true })).translation, [10, 1, 0]);
    expect(b.lookup('map', 'laser', 2_400_000_000n, { maxHoldNs: SEC / 2n }).ok).toBe(true);
    const stale = b.lookup('map', 'laser', 2_600_000_000n, { maxHoldNs: SEC / 2n });
    expect(stale.ok || stale.reason).toBe('no-data-at-time');
    // The buffer-wide default applies unless a lookup overrides it.
    const limited = new TfBuffer({ maxHoldNs: SEC / 2n });
    limited.setTransform({ parent: 'map', child: 'base', stampNs: 1n * SEC, translation: [0, 0, 0], rotation: ID });
    expect(limited.lookup('map', 'base', 2n * SEC).ok).toBe(false);
    expect(limited.lookup('map', 'base', 2n * SEC, { maxHoldNs: null }).ok).toBe(true);
  });

  test("'latest' reads every edge at its newest sample", () => {
    const b = moving();
    expectClose(ok(b.lookup('map', 'laser', 'latest')).translation, [10, 1, 0]);
  });

  test('a child published both static and dynamic: warned; static before the first sample, dynamic after', () => {
    const b = new TfBuffer();
    b.setTransform({ parent: 'a', child: 'b', stampNs: 0n, translation: [1, 0, 0], rotation: ID }, { isStatic: true });
    expect(b.setTransform({ parent: 'a', child: 'b', stampNs: 5n * SEC, translation: [2, 0, 0], rotation: ID })).toBe('ok');
    expectClose(ok(b.lookup('a', 'b', 1n * SEC)).translation, [1, 0, 0]);
    expectClose(ok(b.lookup('a', 'b', 6n * SEC)).translation, [2, 0, 0]);
    expect(b.statusList().map((s) => [s.code, s.severity, s.child])).toEqual([['static-and-dynamic', 'warning', 'b']]);
  });

  test('a re-sent static replaces the value; out-of-order dynamic samples land in time order', () => {
    const b = new TfBuffer();
    b.setTransform({ parent: 'a', child: 's', stampNs: 0n, translation: [1, 0, 0], rotation: ID }, { isStatic: true });
    b.setTransform({ parent: 'a', child: 's', stampNs: 0n, translation: [4, 0, 0], rotation: ID }, { isStatic: true });
    expectClose(ok(b.lookup('a', 's', 0n)).translation, [4, 0, 0]);
    for (const s of [3n, 1n, 2n]) b.setTransform({ parent: 'a', child: 'd', stampNs: s * SEC, translation: [Number(s), 0, 0], rotation: ID });
    expectClose(ok(b.lookup('a', 'd', 2_500_000_000n)).translation, [2, 0, 0]);
  });

  test('quaternions are normalised on the way in', () => {
    const b = new TfBuffer();
    b.setTransform({ parent: 'a', child: 'b', stampNs: 0n, translation: [0, 0, 0], rotation: [0, 0, 3, 3] });
    expectClose(ok(b.lookup('a', 'b', 0n)).rotation, RZ90, 1e-15);
  });
});

describe('failures', () => {
  test('unknown frames are named', () => {
    const b = robot();
    const r = b.lookup('map', 'gripper', SEC);
    expect(r.ok).toBe(false);
    if (!r.ok) { expect(r.reason).toBe('unknown-frame'); expect(r.frame).toBe('gripper'); expect(r.message).toContain('gripper'); }
    const r2 = b.lookup('nope', 'map', SEC);
    expect(!r2.ok && r2.frame).toBe('nope');
  });

  test('two trees with no common ancestor are not connected', () => {
    const b = robot();
    b.setTransform({ parent: 'island', child: 'rock', stampNs: 0n, translation: [1, 0, 0], rotation: ID }, { isStatic: true });
    const r = b.lookup('map', 'rock', SEC);
    expect(r.ok || r.reason).toBe('not-connected');
    expect(ok(b.lookup('island', 'rock', SEC)).translation[0]).toBe(1);
  });

  test('connecting the trees later is seen by lookups (cached root paths are invalidated)', () => {
    const b = robot();
    b.setTransform({ parent: 'island', child: 'rock', stampNs: 0n, translation: [1, 0, 0], rotation: ID }, { isStatic: true });
    expect(b.lookup('map', 'rock', SEC).ok).toBe(false);
    const v = b.structureVersion;
    b.setTransform({ parent: 'world', child: 'island', stampNs: 0n, translation: [0, 5, 0], rotation: ID }, { isStatic: true });
    expect(b.structureVersion).toBeGreaterThan(v);
    // world_from_rock = (1,5,0); map_from_world = inverse of (10,0,0)·Rz90 → Rz-90·((1,5,0) - (10,0,0)) = (5, 9, 0)
    expectClose(ok(b.lookup('map', 'rock', SEC)).translation, [5, 9, 0]);
  });

  test('invalid input is refused with a status and changes nothing', () => {
    const b = new TfBuffer();
    const bad = [
      { parent: '', child: 'c', stampNs: 0n, translation: [0, 0, 0], rotation: ID },
      { parent: 'p', child: 'c', stampNs: 0n, translation: [NaN, 0, 0], rotation: ID },
      { parent: 'p', child: 'c', stampNs: 0n, translation: [0, 0, 0], rotation: [0, 0, 0, 0] },
      { parent: 'p', child: 'c', stampNs: 5 as unknown as bigint, translation: [0, 0, 0], rotation: ID },
    ];
    for (const t of bad) expect(b.setTransform(t)).toBe('invalid-transform');
    expect(b.frames()).toEqual([]);
    expect(b.statusList().every((s) => s.code === 'invalid-transform')).toBe(true);
    const messages = b.statusList().map((s) => s.message);
    expect(messages).toHaveLength(4);
    for (const why of ['empty frame name', 'non-finite translation', 'quaternion', 'bigint']) {
      expect(messages.some((m) => m.includes(why)), why).toBe(true);
    }
  });

  test('the frame table is bounded', () => {
    const b = new TfBuffer({ maxFrames: 3 });
    expect(b.setTransform({ parent: 'a', child: 'b', stampNs: 0n, translation: [0, 0, 0], rotation: ID })).toBe('ok');
    expect(b.setTransform({ parent: 'b', child: 'c', stampNs: 0n, translation: [0, 0, 0], rotation: ID })).toBe('ok');
    expect(b.setTransform({ parent: 'c', child: 'd', stampNs: 0n, translation: [0, 0, 0], rotation: ID })).toBe('frame-limit');
    expect(b.statusList()[0].code).toBe('frame-limit');
    expect(b.lookup('a', 'c', 0n).ok).toBe(true);
  });

  test('lookupInto writes nothing on failure and returns the reason', () => {
    const b = robot();
    const out = createTransform([7, 7, 7]);
    expect(b.lookupInto(out, 'map', 'ghost', SEC)).toBe('unknown-frame');
    expect(Array.from(out.translation)).toEqual([7, 7, 7]);
    expect(b.lastFailure().frame).toBe('ghost');
    expect(b.lookupInto(out, 'map', 'laser', SEC)).toBe('ok');
    expectClose(out.translation, [3, 0.5, 0]);
  });
});

describe('loops and re-parenting are rejected; the rest keeps answering', () => {
  test('a transform that would make an ancestor a child of its descendant', () => {
    const seen: TfStatus[] = [];
    const b = robot(new TfBuffer({ onStatus: (s) => seen.push(s) }));
    const r = b.setTransform({ parent: 'laser', child: 'world', stampNs: SEC, translation: [0, 0, 0], rotation: ID });
    expect(r).toBe('loop-rejected');
    expect(b.setTransform({ parent: 'laser', child: 'world', stampNs: 2n * SEC, translation: [0, 0, 0], rotation: ID })).toBe('loop-rejected');
    const [s] = b.statusList();
    expect([s.code, s.child, s.parent, s.count, s.origin]).toEqual(['loop-rejected', 'world', 'laser', 2, 'data']);
    expect(seen).toHaveLength(1);
    expect(b.parentOf('world')).toBeNull();
    expectClose(ok(b.lookup('map', 'laser', 2n * SEC)).translation, [3, 0.5, 0]);
  });

  test('a three-frame cycle and a self-parent are rejected', () => {
    const b = new TfBuffer();
    expect(b.setTransform({ parent: 'a', child: 'b', stampNs: 0n, translation: [1, 0, 0], rotation: ID })).toBe('ok');
    expect(b.setTransform({ parent: 'b', child: 'c', stampNs: 0n, translation: [1, 0, 0], rotation: ID })).toBe('ok');
    expect(b.setTransform({ parent: 'c', child: 'a', stampNs: 0n, translation: [1, 0, 0], rotation: ID })).toBe('loop-rejected');
    expect(b.setTransform({ parent: 'd', child: 'd', stampNs: 0n, translation: [1, 0, 0], rotation: ID })).toBe('loop-rejected');
    expectClose(ok(b.lookup('a', 'c', 0n)).translation, [2, 0, 0]);
    expect(b.statusList().map((s) => s.code)).toEqual(['loop-rejected', 'loop-rejected']);
  });

  test('a child that already has a different parent keeps it; the status names both parents', () => {
    const b = robot();
    const r = b.setTransform({ parent: 'map', child: 'laser', stampNs: SEC, translation: [9, 9, 9], rotation: ID }, { isStatic: true });
    expect(r).toBe('reparent-rejected');
    const [s] = b.statusList();
    expect([s.code, s.child, s.parent, s.existingParent]).toEqual(['reparent-rejected', 'laser', 'map', 'base_link']);
    expect(s.message).toContain('base_link');
    expect(s.message).toContain('map');
    expect(b.parentOf('laser')).toBe('base_link');
    expectClose(ok(b.lookup('map', 'laser', 2n * SEC)).translation, [3, 0.5, 0]);
    // Same parent again is fine.
    expect(b.setTransform({ parent: 'base_link', child: 'laser', stampNs: 0n, translation: [0.5, 0, 0], rotation: ID }, { isStatic: true })).toBe('ok');
  });
});

describe('time window', () => {
  const feed = (b: TfBuffer) => {
    for (let i = 0; i <= 50; i++) {
      b.setTransform({ parent: 'map', child: 'a', stampNs: BigInt(i) * 100_000_000n, translation: [i, 0, 0], rotation: ID });
      if (i <= 10) b.setTransform({ parent: 'map', child: 'quiet', stampNs: BigInt(i) * 100_000_000n, translation: [i, 0, 0], rotation: ID });
      if (i === 5) b.setTransform({ parent: 'map', child: 'once', stampNs: 500_000_000n, translation: [5, 0, 0], rotation: ID });
      if (i === 0 || i === 45) b.setTransform({ parent: 'map', child: 'sparse', stampNs: BigInt(i) * 100_000_000n, translation: [i, 0, 0], rotation: ID });
    }
  };
  const info = (b: TfBuffer, name: string) => b.frames().find((f) => f.name === name)!;

  test('defaults to 10 s', () => {
    expect(new TfBuffer().window).toBe(DEFAULT_TF_WINDOW_NS);
    expect(DEFAULT_TF_WINDOW_NS).toBe(10n * SEC);
    expect(TfBuffer.forFile().window).toBeNull();
    expect(new TfBuffer({ windowNs: Infinity }).window).toBeNull();
    expect(new TfBuffer({ windowNs: 2e9 }).window).toBe(2n * SEC);
  });

  test('a live buffer drops samples older than the window but keeps what lookups inside it need', () => {
    const b = new TfBuffer({ windowNs: SEC });
    feed(b); // newest = 5 s, window start = 4 s
    const a = info(b, 'a');
    expect(a.sampleCount).toBe(11); // 4.0 … 5.0 s
    expect(a.latestStampNs).toBe(5n * SEC);
    const old = b.lookup('map', 'a', 3n * SEC);
    expect(old.ok || old.reason).toBe('no-data-at-time');
    expect(ok(b.lookup('map', 'a', 4n * SEC)).translation[0]).toBe(40);
    // A frame that stopped publishing (last at 1 s) keeps only its latest sample, and stays resolvable.
    expect(info(b, 'quiet').sampleCount).toBe(1);
    expect(ok(b.lookup('map', 'quiet', 5n * SEC)).translation[0]).toBe(10);
    expect(info(b, 'once').sampleCount).toBe(1);
    // The newest sample at/before the window start is kept so a hold inside the window is exact.
    expect(info(b, 'sparse').sampleCount).toBe(2);
    expect(ok(b.lookup('map', 'sparse', 4_200_000_000n)).translation[0]).toBe(0);
    expect(b.stats().dynamicSamples).toBeLessThan(20);
  });

  test('a file buffer (window = Infinity) never evicts', () => {
    for (const b of [TfBuffer.forFile(), new TfBuffer({ windowNs: Infinity })]) {
      feed(b);
      expect(info(b, 'a').sampleCount).toBe(51);
      expect(info(b, 'quiet').sampleCount).toBe(11);
      expect(ok(b.lookup('map', 'a', 300_000_000n)).translation[0]).toBe(3);
    }
  });

  test('shrinking the window evicts at once', () => {
    const b = TfBuffer.forFile();
    feed(b);
    b.setWindow(500_000_000n);
    expect(info(b, 'a').sampleCount).toBe(6);
    expect(b.lookup('map', 'a', 4n * SEC).ok).toBe(false);
  });

  test('a long live stream stays bounded', () => {
    const b = new TfBuffer({ windowNs: SEC });
    for (let i = 0; i < 20_000; i++) {
      b.setTransform({ parent: 'odom', child: 'base', stampNs: BigInt(i) * 10_000_000n, translation: [i, 0, 0], rotation: ID });
    }
    expect(info(b, 'base').sampleCount).toBeLessThanOrEqual(102);
    expect(ok(b.lookup('odom', 'base', 199_990_000_000n)).translation[0]).toBe(19_999);
  });
});

describe('clear', () => {
  test('forgets the data, so time can start again (seeks, a restarted stream)', () => {
    const b = robot(new TfBuffer({ windowNs: SEC }));
    b.setTransform({ parent: 'map', child: 'odom', stampNs: 100n * SEC, translation: [5, 0, 0], rotation: ID });
    expect(b.latestStampNs).toBe(100n * SEC);
    b.clear();
    expect(b.frames()).toEqual([]);
    expect(b.latestStampNs).toBeNull();
    expect(b.lookup('map', 'laser', SEC).ok).toBe(false);
    // Earlier times than before the clear are accepted and answer normally.
    robot(b);
    expectClose(ok(b.lookup('map', 'laser', SEC)).translation, [3, 0.5, 0]);
  });

  test('keepStatic keeps static transforms only', () => {
    const b = robot();
    b.clear({ keepStatic: true });
    expectClose(ok(b.lookup('base_link', 'laser', 0n)).translation, [0.5, 0, 0]);
    expect(b.lookup('map', 'laser', SEC).ok).toBe(false);
    expect(b.parentOf('odom')).toBeNull();
    expect(b.frames().map((f) => f.name).sort()).toEqual(['base_link', 'camera', 'laser', 'map', 'other', 'world']);
  });

  test('statuses survive clear() until clearStatuses()', () => {
    const b = robot();
    b.setTransform({ parent: 'laser', child: 'map', stampNs: 0n, translation: [0, 0, 0], rotation: ID });
    b.clear();
    expect(b.statusList()).toHaveLength(1);
    b.clearStatuses();
    expect(b.statusList()).toHaveLength(0);
  });
});

describe('frames()', () => {
  test('lists every frame with its parent, kind and latest stamp, sorted by name', () => {
    const b = robot();
    b.setTransform({ parent: 'map', child: 'odom', stampNs: 3n * SEC, translation: [1, 0, 0], rotation: ID });
    const byName = Object.fromEntries(b.frames().map((f) => [f.name, f]));
    expect(b.frames().map((f) => f.name)).toEqual(['base_link', 'camera', 'laser', 'map', 'odom', 'other', 'world']);
    expect(byName.world).toMatchObject({ parent: null, isStatic: false, isBridged: false, latestStampNs: null, sampleCount: 0 });
    expect(byName.map).toMatchObject({ parent: 'world', isStatic: true, latestStampNs: null });
    expect(byName.odom).toMatchObject({ parent: 'map', isStatic: false, latestStampNs: 3n * SEC, sampleCount: 2 });
    expect(byName.laser).toMatchObject({ parent: 'base_link', isStatic: true, isBridged: false });
    expect(b.hasFrame('odom')).toBe(true);
    expect(b.hasFrame('/odom')).toBe(true);
    expect(b.hasFrame('nope')).toBe(false);
    const st = b.stats();
    expect([st.frames, st.dynamicSamples, st.staticTransforms, st.activeBridges]).toEqual([7, 3, 4, 0]);
    expect(st.approxBytes).toBeGreaterThan(0);
  });
});
