import { describe, expect, test } from 'vitest';
import { encode } from 'fast-png';
import { crc32, repairPng, type PngRepair } from '../../src/layers/depth/png-repair';

const PNG = encode({ width: 300, height: 2, data: new Uint16Array(600).map((_, i) => i), depth: 16, channels: 1 });
const SIGNATURE = PNG.subarray(0, 8);
const cat = (...parts: ArrayLike<number>[]) => Uint8Array.from(parts.flatMap((p) => Array.from(p)));
const reason = (r: PngRepair) => (r.ok ? 'repaired' : r.reason);

test('CRC-32 check value', () => {
  expect(crc32(new TextEncoder().encode('123456789'))).toBe(0xcbf43926);
  expect(crc32(new Uint8Array())).toBe(0);
});

describe('repairPng', () => {
  test('an intact stream is passed through as it is', () => {
    const r = repairPng(PNG);
    expect(r).toEqual({ ok: true, png: PNG, rebuiltBytes: 0 });
    expect(r.ok && r.png).toBe(PNG);
  });

  test.each<[string, Uint8Array, number, string]>([
    ['no signature', PNG.subarray(8), 8, 'restored the missing PNG signature'],
    ['no signature, no IHDR length', PNG.subarray(12), 12, 'restored the missing PNG signature and IHDR length'],
    ['a damaged signature', cat([0, 0, 0, 0, 0, 0, 0, 0], PNG.subarray(8)), 0, 'restored a damaged PNG signature (12 bytes before IHDR)'],
    ['a 12-byte header left in front', cat(new Uint8Array(12).fill(1), PNG), 0, 'skipped 12 bytes before the PNG signature'],
    ...[1, 2, 3, 4].map((cut) => [
      `cut ${cut} bytes into IHDR's width`, PNG.subarray(16 + cut), 16 + cut, `restored the PNG's first ${16 + cut} bytes (width confirmed by IHDR's CRC)`,
    ] as [string, Uint8Array, number, string]),
  ])('%s → the original stream', (_, data, rebuiltBytes, repair) => {
    const r = repairPng(data);
    expect(r).toEqual({ ok: true, png: PNG, repair, rebuiltBytes });
  });

  test('a lost width that IHDR\'s CRC does not confirm is not guessed', () => {
    const bad = PNG.slice(20);
    bad[3] ^= 1; // a height bit: no width makes the CRC match now
    expect(reason(repairPng(bad))).toMatch(/^no PNG signature or IHDR chunk in the first 64 bytes \(starts 00 00 00 03 /);
  });

  test.each([
    ['empty', new Uint8Array(), /^the PNG stream is empty$/],
    ['garbage', new Uint8Array(80).fill(0x55), /no PNG signature or IHDR chunk in the first 64 bytes \(starts 55 55/],
    ['cut in the middle of IDAT', PNG.subarray(0, 60), /^the PNG is truncated: chunk IDAT at byte 33 declares \d+ bytes, 15 remain$/],
    ['cut inside a chunk header', PNG.subarray(0, PNG.length - 8), /^the PNG is truncated: 4 stray bytes after chunk IDAT, no IEND$/],
    ['no IEND', PNG.subarray(0, PNG.length - 12), /^the PNG is truncated: it ends after chunk IDAT at byte \d+, with no IEND$/],
    ['signature then no IHDR', cat(SIGNATURE, [0, 0, 0, 4], 'IDAT'.split('').map((c) => c.charCodeAt(0)), [0, 0, 0, 0, 0, 0, 0, 0]), /does not start with an IHDR/],
    ['junk where a chunk should be', cat(PNG.subarray(0, 33), [0, 0, 0, 1, 0x20, 0x20, 0x20, 0x20]), /no chunk type at byte 37 \(after chunk IHDR\)/],
  ])('refused: %s', (_, data, why) => {
    expect(reason(repairPng(data))).toMatch(why);
  });
});
