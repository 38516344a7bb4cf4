import { describe, expect, test } from 'vitest';
import { groundFromDepths, planProbe } from '../../src/engine/probe/height-probe';
import { geodeticToEcef } from '../../src/core/wgs84';
import { transformVec4 } from '../../src/core/mat4';

describe('height probe maths', () => {
  const eye = geodeticToEcef(60.17, 24.94, 120);

  test('a point straight below the eye at a known height maps to the depth that reads back as that height', () => {
    const plan = planProbe(eye);
    const ground = geodeticToEcef(60.17, 24.94, 37.5);
    const clip = transformVec4([0, 0, 0, 0], plan.camera.viewProj, ground[0], ground[1], ground[2], 1);
    const depth = clip[2] / clip[3];
    expect(Math.abs(clip[0] / clip[3])).toBeLessThan(1e-6); // in the middle of the column
    expect(depth).toBeGreaterThan(0);
    expect(depth).toBeLessThan(1);
    expect(groundFromDepths([0, depth, 0], plan)).toBeCloseTo(37.5, 2);
  });

  test('the highest surface wins; an empty probe says nothing', () => {
    const plan = { top: 320, near: 0, far: 12_200 };
    // depth 1 is the top plane itself; higher depth = higher surface.
    expect(groundFromDepths([0.99, 0.995, 0.98], plan)).toBeCloseTo(320 - (12_200 - 0.995 * 12_200), 6);
    expect(groundFromDepths([0, 0, 0], plan)).toBeNull();
  });

  test('the top plane stands above the eye, the column reaches far below sea level', () => {
    const plan = planProbe(eye);
    expect(plan.top).toBeGreaterThan(120);
    expect(plan.top - plan.far).toBeLessThan(-10_000);
  });
});
