import { describe, expect, test } from 'vitest';
import { TfBuffer, type TfLookupResult } from '../../src/core/tf/buffer';
import type { FixedJointBridge } from '../../src/core/tf/bridges';
import type { Transform } from '../../src/core/tf/transform';

const S = Math.SQRT1_2;
const ID = [0, 0, 0, 1];
const RZ90 = [0, 0, S, S];
const SEC = 1_000_000_000n;

function ok(r: TfLookupResult): Transform {
  if (!r.ok) throw new Error(`lookup failed: ${r.reason}: ${r.message}`);
  return r.transform;
}

function expectClose(a: ArrayLike<number>, b: ArrayLike<number>, tol = 1e-12) {
  for (let i = 0; i < b.length; i++) expect(Math.abs(a[i] - b[i]), `index ${i}: ${a[i]} vs ${b[i]}`).toBeLessThanOrEqual(tol);
}

/**
 * The arm publishes base_link → flange and, under the gripper, gripper_base → knuckle;
 * the mount flange → gripper_base exists only in the robot description.
 */
function arm(): TfBuffer {
  const b = new TfBuffer();
  b.setTransform({ parent: 'base_link', child: 'flange', stampNs: SEC, translation: [0, 0, 1], rotation: RZ90 });
  b.setTransform({ parent: 'gripper_base', child: 'knuckle', stampNs: SEC, translation: [0.1, 0, 0], rotation: ID });
  return b;
}

const mount: FixedJointBridge = { parent: 'flange', child: 'gripper_base', translation: [0, 0, 0.2], rotation: ID };

const info = (b: TfBuffer, name: string) => b.frames().find((f) => f.name === name);

describe('fixed-joint bridges', () => {
  test('connect frames the data never publishes (and what the data hangs under them)', () => {
    const b = arm();
    expect(b.lookup('base_link', 'knuckle', SEC).ok).toBe(false);
    const states = b.addFixedJointBridges([mount], 'urdf:arm');
    expect(states).toEqual([{ sourceId: 'urdf:arm', parent: 'flange', child: 'gripper_base', state: 'active' }]);
    // knuckle (0.1,0,0) → gripper_base → flange +(0,0,0.2) → base_link: Rz90·(0.1,0,0.2) + (0,0,1) = (0, 0.1, 1.2)
    const t = ok(b.lookup('base_link', 'knuckle', 2n * SEC));
    expectClose(t.translation, [0, 0.1, 1.2]);
    expect(info(b, 'gripper_base')).toMatchObject({ parent: 'flange', isStatic: true, isBridged: true });
    expect(info(b, 'knuckle')).toMatchObject({ parent: 'gripper_base', isBridged: false });
    expect(b.stats().activeBridges).toBe(1);
    expect(b.statusList()).toEqual([]);
  });

  test('bridged edges are time-independent', () => {
    const b = new TfBuffer();
    b.addFixedJointBridges([mount], 'urdf');
    expectClose(ok(b.lookup('flange', 'gripper_base', -5n * SEC)).translation, [0, 0, 0.2]);
    expectClose(ok(b.lookup('gripper_base', 'flange', 'latest')).translation, [0, 0, -0.2]);
  });

  test('never override a transform the data already publishes', () => {
    const b = arm();
    b.setTransform({ parent: 'flange', child: 'gripper_base', stampNs: SEC, translation: [0, 0, 0.05], rotation: ID });
    const [st] = b.addFixedJointBridges([mount], 'urdf');
    expect(st.state).toBe('shadowed');
    expectClose(ok(b.lookup('flange', 'gripper_base', SEC)).translation, [0, 0, 0.05]);
    expect(info(b, 'gripper_base')?.isBridged).toBe(false);
    // The data's own timing rules still apply: no fallback to the bridge before its first sample.
    expect(b.lookup('flange', 'gripper_base', 0n).ok).toBe(false);
  });

  test('a published transform that arrives after the bridge wins', () => {
    const b = arm();
    b.addFixedJointBridges([mount], 'urdf');
    expectClose(ok(b.lookup('flange', 'gripper_base', SEC)).translation, [0, 0, 0.2]);
    expect(b.setTransform({ parent: 'flange', child: 'gripper_base', stampNs: SEC, translation: [0, 0, 0.05], rotation: ID }, { isStatic: true })).toBe('ok');
    expectClose(ok(b.lookup('flange', 'gripper_base', SEC)).translation, [0, 0, 0.05]);
    expect(b.bridges()[0].state).toBe('shadowed');
    expect(info(b, 'gripper_base')).toMatchObject({ isBridged: false, isStatic: true });
  });

  test('...even when the data names a different parent for the bridged child (no re-parent conflict)', () => {
    const b = arm();
    b.addFixedJointBridges([mount], 'urdf');
    expect(b.setTransform({ parent: 'base_link', child: 'gripper_base', stampNs: SEC, translation: [5, 0, 0], rotation: ID })).toBe('ok');
    expect(b.parentOf('gripper_base')).toBe('base_link');
    expectClose(ok(b.lookup('base_link', 'knuckle', SEC)).translation, [5.1, 0, 0]);
    expect(b.statusList()).toEqual([]);
  });

  test('data that closes a loop through a bridge is kept and the bridge yields', () => {
    const b = new TfBuffer();
    b.addFixedJointBridges([{ parent: 'a', child: 'b', translation: [1, 0, 0], rotation: ID }], 'urdf');
    expect(b.setTransform({ parent: 'b', child: 'a', stampNs: 0n, translation: [2, 0, 0], rotation: ID })).toBe('ok');
    expect(b.bridges()[0].state).toBe('loop');
    expectClose(ok(b.lookup('b', 'a', 0n)).translation, [2, 0, 0]);
    expect(b.statusList().map((s) => [s.code, s.origin, s.sourceId])).toEqual([['loop-rejected', 'bridge', 'urdf']]);
  });

  test('a bridge that would close a loop in the data is rejected with a status', () => {
    const b = arm();
    const [st] = b.addFixedJointBridges([{ parent: 'flange', child: 'base_link', translation: [0, 0, 0], rotation: ID }], 'urdf');
    expect(st.state).toBe('loop');
    expect(b.parentOf('base_link')).toBeNull();
    expect(b.statusList()[0]).toMatchObject({ code: 'loop-rejected', origin: 'bridge', child: 'base_link', parent: 'flange' });
    expect(ok(b.lookup('base_link', 'flange', SEC)).translation[2]).toBe(1);
  });

  test('two descriptions giving one child different parents: the first wins, the second is reported', () => {
    const b = arm();
    b.addFixedJointBridges([mount], 'urdf:1');
    const [st] = b.addFixedJointBridges([{ ...mount, parent: 'base_link' }], 'urdf:2');
    expect(st.state).toBe('conflict');
    expect(b.parentOf('gripper_base')).toBe('flange');
    expect(b.statusList()[0]).toMatchObject({ code: 'reparent-rejected', origin: 'bridge', existingParent: 'flange', parent: 'base_link', sourceId: 'urdf:2' });
    // The same edge twice is a harmless duplicate.
    expect(b.addFixedJointBridges([mount], 'urdf:3')[0].state).toBe('duplicate');
  });

  test('re-registering a source replaces it (idempotent); removing it disconnects its frames', () => {
    const b = arm();
    b.addFixedJointBridges([mount], 'urdf');
    b.addFixedJointBridges([mount], 'urdf');
    expect(b.bridges()).toHaveLength(1);
    b.addFixedJointBridges([{ ...mount, translation: [0, 0, 0.3] }], 'urdf');
    expectClose(ok(b.lookup('flange', 'gripper_base', SEC)).translation, [0, 0, 0.3]);
    expect(b.removeFixedJointBridges('urdf')).toBe(true);
    expect(b.removeFixedJointBridges('urdf')).toBe(false);
    expect(b.bridges()).toEqual([]);
    expect(b.lookup('base_link', 'knuckle', SEC).ok).toBe(false);
    // A frame only the bridge named is unknown again.
    const b2 = new TfBuffer();
    b2.addFixedJointBridges([mount], 'urdf');
    expect(b2.hasFrame('gripper_base')).toBe(true);
    b2.removeFixedJointBridges('urdf');
    expect(b2.hasFrame('gripper_base')).toBe(false);
    expect(b2.frames()).toEqual([]);
  });

  test('bridges survive clear() and reconnect the re-fed data at once', () => {
    const b = arm();
    b.addFixedJointBridges([mount], 'urdf');
    b.clear();
    expect(b.frames().map((f) => f.name)).toEqual(['flange', 'gripper_base']);
    expect(b.lookup('base_link', 'knuckle', SEC).ok).toBe(false);
    b.setTransform({ parent: 'base_link', child: 'flange', stampNs: SEC, translation: [0, 0, 1], rotation: RZ90 });
    b.setTransform({ parent: 'gripper_base', child: 'knuckle', stampNs: SEC, translation: [0.1, 0, 0], rotation: ID });
    expectClose(ok(b.lookup('base_link', 'knuckle', SEC)).translation, [0, 0.1, 1.2]);
  });

  test('a bridge the data shadowed comes back into use after clear() if the data no longer publishes it', () => {
    const b = arm();
    b.setTransform({ parent: 'flange', child: 'gripper_base', stampNs: SEC, translation: [0, 0, 0.05], rotation: ID });
    b.addFixedJointBridges([mount], 'urdf');
    b.clear();
    expect(b.bridges()[0].state).toBe('active');
    expectClose(ok(b.lookup('flange', 'gripper_base', SEC)).translation, [0, 0, 0.2]);
  });

  test('invalid bridges are listed and reported, valid ones beside them still work', () => {
    const b = arm();
    const states = b.addFixedJointBridges([
      { parent: 'flange', child: 'bad', translation: [0, 0, 0], rotation: [0, 0, 0, 0] },
      { parent: '', child: 'bad2', translation: [0, 0, 0], rotation: ID },
      mount,
    ], 'urdf');
    expect(states.map((s) => s.state)).toEqual(['invalid', 'invalid', 'active']);
    expect(b.statusList().filter((s) => s.code === 'invalid-transform' && s.origin === 'bridge')).toHaveLength(2);
    expect(b.hasFrame('bad')).toBe(false);
    expect(b.lookup('base_link', 'knuckle', SEC).ok).toBe(true);
  });

  test('bridge frame names are normalised like data frame names', () => {
    const b = arm();
    b.addFixedJointBridges([{ ...mount, parent: '/flange', child: '/gripper_base' }], 'urdf');
    expect(b.lookup('base_link', 'knuckle', SEC).ok).toBe(true);
  });
});
