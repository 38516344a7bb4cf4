import { describe, expect, test } from 'vitest';
import type { PointCloud } from '../../src/core/messages/point-cloud';
import { analyzeCloudLayout, type FastCloudLayout } from '../../src/layers/points/cloud-layout';
import { decodeCloud, decodeFastWords, fastPathWords, frameFromPoints } from '../../src/layers/points/cloud-decode';
import { transformPoint } from '../../src/core/mat4';
import { buildCloud, XYZ32, type FieldSpec } from '../support/point-clouds';

const f32 = (a: number[]) => Float32Array.from(a);

/** A cloud straight from literal bytes: one row, given fields and stride. */
function rawCloud(bytes: number[], fields: FieldSpec[], pointStride: number, isBigEndian: boolean): PointCloud {
  const base = buildCloud({ fields, pointStride, points: [] });
  return { ...base, isBigEndian, width: bytes.length / pointStride, rowStride: bytes.length, data: Uint8Array.from(bytes) };
}

describe('CPU decode from literal bytes', () => {
  test('big-endian float32 xyz with an int16 intensity, stride 14', () => {
    const fields: FieldSpec[] = [...XYZ32, { name: 'intensity', type: 'int16', offset: 12 }];
    // (1, -2, 0.5, 258) and (0, 4, -0.25, -2), written out by hand in big-endian order.
    const bytes = [
      0x3f, 0x80, 0, 0, 0xc0, 0, 0, 0, 0x3f, 0, 0, 0, 0x01, 0x02,
      0, 0, 0, 0, 0x40, 0x80, 0, 0, 0xbe, 0x80, 0, 0, 0xff, 0xfe,
    ];
    const out = decodeCloud(rawCloud(bytes, fields, 14, true), { colorField: 'intensity' });
    expect(out.count).toBe(2);
    expect(out.positions).toEqual(f32([1, -2, 0.5, 0, 4, -0.25]));
    expect(out.scalars).toEqual(f32([258, -2]));
  });
  test('little-endian float64 xyz', () => {
    const fields: FieldSpec[] = ['x', 'y', 'z'].map((name, i) => ({ name, type: 'float64', offset: i * 8 }));
    // 1.5 = 0x3ff8000000000000, -3 = 0xc008000000000000, 0.1 stays 0.1 rounded to float32.
    const le = (hi: number[]) => [0, 0, 0, 0, 0, 0, ...hi.reverse()];
    const tenth = [0x9a, 0x99, 0x99, 0x99, 0x99, 0x99, 0xb9, 0x3f];
    const out = decodeCloud(rawCloud([...le([0x3f, 0xf8]), ...le([0xc0, 0x08]), ...tenth], fields, 24, false));
    expect(out.positions).toEqual(f32([1.5, -3, Math.fround(0.1)]));
    expect(out).not.toHaveProperty('scalars');
  });
  test('packed rgb float32 and rgba uint32: 0xAARRGGBB, little-endian', () => {
    const fields: FieldSpec[] = [...XYZ32, { name: 'rgb', type: 'float32', offset: 12 }];
    const xyz = [0, 0, 0x80, 0x3f, 0, 0, 0, 0x40, 0, 0, 0x40, 0x40]; // 1, 2, 3
    const rgb = decodeCloud(rawCloud([...xyz, 0x40, 0x80, 0xff, 0x00], fields, 16, false), { colorField: 'rgb' });
    expect(Array.from(rgb.colors!)).toEqual([255, 128, 64, 255]);
    const rgbaFields: FieldSpec[] = [...XYZ32, { name: 'rgba', type: 'uint32', offset: 12 }];
    const rgba = decodeCloud(rawCloud([...xyz, 0x30, 0x20, 0x10, 0x80], rgbaFields, 16, false), { colorField: 'rgba' });
    expect(Array.from(rgba.colors!)).toEqual([0x10, 0x20, 0x30, 0x80]);
  });
});

describe('CPU decode of layouts the GPU cannot read', () => {
  test('stride 13 with a uint8 intensity', () => {
    const c = buildCloud({
      fields: [...XYZ32, { name: 'intensity', type: 'uint8', offset: 12 }], pointStride: 13,
      points: [{ x: 1, y: 2, z: 3, intensity: 200 }, { x: -1, y: -2, z: -3, intensity: 7 }],
    });
    const out = decodeCloud(c, { colorField: 'intensity' });
    expect(out.positions).toEqual(f32([1, 2, 3, -1, -2, -3]));
    expect(out.scalars).toEqual(f32([200, 7]));
  });
  test('padded rows (2×2 points, 8 bytes of padding per row, filled with junk)', () => {
    const c = buildCloud({
      fields: XYZ32, pointStride: 12, width: 2, height: 2, rowStride: 32,
      points: [{ x: 1, y: 0, z: 0 }, { x: 2, y: 0, z: 0 }, { x: 3, y: 0, z: 0 }, { x: 4, y: 0, z: 0 }],
    });
    expect(decodeCloud(c).positions).toEqual(f32([1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0, 0]));
  });
  test('a count-3 field gives element 0', () => {
    const c = buildCloud({
      fields: [{ name: 'x', type: 'float32', offset: 0, count: 3 }, { name: 'y', type: 'float32', offset: 12 }, { name: 'z', type: 'float32', offset: 16 }],
      pointStride: 20, points: [{ x: 9, y: 8, z: 7 }],
    });
    expect(decodeCloud(c).positions).toEqual(f32([9, 8, 7]));
  });
  test('Foxglove uint8 red/green/blue channels; alpha 255 when absent; float channels are 0..1', () => {
    const fields: FieldSpec[] = [...XYZ32,
      { name: 'red', type: 'uint8', offset: 12 }, { name: 'green', type: 'uint8', offset: 13 }, { name: 'blue', type: 'uint8', offset: 16 }];
    const c = buildCloud({ fields, pointStride: 20, points: [{ x: 0, y: 0, z: 0, red: 10, green: 20, blue: 30 }] });
    expect(Array.from(decodeCloud(c, { colorField: 'rgb' }).colors!)).toEqual([10, 20, 30, 255]);
    const ff: FieldSpec[] = [...XYZ32, ...['red', 'green', 'blue', 'alpha'].map((name, i) => ({ name, type: 'float32' as const, offset: 12 + i * 4 }))];
    const fc = buildCloud({ fields: ff, pointStride: 28, points: [{ x: 0, y: 0, z: 0, red: 1, green: 0.5, blue: -1, alpha: 2 }] });
    expect(Array.from(decodeCloud(fc, { colorField: 'rgba' }).colors!)).toEqual([255, 128, 0, 255]);
  });
});

describe('invalid points', () => {
  const pts = [
    { x: 1, y: 1, z: 1, intensity: 1 },
    { x: NaN, y: 2, z: 2, intensity: 2 },
    { x: 3, y: 3, z: 3, intensity: NaN },
    { x: 4, y: Infinity, z: 4, intensity: 4 },
    { x: 6, y: 6, z: -Infinity, intensity: 6 },
    { x: 5, y: 5, z: 5, intensity: 5 },
  ];
  const fields: FieldSpec[] = [...XYZ32, { name: 'intensity', type: 'float32', offset: 12 }];
  test('a non-dense cloud drops non-finite xyz and non-finite scalars', () => {
    const out = decodeCloud(buildCloud({ fields, pointStride: 16, points: pts, isDense: false }), { colorField: 'intensity' });
    expect(out.count).toBe(2);
    expect(out.positions).toEqual(f32([1, 1, 1, 5, 5, 5]));
    expect(out.scalars).toEqual(f32([1, 5]));
  });
  test('a "dense" cloud still loses non-finite xyz, but keeps a NaN scalar', () => {
    const out = decodeCloud(buildCloud({ fields, pointStride: 16, points: pts, isDense: true }), { colorField: 'intensity' });
    expect(out.positions).toEqual(f32([1, 1, 1, 3, 3, 3, 5, 5, 5]));
    expect(Array.from(out.scalars!)).toEqual([1, NaN, 5]);
  });
  test('a float64 beyond float32 range is infinite once rounded and dropped', () => {
    const f64: FieldSpec[] = ['x', 'y', 'z'].map((name, i) => ({ name, type: 'float64', offset: i * 8 }));
    const out = decodeCloud(buildCloud({ fields: f64, pointStride: 24, points: [{ x: 1e300, y: 0, z: 0 }, { x: 2, y: 0, z: 0 }] }));
    expect(out.positions).toEqual(f32([2, 0, 0]));
  });
});

describe('bad input', () => {
  test('throws naming the field and offset, or the sizes', () => {
    const past = buildCloud({ fields: [...XYZ32, { name: 'intensity', type: 'float32', offset: 12 }], pointStride: 14, width: 1, points: [] });
    expect(() => decodeCloud(past, { colorField: 'intensity' })).toThrow('field "intensity" (float32 at byte 12) ends at byte 16, past the point stride 14');
    const short = buildCloud({ fields: XYZ32, pointStride: 12, width: 2, height: 2, rowStride: 28, points: [], truncate: 5 });
    expect(() => decodeCloud(short)).toThrow('point cloud data is 51 bytes; 2×2 points of 12 bytes in rows of 28 need 52');
    const overlap = buildCloud({ fields: XYZ32, pointStride: 12, width: 2, height: 2, rowStride: 20, points: [] });
    expect(() => decodeCloud(overlap)).toThrow('row stride 20 is shorter than 2 points of 12 bytes');
  });
  test('an empty cloud decodes to nothing', () => {
    expect(decodeCloud(buildCloud({ fields: XYZ32, pointStride: 12, points: [] })).count).toBe(0);
  });
});

describe('fast path words agree with the CPU decoder, point for point', () => {
  const values = (i: number) => ({
    x: i * 1.25 - 3, y: i % 3 ? -i : NaN, z: 1 / (i + 1),
    f: i % 4 === 1 ? NaN : i * 0.5 - 2, u16: i * 9000, i16: -i * 5000 + 7, u8: i * 40, i8: i * 30 - 100,
    u32: 0xfffffff0 - i, i32: -i * 1e6,
    red: i * 30, green: 255 - i * 20, blue: i * 7, alpha: 200 - i,
  });
  const points = Array.from({ length: 9 }, (_, i) => values(i));
  const fields: FieldSpec[] = [
    { name: 'z', type: 'float32', offset: 0 }, { name: 'x', type: 'float32', offset: 4 }, { name: 'y', type: 'float32', offset: 12 },
    { name: 'f', type: 'float32', offset: 8 },
    { name: 'u16', type: 'uint16', offset: 16 }, { name: 'i16', type: 'int16', offset: 18 },
    { name: 'u8', type: 'uint8', offset: 20 }, { name: 'i8', type: 'int8', offset: 23 },
    { name: 'u32', type: 'uint32', offset: 24 }, { name: 'i32', type: 'int32', offset: 28 },
    { name: 'red', type: 'uint8', offset: 34 }, { name: 'green', type: 'uint8', offset: 33 },
    { name: 'blue', type: 'uint8', offset: 32 }, { name: 'alpha', type: 'uint8', offset: 35 },
  ];
  // The channel bytes double as a packed word: 0xAARRGGBB read little-endian.
  const withRgba = (name: 'rgb' | 'rgba'): FieldSpec[] => [...fields, { name, type: 'uint32', offset: 32 }];
  const cases: [string, FieldSpec[], string | undefined][] = [
    ['no colour', fields, undefined],
    ...['f', 'u16', 'i16', 'u8', 'i8', 'u32', 'i32'].map((f) => [`scalar ${f}`, fields, f] as [string, FieldSpec[], string]),
    ['channels', fields, 'rgba'],
    ['packed rgb', withRgba('rgb'), 'rgb'],
    ['packed rgba', withRgba('rgba'), 'rgba'],
  ];
  for (const [label, fs, colorField] of cases) {
    for (const isDense of [true, false]) {
      for (const byteOffset of [0, 2]) {
        test(`${label}, dense ${isDense}, data at byte ${byteOffset}`, () => {
          const cloud = buildCloud({ fields: fs, pointStride: 36, points, isDense, byteOffset });
          const layout = analyzeCloudLayout(cloud, { colorField });
          expect(layout.path).toBe('fast');
          const fast = layout as FastCloudLayout;
          const gpu = decodeFastWords(fastPathWords(cloud, fast), fast);
          const cpu = decodeCloud(cloud, { colorField });
          // y is NaN in three points; f is NaN in two more, which only a non-dense cloud drops.
          expect(cpu.count).toBe(colorField === 'f' && !isDense ? 4 : 6);
          expect(gpu).toEqual(cpu);
        });
      }
    }
  }
  test('the word view shares the message bytes when aligned', () => {
    const cloud = buildCloud({ fields, pointStride: 36, points });
    const layout = analyzeCloudLayout(cloud) as FastCloudLayout;
    expect(fastPathWords(cloud, layout).buffer).toBe(cloud.data.buffer);
  });
});

test('frameFromPoints places points by the cloud pose', () => {
  const s = Math.SQRT1_2; // 90° about z
  const m = frameFromPoints({ position: { x: 1, y: 2, z: 3 }, orientation: { x: 0, y: 0, z: s, w: s } });
  const p = transformPoint([0, 0, 0], m, [1, 0, 0]);
  expect(p[0]).toBeCloseTo(1, 12);
  expect(p[1]).toBeCloseTo(3, 12);
  expect(p[2]).toBeCloseTo(3, 12);
});
