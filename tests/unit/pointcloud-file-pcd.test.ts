import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { analyzeCloudLayout } from '../../src/layers/points/cloud-layout';
import { lzfDecompress } from '../../src/sources/pointcloud-files/lzf';
import { openPointCloudFile } from '../../src/sources/pointcloud-files/open-pointcloud-file';

const PCD = '/work/shared/data/pointcloud/binary.pcd';
const file = readFileSync(PCD);
const HEADER_BYTES = 182, PAYLOAD_BYTES = 463_104, TRAILING = 3_914;

/** Point i of the file as read straight from its bytes, independently of the reader. */
function fileBytesPoint(i: number): { x: number; y: number; z: number; rgb: number } {
  const dv = new DataView(file.buffer, file.byteOffset + HEADER_BYTES + i * 16, 16);
  return { x: dv.getFloat32(0, true), y: dv.getFloat32(4, true), z: dv.getFloat32(8, true), rgb: dv.getUint32(12, true) };
}

function cloudPoint(data: Uint8Array, i: number, stride = 16) {
  const dv = new DataView(data.buffer, data.byteOffset + i * stride, 16);
  return { x: dv.getFloat32(0, true), y: dv.getFloat32(4, true), z: dv.getFloat32(8, true), rgb: dv.getUint32(12, true) };
}

/** A greedy LZF compressor (literal runs and back references, overlapping ones included). */
function lzfCompress(src: Uint8Array): Uint8Array {
  const out: number[] = [];
  let lit: number[] = [];
  const flush = () => { for (let k = 0; k < lit.length; k += 32) { const run = lit.slice(k, k + 32); out.push(run.length - 1, ...run); } lit = []; };
  let i = 0;
  while (i < src.length) {
    let best = 0, dist = 0;
    for (let j = Math.max(0, i - 8192); j < i; j++) {
      let l = 0;
      while (l < 264 && i + l < src.length && src[j + l] === src[i + l]) l++;
      if (l > best) { best = l; dist = i - j; }
    }
    if (best < 3) { lit.push(src[i++]); continue; }
    flush();
    const len = best - 2, off = dist - 1;
    if (len < 7) out.push((len << 5) | (off >> 8), off & 0xff);
    else out.push((7 << 5) | (off >> 8), len - 7, off & 0xff);
    i += best;
  }
  flush();
  return Uint8Array.from(out);
}

describe('binary.pcd (PCD v0.7, DATA binary)', async () => {
  const pcd = await openPointCloudFile(file, 'binary.pcd');

  test('is an organised 1809×16 cloud of x y z rgb', () => {
    expect(pcd.format).toBe('pcd');
    expect(pcd.cloud.width).toBe(1809);
    expect(pcd.cloud.height).toBe(16);
    expect(pcd.cloud.width * pcd.cloud.height).toBe(28_944);
    expect(pcd.cloud.fields.map((f) => [f.name, f.offset, f.type])).toEqual([
      ['x', 0, 'float32'], ['y', 4, 'float32'], ['z', 8, 'float32'], ['rgb', 12, 'uint32'],
    ]);
    expect(pcd.cloud.pointStride).toBe(16);
    expect(pcd.cloud.rowStride).toBe(16 * 1809);
    expect(pcd.cloud.isBigEndian).toBe(false);
    expect(pcd.crs).toBeUndefined();
    expect(pcd.origin).toBeUndefined();
  });

  test('data is a view of the payload, no copy, trailing bytes left out with a warning', () => {
    expect(pcd.cloud.data.buffer).toBe(file.buffer);
    expect(pcd.cloud.data.byteOffset).toBe(file.byteOffset + HEADER_BYTES);
    expect(pcd.cloud.data.byteLength).toBe(PAYLOAD_BYTES);
    expect(HEADER_BYTES + PAYLOAD_BYTES + TRAILING).toBe(file.length);
    expect(pcd.warnings).toContain('3,914 bytes after the 463,104-byte payload were ignored');
  });

  test('the first points equal the file bytes read with a DataView', () => {
    for (let i = 0; i < 8; i++) expect(cloudPoint(pcd.cloud.data, i)).toEqual(fileBytesPoint(i));
    const last = 28_943;
    expect(cloudPoint(pcd.cloud.data, last)).toEqual(fileBytesPoint(last));
  });

  test('no-return points are counted, the box matches the data description', () => {
    expect(pcd.warnings.some((w) => w.startsWith('12,095 of 28,944 points are exactly (0, 0, 0)'))).toBe(true);
    expect(pcd.cloud.isDense).toBe(true);
    expect(pcd.bounds!.min[2]).toBeCloseTo(-4.32, 2);
    expect(pcd.bounds!.max[2]).toBeCloseTo(18.79, 2);
  });

  test('takes the point layer’s fast path', () => {
    const layout = analyzeCloudLayout(pcd.cloud, { colorField: 'rgb' });
    expect(layout.path).toBe('fast');
    if (layout.path === 'fast') expect(layout.color).toEqual({ kind: 'rgb', word: 3 });
  });

  test('a truncated copy is refused, naming the byte counts', async () => {
    const cut = file.subarray(0, HEADER_BYTES + PAYLOAD_BYTES - 100);
    await expect(openPointCloudFile(cut, 'cut.pcd')).rejects.toThrow(
      'cut.pcd: PCD binary payload is truncated: 463,004 bytes after the 182-byte header; 1809×16 points of 16 bytes need 463,104',
    );
  });

  test('an ArrayBuffer and a Blob with a name open the same way', async () => {
    const ab = file.buffer.slice(file.byteOffset, file.byteOffset + file.length);
    const fromBuffer = await openPointCloudFile(ab, 'binary.pcd');
    expect(cloudPoint(fromBuffer.cloud.data, 5)).toEqual(fileBytesPoint(5));
    const blob = new File([ab], 'scan.pcd');
    const fromBlob = await openPointCloudFile(blob);
    expect(fromBlob.name).toBe('scan.pcd');
    expect(fromBlob.cloud.frameId).toBe('scan.pcd');
    expect(cloudPoint(fromBlob.cloud.data, 7)).toEqual(fileBytesPoint(7));
  });
});

describe('ascii and binary_compressed PCD decode to the same points', () => {
  // 20 points of binary.pcd (a few no-returns among them) plus a NaN point, as x y z rgb.
  const picks = Array.from({ length: 20 }, (_, k) => fileBytesPoint(k * 1447));
  const header = (data: string, n: number, extra = '') =>
    `# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n` +
    `WIDTH ${n}\nHEIGHT 1\nVIEWPOINT 1 2 3 1 0 0 0\n${extra}POINTS ${n}\nDATA ${data}\n`;
  const n = picks.length;

  function binaryRows(): Uint8Array {
    const out = new Uint8Array(n * 16);
    const dv = new DataView(out.buffer);
    picks.forEach((p, i) => { dv.setFloat32(i * 16, p.x, true); dv.setFloat32(i * 16 + 4, p.y, true); dv.setFloat32(i * 16 + 8, p.z, true); dv.setUint32(i * 16 + 12, p.rgb, true); });
    return out;
  }

  test('ascii (rgb as PCL writes a float rgb: its uint32 in decimal)', async () => {
    const body = picks.map((p) => `${p.x} ${p.y} ${p.z} ${p.rgb}`).join('\n');
    const pcd = await openPointCloudFile(new TextEncoder().encode(header('ascii', n) + body + '\n'), 'a.pcd');
    expect(pcd.cloud.data).toEqual(binaryRows());
    expect(pcd.cloud.pose.position).toEqual({ x: 1, y: 2, z: 3 });
    expect(pcd.cloud.fields.find((f) => f.name === 'rgb')!.type).toBe('uint32');
  });

  test('binary_compressed (column-major, LZF)', async () => {
    const rows = binaryRows();
    const columns = new Uint8Array(rows.length);
    for (let f = 0; f < 4; f++) for (let i = 0; i < n; i++) columns.set(rows.subarray(i * 16 + f * 4, i * 16 + f * 4 + 4), (f * n + i) * 4);
    const packed = lzfCompress(columns);
    expect(packed.length).toBeLessThan(columns.length); // back references were used
    expect(lzfDecompress(packed, columns.length)).toEqual(columns);
    const head = new TextEncoder().encode(header('binary_compressed', n));
    const sizes = new Uint8Array(8);
    new DataView(sizes.buffer).setUint32(0, packed.length, true);
    new DataView(sizes.buffer).setUint32(4, columns.length, true);
    const bytes = new Uint8Array([...head, ...sizes, ...packed]);
    const pcd = await openPointCloudFile(bytes, 'c.pcd');
    expect(pcd.cloud.data).toEqual(rows);
    await expect(openPointCloudFile(bytes.subarray(0, bytes.length - 3), 'c.pcd')).rejects.toThrow(/c\.pcd: PCD binary_compressed payload is truncated/);
  });

  test('ascii NaN points make the cloud not dense; short data is refused', async () => {
    const body = 'nan nan nan 0\n1 2 3 255\n';
    const pcd = await openPointCloudFile(new TextEncoder().encode(header('ascii', 2) + body), 'nan.pcd');
    expect(pcd.cloud.isDense).toBe(false);
    expect(pcd.warnings).toContain('1 of 2 points have a non-finite x, y or z (not drawn)');
    await expect(openPointCloudFile(new TextEncoder().encode(header('ascii', 3) + body), 'short.pcd'))
      .rejects.toThrow('short.pcd: PCD ascii data is truncated: 2 of 3 points');
  });

  test('padding fields and 8-byte integers stay in the record but not in the fields', async () => {
    const text = 'VERSION 0.7\nFIELDS x y z _ stamp\nSIZE 4 4 4 4 8\nTYPE F F F U U\nCOUNT 1 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3 0 12345678901\n';
    const pcd = await openPointCloudFile(new TextEncoder().encode(text), 'pad.pcd');
    expect(pcd.cloud.pointStride).toBe(24);
    expect(pcd.cloud.fields.map((f) => f.name)).toEqual(['x', 'y', 'z']);
    expect(pcd.warnings[0]).toMatch(/field "stamp" \(U64\) has no canonical type/);
    expect(new DataView(pcd.cloud.data.buffer).getBigUint64(16, true)).toBe(12345678901n);
  });
});

describe('refusals name the file and the reason', () => {
  test('unknown format', async () => {
    await expect(openPointCloudFile(new TextEncoder().encode('hello world'), 'notes.txt'))
      .rejects.toThrow('notes.txt: unknown point-cloud format: expected PCD, PLY, LAS or LAZ, but the file starts "hello world"');
    await expect(openPointCloudFile(new Uint8Array([1, 2, 3]), 'x.ply')).rejects.toThrow('x.ply: unknown point-cloud format: expected a PLY file');
  });

  test('unsupported PCD encoding and bad headers', async () => {
    const enc = (s: string) => new TextEncoder().encode(s);
    await expect(openPointCloudFile(enc('VERSION 0.7\nFIELDS x\nSIZE 4\nTYPE F\nWIDTH 1\nPOINTS 1\nDATA binary_lz4\n'), 'z.pcd'))
      .rejects.toThrow('z.pcd: PCD DATA "binary_lz4" is not a supported encoding');
    await expect(openPointCloudFile(enc('VERSION 0.7\nFIELDS x y\nSIZE 4\nTYPE F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n'), 'h.pcd'))
      .rejects.toThrow('h.pcd: PCD header SIZE has 1 entries for 2 FIELDS');
    await expect(openPointCloudFile(enc('VERSION 0.7\nFIELDS x\nSIZE 4\nTYPE F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n'), 'p.pcd'))
      .rejects.toThrow('p.pcd: PCD header POINTS 3 is not WIDTH 2 × HEIGHT 2');
  });

  test('corrupt LZF', () => {
    expect(() => lzfDecompress(Uint8Array.from([0x20, 0x05]), 10)).toThrow(/points before the start of the output/);
    expect(() => lzfDecompress(Uint8Array.from([0x02, 1, 2, 3]), 10)).toThrow('LZF data inflates to 3 bytes, not the stated 10');
  });

  test('a URL that answers 404', async () => {
    const realFetch = globalThis.fetch;
    globalThis.fetch = (async () => new Response('nope', { status: 404, statusText: 'Not Found' })) as typeof fetch;
    try {
      await expect(openPointCloudFile('https://example.invalid/clouds/scan%201.pcd?v=2'))
        .rejects.toThrow('scan 1.pcd: fetching https://example.invalid/clouds/scan%201.pcd?v=2 answered HTTP 404 Not Found');
    } finally {
      globalThis.fetch = realFetch;
    }
  });
});
