import { describe, expect, test } from 'vitest';
import { analyzeCloudLayout } from '../../src/layers/points/cloud-layout';
import { buildCloud, XYZ32, type CloudSpec, type FieldSpec } from '../support/point-clouds';

const pts = [{ x: 1, y: 2, z: 3, intensity: 4 }, { x: 5, y: 6, z: 7, intensity: 8 }];
const cloud = (extra: FieldSpec[], stride: number, more: Partial<CloudSpec> = {}) =>
  buildCloud({ fields: [...XYZ32, ...extra], pointStride: stride, points: pts, ...more });
const reason = (c: ReturnType<typeof cloud>, colorField?: string) => {
  const l = analyzeCloudLayout(c, { colorField });
  return l.path === 'cpu' ? l.reason : 'fast';
};

describe('fast path accepted', () => {
  test('xyz float32 + float32 intensity, stride 16', () => {
    const c = cloud([{ name: 'intensity', type: 'float32', offset: 12 }], 16, { isDense: false });
    expect(analyzeCloudLayout(c, { colorField: 'intensity' })).toEqual({
      path: 'fast', strideWords: 4, xWord: 0, yWord: 1, zWord: 2, count: 2,
      color: { kind: 'scalar', word: 3, type: 'float32', byteInWord: 0 },
      dropNonFiniteScalar: true,
    });
  });
  test('xyz out of order with a gap, no colour requested; dense clouds keep NaN scalars', () => {
    const c = buildCloud({
      fields: [{ name: 'z', type: 'float32', offset: 0 }, { name: 'x', type: 'float32', offset: 8 }, { name: 'y', type: 'float32', offset: 20 }],
      pointStride: 32, points: pts,
    });
    expect(analyzeCloudLayout(c)).toEqual({ path: 'fast', strideWords: 8, xWord: 2, yWord: 5, zWord: 0, count: 2, dropNonFiniteScalar: false });
  });
  test('sub-word scalars: their word and the byte inside it', () => {
    const l = (type: FieldSpec['type'], offset: number, stride = 16) => {
      const r = analyzeCloudLayout(cloud([{ name: 'intensity', type, offset }], stride), { colorField: 'intensity' });
      return r.path === 'fast' ? r.color : r.reason;
    };
    expect(l('int16', 14)).toEqual({ kind: 'scalar', word: 3, type: 'int16', byteInWord: 2 });
    expect(l('uint16', 12)).toEqual({ kind: 'scalar', word: 3, type: 'uint16', byteInWord: 0 });
    expect(l('uint8', 13)).toEqual({ kind: 'scalar', word: 3, type: 'uint8', byteInWord: 1 });
    expect(l('int8', 15)).toEqual({ kind: 'scalar', word: 3, type: 'int8', byteInWord: 3 });
    expect(l('uint32', 12)).toEqual({ kind: 'scalar', word: 3, type: 'uint32', byteInWord: 0 });
    expect(l('int16', 13)).toMatch(/not 2-byte aligned/);
    expect(l('int32', 13, 20)).toMatch(/not 4-byte aligned/);
  });
  test('height 1 with any row stride, or rows exactly stride·width apart', () => {
    expect(reason(cloud([], 12, { rowStride: 100 }))).toBe('fast');
    expect(reason(cloud([], 12, { width: 1, height: 2, rowStride: 12 }))).toBe('fast');
  });
  test('packed rgb (float32) and rgba (uint32) in an aligned word', () => {
    const rgb = analyzeCloudLayout(cloud([{ name: 'rgb', type: 'float32', offset: 16 }], 20), { colorField: 'rgb' });
    expect(rgb).toMatchObject({ path: 'fast', color: { kind: 'rgb', word: 4 } });
    // Asking for 'rgb' finds an 'rgba' field too; the field's own name says whether alpha counts.
    const rgba = analyzeCloudLayout(cloud([{ name: 'rgba', type: 'uint32', offset: 12 }], 16), { colorField: 'rgb' });
    expect(rgba).toMatchObject({ path: 'fast', color: { kind: 'rgba', word: 3 } });
  });
  test('uint8 red/green/blue/alpha inside one word are the fast path', () => {
    const ch: FieldSpec[] = [
      { name: 'blue', type: 'uint8', offset: 12 }, { name: 'green', type: 'uint8', offset: 13 },
      { name: 'red', type: 'uint8', offset: 14 }, { name: 'alpha', type: 'uint8', offset: 15 },
    ];
    expect(analyzeCloudLayout(cloud(ch, 16), { colorField: 'rgba' })).toMatchObject({
      path: 'fast', color: { kind: 'channels', word: 3, r: 2, g: 1, b: 0, a: 3 },
    });
  });
  test('a requested field the cloud lacks leaves the cloud fast and uncoloured', () => {
    const l = analyzeCloudLayout(cloud([], 12), { colorField: 'intensity' });
    expect(l.path).toBe('fast');
    expect(l).not.toHaveProperty('color');
  });
});

describe('CPU path, with the reason', () => {
  test('big-endian', () => {
    expect(reason(cloud([], 12, { bigEndian: true }))).toBe('big-endian');
  });
  test('float64 or multi-element xyz', () => {
    const f64 = buildCloud({
      fields: [{ name: 'x', type: 'float64', offset: 0 }, { name: 'y', type: 'float64', offset: 8 }, { name: 'z', type: 'float64', offset: 16 }],
      pointStride: 24, points: pts,
    });
    expect(reason(f64)).toBe('x is float64');
    expect(reason(buildCloud({ fields: [...XYZ32.slice(0, 2), { name: 'z', type: 'float32', offset: 8, count: 2 }], pointStride: 16, points: pts })))
      .toBe('z has count 2');
  });
  test('stride 13', () => {
    expect(reason(cloud([{ name: 'intensity', type: 'uint8', offset: 12 }], 13), 'intensity')).toBe('stride 13 is not a multiple of 4');
  });
  test('an unaligned coordinate', () => {
    const c = buildCloud({ fields: [XYZ32[0], { name: 'y', type: 'float32', offset: 5 }, { name: 'z', type: 'float32', offset: 12 }], pointStride: 16, points: pts });
    expect(reason(c)).toBe('y at byte 5 is not 4-byte aligned');
  });
  test('padded rows', () => {
    expect(reason(cloud([], 12, { width: 1, height: 2, rowStride: 16 }))).toBe('rows are padded (row stride 16, 1 points of 12 bytes)');
  });
  test('colour fields the shader cannot read in one word', () => {
    expect(reason(cloud([{ name: 'intensity', type: 'float64', offset: 16 }], 24), 'intensity')).toBe('intensity is float64');
    expect(reason(cloud([{ name: 'rgb', type: 'float32', offset: 14 }], 20), 'rgb')).toMatch(/"rgb".*not 4-byte aligned/);
    const split: FieldSpec[] = [
      { name: 'red', type: 'uint8', offset: 14 }, { name: 'green', type: 'uint8', offset: 15 }, { name: 'blue', type: 'uint8', offset: 16 },
    ];
    expect(reason(cloud(split, 20), 'rgb')).toBe('colour channels are not bytes of one 4-byte word');
    const floats: FieldSpec[] = [
      { name: 'red', type: 'float32', offset: 12 }, { name: 'green', type: 'float32', offset: 16 }, { name: 'blue', type: 'float32', offset: 20 },
    ];
    expect(reason(cloud(floats, 24), 'rgb')).toMatch(/"red".* is not uint8/);
  });
  test('with the colour unrequested, the same cloud is fast', () => {
    expect(reason(cloud([{ name: 'intensity', type: 'float64', offset: 16 }], 24))).toBe('fast');
  });
});

describe('bad input throws, naming the problem', () => {
  test('a field past the stride', () => {
    const c = buildCloud({ fields: [XYZ32[0], XYZ32[1], { name: 'z', type: 'float32', offset: 10 }], pointStride: 12, width: 2, points: [] });
    expect(() => analyzeCloudLayout(c)).toThrow('field "z" (float32 at byte 10) ends at byte 14, past the point stride 12');
  });
  test('a colour field past the stride', () => {
    expect(() => analyzeCloudLayout(cloud([{ name: 'intensity', type: 'uint16', offset: 11 }], 12), { colorField: 'intensity' }))
      .toThrow(/"intensity".*past the point stride 12/);
  });
  test('data shorter than declared', () => {
    expect(() => analyzeCloudLayout(cloud([], 12, { truncate: 1 }))).toThrow('point cloud data is 23 bytes; 2×1 points of 12 bytes in rows of 24 need 24');
  });
  test('a missing coordinate', () => {
    expect(() => analyzeCloudLayout(buildCloud({ fields: XYZ32.slice(0, 2), pointStride: 8, points: pts }))).toThrow('point cloud has no "z" field');
  });
  test('a packed colour field without 4 bytes', () => {
    expect(() => analyzeCloudLayout(cloud([{ name: 'rgb', type: 'uint8', offset: 12, count: 3 }], 16), { colorField: 'rgb' }))
      .toThrow(/"rgb" \(uint8×3 at byte 12\) cannot hold a packed colour/);
  });
});
