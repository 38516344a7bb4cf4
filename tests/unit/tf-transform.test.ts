import { describe, expect, test } from 'vitest';
import { Matrix4, Quaternion, Vector3 } from '@math.gl/core';
import {
  applyTransform, composeTransforms, copyTransform, createTransform, interpolateTransforms, invertTransform,
  quatConjugate, quatFromAxisAngle, quatMultiply, quatNormalize, quatRotateVec3, quatSlerp, setIdentityTransform,
  transformToMat4, type Transform,
} from '../../src/core/tf/transform';
import * as m4 from '../../src/core/mat4';

const S = Math.SQRT1_2;
const RZ90 = [0, 0, S, S];
const RZ180 = [0, 0, 1, 0];
const RZM90 = [0, 0, -S, S];

function rng(seed: number) {
  let s = seed >>> 0;
  return () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
}

function randomTransform(r: () => number): Transform {
  const q = new Quaternion(r(), r(), r(), r()).normalize();
  return createTransform([r() * 100, r() * 100, r() * 100], q);
}

/** The same rigid transform built by math.gl: T(t) · R(q). */
function refMatrix(a: Transform): Matrix4 {
  return new Matrix4().translate(Array.from(a.translation)).multiplyRight(new Matrix4().fromQuaternion(Array.from(a.rotation)));
}

function expectClose(a: ArrayLike<number>, b: ArrayLike<number>, tol = 1e-12) {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) expect(Math.abs(a[i] - b[i]), `index ${i}: ${a[i]} vs ${b[i]}`).toBeLessThanOrEqual(tol);
}

/** q and -q are the same rotation. */
function expectSameRotation(q: ArrayLike<number>, ref: ArrayLike<number>, tol = 1e-12) {
  const dot = q[0] * ref[0] + q[1] * ref[1] + q[2] * ref[2] + q[3] * ref[3];
  const s = dot < 0 ? -1 : 1;
  expectClose([q[0] * s, q[1] * s, q[2] * s, q[3] * s], ref, tol);
}

describe('hand-computed rigid transforms', () => {
  test('a 90° turn about z with a translation maps points as drawn on paper', () => {
    const aFromB = createTransform([1, 0, 0], RZ90);
    // B's x axis points along A's y; B's origin sits at A (1, 0, 0).
    expectClose(applyTransform([0, 0, 0], aFromB, [1, 0, 0]), [1, 1, 0]);
    expectClose(applyTransform([0, 0, 0], aFromB, [0, 1, 0]), [0, 0, 0]);
    expectClose(applyTransform([0, 0, 0], aFromB, [0, 0, 3]), [1, 0, 3]);
  });

  test('composing two such turns: 180° about z and a translation rotated by the first', () => {
    const aFromB = createTransform([1, 0, 0], RZ90);
    const bFromC = createTransform([0, 2, 0], RZ90);
    const aFromC = composeTransforms(createTransform(), aFromB, bFromC);
    // t = tA + Rz90·(0, 2, 0) = (1, 0, 0) + (-2, 0, 0)
    expectClose(aFromC.translation, [-1, 0, 0]);
    expectSameRotation(aFromC.rotation, RZ180);
    // The order matters: b∘a gives a different translation.
    const other = composeTransforms(createTransform(), bFromC, aFromB);
    expectClose(other.translation, [0, 3, 0]);
  });

  test('the inverse of (t = (1,0,0), Rz90) is (t = (0,1,0), Rz-90)', () => {
    const inv = invertTransform(createTransform(), createTransform([1, 0, 0], RZ90));
    expectClose(inv.translation, [0, 1, 0]);
    expectSameRotation(inv.rotation, RZM90);
    expectClose(applyTransform([0, 0, 0], inv, [1, 1, 0]), [1, 0, 0]);
  });

  test('transformToMat4 puts the images of the axes in the columns and t in column 3', () => {
    const m = transformToMat4(new Float64Array(16), createTransform([1, 2, 3], RZ90));
    expectClose(m, [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1], 1e-15);
  });

  test('interpolating identity → (t = (2,0,0), Rz90) halfway gives (1,0,0) and Rz45', () => {
    const a = createTransform();
    const b = createTransform([2, 0, 0], RZ90);
    const mid = interpolateTransforms(createTransform(), a, b, 0.5);
    expectClose(mid.translation, [1, 0, 0]);
    expectSameRotation(mid.rotation, [0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)]);
    expectClose(interpolateTransforms(createTransform(), a, b, 0).translation, [0, 0, 0]);
    expectSameRotation(interpolateTransforms(createTransform(), a, b, 1).rotation, RZ90);
  });

  test('quatFromAxisAngle accepts an unnormalised axis', () => {
    expectClose(quatFromAxisAngle([0, 0, 0, 0], [0, 0, 5], Math.PI / 2), RZ90, 1e-15);
  });
});

describe('against math.gl', () => {
  const r = rng(7);
  const cases = Array.from({ length: 25 }, () => [randomTransform(r), randomTransform(r)] as const);

  test('compose = Matrix4 product', () => {
    for (const [a, b] of cases) {
      const ab = composeTransforms(createTransform(), a, b);
      const ref = refMatrix(a).multiplyRight(refMatrix(b));
      expectClose(transformToMat4(new Float64Array(16), ab), ref, 1e-11);
    }
  });

  test('invert = Matrix4 inverse, and a ∘ a⁻¹ = identity', () => {
    for (const [a] of cases) {
      const inv = invertTransform(createTransform(), a);
      expectClose(transformToMat4(new Float64Array(16), inv), refMatrix(a).invert(), 1e-11);
      const id = composeTransforms(createTransform(), a, inv);
      expectClose(id.translation, [0, 0, 0], 1e-12);
      expectSameRotation(id.rotation, [0, 0, 0, 1], 1e-14);
    }
  });

  test('transformToMat4 = Matrix4.fromQuaternion + translation, and applies like applyTransform', () => {
    for (const [a] of cases) {
      const m = transformToMat4(new Float64Array(16), a);
      expectClose(m, refMatrix(a), 1e-13);
      const p = [3, -4, 5];
      expectClose(m4.transformPoint([0, 0, 0], m, p), applyTransform([0, 0, 0], a, p), 1e-12);
    }
  });

  test('quatMultiply / quatRotateVec3 / quatConjugate = Quaternion / Vector3', () => {
    for (const [a, b] of cases) {
      expectClose(quatMultiply([0, 0, 0, 0], a.rotation, b.rotation), new Quaternion(Array.from(a.rotation)).multiplyRight(Array.from(b.rotation)), 1e-15);
      expectClose(quatRotateVec3([0, 0, 0], a.rotation, [1, 2, 3]), new Vector3(1, 2, 3).transformByQuaternion(Array.from(a.rotation)), 1e-13);
      expectClose(quatConjugate([0, 0, 0, 0], a.rotation), new Quaternion(Array.from(a.rotation)).conjugate(), 0);
    }
  });

  test('quatSlerp = Quaternion.slerp (shortest arc) over t in [0, 1]', () => {
    for (const [a, b] of cases) {
      for (const t of [0, 0.1, 0.5, 0.77, 1]) {
        const ref = new Quaternion().slerp(Array.from(a.rotation), Array.from(b.rotation), t);
        expectSameRotation(quatSlerp([0, 0, 0, 0], a.rotation, b.rotation, t), ref, 1e-12);
      }
    }
  });
});

describe('edge cases', () => {
  test('slerp takes the short way when the quaternions have opposite signs', () => {
    const minusRz90 = RZ90.map((v) => -v); // the same rotation as RZ90
    const mid = quatSlerp([0, 0, 0, 0], [0, 0, 0, 1], minusRz90, 0.5);
    expectSameRotation(mid, [0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)]);
  });

  test('slerp of nearly equal quaternions stays unit length and finite', () => {
    const a = [0, 0, 0, 1];
    const b = quatFromAxisAngle([0, 0, 0, 0], [1, 0, 0], 1e-12);
    const q = quatSlerp([0, 0, 0, 0], a, b, 0.5);
    expect(Math.hypot(q[0], q[1], q[2], q[3])).toBeCloseTo(1, 15);
    expect(q.every(Number.isFinite)).toBe(true);
  });

  test('quatNormalize rejects zero and non-finite quaternions without touching out', () => {
    const out = [9, 9, 9, 9];
    expect(quatNormalize(out, [0, 0, 0, 0])).toBe(false);
    expect(quatNormalize(out, [NaN, 0, 0, 1])).toBe(false);
    expect(quatNormalize(out, [Infinity, 0, 0, 1])).toBe(false);
    expect(out).toEqual([9, 9, 9, 9]);
    expect(quatNormalize(out, [0, 0, 2, 2])).toBe(true);
    expectClose(out, RZ90, 1e-15);
  });

  test('compose, invert and interpolate may write into their own inputs', () => {
    const r = rng(3);
    for (let k = 0; k < 10; k++) {
      const a = randomTransform(r), b = randomTransform(r);
      const ref = composeTransforms(createTransform(), a, b);
      const a2 = copyTransform(createTransform(), a);
      composeTransforms(a2, a2, b);
      expectClose(a2.translation, ref.translation); expectClose(a2.rotation, ref.rotation);
      const b2 = copyTransform(createTransform(), b);
      composeTransforms(b2, a, b2);
      expectClose(b2.translation, ref.translation); expectClose(b2.rotation, ref.rotation);

      const inv = invertTransform(createTransform(), a);
      const a3 = copyTransform(createTransform(), a);
      invertTransform(a3, a3);
      expectClose(a3.translation, inv.translation); expectClose(a3.rotation, inv.rotation);

      const mid = interpolateTransforms(createTransform(), a, b, 0.3);
      const a4 = copyTransform(createTransform(), a);
      interpolateTransforms(a4, a4, b, 0.3);
      expectClose(a4.translation, mid.translation); expectClose(a4.rotation, mid.rotation);
    }
  });

  test('applyTransform may write into its input point', () => {
    const p = [1, 0, 0];
    applyTransform(p, createTransform([1, 0, 0], RZ90), p);
    expectClose(p, [1, 1, 0]);
  });

  test('createTransform copies its inputs; setIdentityTransform resets', () => {
    const t = [1, 2, 3];
    const a = createTransform(t, RZ90);
    t[0] = 99;
    expect(a.translation[0]).toBe(1);
    setIdentityTransform(a);
    expect(Array.from(a.translation)).toEqual([0, 0, 0]);
    expect(Array.from(a.rotation)).toEqual([0, 0, 0, 1]);
  });
});
