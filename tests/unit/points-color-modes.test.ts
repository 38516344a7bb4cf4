import { describe, expect, test } from 'vitest';
import * as d from 'typegpu/data';
import type { LaserScan } from '../../src/core/messages/laser-scan';
import {
  axisValueGpu, axisValueRow, axisValues, chooseDefaultColor, colorFieldFor, colormapScale, DEFAULT_POINT_SETTINGS,
} from '../../src/layers/points/color-modes';
import { buildCloud, XYZ32, type FieldSpec } from '../support/point-clouds';

const cloudWith = (extra: FieldSpec[]) => buildCloud({ fields: [...XYZ32, ...extra], pointStride: 24, points: [] });

describe('defaults', () => {
  test('height by fixed-frame z, turbo, auto range, 2 px round points', () => {
    expect(chooseDefaultColor(cloudWith([]))).toEqual({
      mode: 'axis', axis: 'z', colormap: 'turbo', range: 'auto', solid: [1, 1, 1, 1], pointSize: 2, sizeUnit: 'px', shape: 'round',
    });
  });
  test('intensity when present; the points\' own colour before that', () => {
    const i = chooseDefaultColor(cloudWith([{ name: 'intensity', type: 'float32', offset: 12 }]));
    expect(i).toMatchObject({ mode: 'field', field: 'intensity', colormap: 'turbo' });
    const rgb = chooseDefaultColor(cloudWith([{ name: 'intensity', type: 'float32', offset: 12 }, { name: 'rgb', type: 'float32', offset: 16 }]));
    expect(rgb.mode).toBe('rgb');
    const ch = chooseDefaultColor(cloudWith(['red', 'green', 'blue'].map((name, k) => ({ name, type: 'uint8' as const, offset: 12 + k }))));
    expect(ch.mode).toBe('rgb');
    // A packed field that cannot be read is no reason to pick rgb.
    expect(chooseDefaultColor(cloudWith([{ name: 'rgb', type: 'uint8', offset: 12 }])).mode).toBe('axis');
  });
  test('laser scans: intensity when there is one per range', () => {
    const scan = (n: number): LaserScan => ({
      kind: 'laser-scan', stamp: 0n, frameId: 'l', pose: { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
      startAngle: 0, endAngle: 1, ranges: new Float32Array(3), intensities: new Float32Array(n), rangeMin: 0, rangeMax: 1,
    });
    expect(chooseDefaultColor(scan(3))).toMatchObject({ mode: 'field', field: 'intensity' });
    expect(chooseDefaultColor(scan(0))).toMatchObject({ mode: 'axis', axis: 'z' });
  });
  test('defaults are not shared mutable state', () => {
    const a = chooseDefaultColor(cloudWith([]));
    a.solid[0] = 0;
    expect(DEFAULT_POINT_SETTINGS.solid[0]).toBe(1);
    expect(Object.isFrozen(DEFAULT_POINT_SETTINGS)).toBe(true);
  });
  test('the colour field each mode asks the decoder for', () => {
    expect(colorFieldFor({ ...DEFAULT_POINT_SETTINGS, mode: 'field', field: 'range' })).toBe('range');
    expect(colorFieldFor({ ...DEFAULT_POINT_SETTINGS, mode: 'rgb' })).toBe('rgb');
    expect(colorFieldFor({ ...DEFAULT_POINT_SETTINGS, mode: 'axis' })).toBeUndefined();
    expect(colorFieldFor({ ...DEFAULT_POINT_SETTINGS, mode: 'solid' })).toBeUndefined();
  });
});

describe('colour by axis, in the fixed frame', () => {
  // fixed_from_points: 90° about x (y → z, z → -y), then up 5 m. Column-major, written by hand.
  const m = [1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 5, 1];
  test('the row of fixed_from_points gives the fixed-frame coordinate', () => {
    expect(axisValueRow(m, 'z')).toEqual([0, 1, 0, 5]);
    expect(axisValueRow(m, 'y')).toEqual([0, 0, -1, 0]);
    expect(axisValueRow(m, 'x')).toEqual([1, 0, 0, 0]);
    const pts = Float32Array.from([0, 1, 0, 0, 0, 1, 2, 0, 0]);
    expect(Array.from(axisValues(pts, axisValueRow(m, 'z')))).toEqual([6, 5, 5]);
    expect(Array.from(axisValues(pts, axisValueRow(m, 'y')))).toEqual([0, -1, 0]);
  });
  test('the shader computes the same', () => {
    const row = axisValueRow(m, 'z');
    expect(axisValueGpu(d.vec4f(...row), d.vec3f(0.5, 2, -1))).toBeCloseTo(7, 6);
  });
});

describe('colormap scale', () => {
  test('auto uses the bounds; a fixed range wins; degenerate ranges give scale 0', () => {
    expect(colormapScale('auto', { min: 2, max: 6 })).toEqual({ offset: 2, scale: 0.25 });
    expect(colormapScale([-1, 1], { min: 2, max: 6 })).toEqual({ offset: -1, scale: 0.5 });
    expect(colormapScale([3, 3], undefined)).toEqual({ offset: 3, scale: 0 });
    expect(colormapScale('auto', undefined)).toEqual({ offset: 0, scale: 0 });
    expect(colormapScale([5, 1], undefined).scale).toBe(0);
  });
});
