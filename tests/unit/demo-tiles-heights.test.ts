import { describe, expect, it } from 'vitest';
import { buildingVertical, parseLength, parseLevels } from '../../src/cli/demo-tiles/heights.js';

describe('parseLength', () => {
  it('reads plain numbers and metre units', () => {
    expect(parseLength('12')).toBe(12);
    expect(parseLength('12.13 m')).toBeCloseTo(12.13, 9);
    expect(parseLength('48.5m')).toBeCloseTo(48.5, 9);
    expect(parseLength(' 7 metres ')).toBe(7);
    expect(parseLength('12,5')).toBeCloseTo(12.5, 9);
    expect(parseLength('.5')).toBeCloseTo(0.5, 9);
  });
  it('converts feet and feet-inches', () => {
    expect(parseLength('10 ft')).toBeCloseTo(3.048, 9);
    expect(parseLength("40'")).toBeCloseTo(12.192, 9);
    expect(parseLength(`12'6"`)).toBeCloseTo(12 * 0.3048 + 6 * 0.0254, 9);
  });
  it('rejects what is not a single length', () => {
    for (const s of ['', 'tall', '10-12', '-3', '5 storeys', '1e3', undefined]) expect(parseLength(s)).toBeUndefined();
  });
});

describe('parseLevels', () => {
  it('accepts whole and fractional storey counts only', () => {
    expect(parseLevels('5')).toBe(5);
    expect(parseLevels('2.5')).toBe(2.5);
    expect(parseLevels('5;6')).toBeUndefined();
    expect(parseLevels('five')).toBeUndefined();
  });
});

describe('buildingVertical', () => {
  it('prefers the height tag over levels', () => {
    const v = buildingVertical({ building: 'yes', height: '70', 'building:levels': '13' });
    expect(v).toMatchObject({ height: 70, minHeight: 0, source: 'height' });
    expect(v.floorHeight).toBeCloseTo(70 / 13, 9);
  });
  it('uses levels x 3 m plus roof levels', () => {
    expect(buildingVertical({ building: 'yes', 'building:levels': '6' })).toMatchObject({ height: 18, source: 'levels', floorHeight: 3 });
    expect(buildingVertical({ building: 'yes', 'building:levels': '6', 'roof:levels': '1' }).height).toBe(21);
  });
  it('respects min_height and building:min_level', () => {
    expect(buildingVertical({ 'building:part': 'yes', 'building:levels': '11', 'building:min_level': '7' })).toMatchObject({ minHeight: 21, height: 33 });
    expect(buildingVertical({ 'building:part': 'yes', height: '41', min_height: '37' })).toMatchObject({ minHeight: 37, height: 41 });
    // min_height wins over min_level when both are given.
    expect(buildingVertical({ height: '18', min_height: '10', 'building:min_level': '3' }).minHeight).toBe(10);
  });
  it('falls back by building type when nothing is tagged', () => {
    expect(buildingVertical({ building: 'yes' })).toMatchObject({ height: 15, source: 'default' });
    expect(buildingVertical({ building: 'kiosk' }).height).toBe(3);
    expect(buildingVertical({ building: 'church' }).height).toBe(20);
  });
  it('makes a bare roof a slab, not a box', () => {
    const v = buildingVertical({ building: 'roof', height: '4' });
    expect(v.minHeight).toBe(3);
    expect(v.height).toBe(4);
  });
  it('never returns an inverted or empty extent', () => {
    const v = buildingVertical({ building: 'yes', height: '5', min_height: '9' });
    expect(v.minHeight).toBeLessThan(v.height);
  });
  it('inherits height tags from the outline only when the part has none', () => {
    const outline = { building: 'yes', 'building:levels': '7' };
    expect(buildingVertical({ 'building:part': 'yes' }, outline).height).toBe(21);
    expect(buildingVertical({ 'building:part': 'yes', 'building:levels': '2' }, outline).height).toBe(6);
  });
});
