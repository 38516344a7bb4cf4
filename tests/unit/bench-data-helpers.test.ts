import { mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { insertSection } from '../../src/cli/bench-report';
import { fileSource, fileWritable } from '../../src/cli/bench-data/file-io';
import { LIDAR_PERIOD_NS } from '../../src/cli/bench-data/robot-log';
import { expectedScan } from '../../src/cli/bench-data/seek';
import { median, prng } from '../../src/cli/bench-data/stats';
import { AZIMUTHS, BEAMS, LidarSynth, POINT_STEP, pointCloud2 } from '../../src/cli/bench-data/synth';
import { MessageDecoder } from '../../src/sources/decode/index';
import { openMcap } from '../../src/sources/mcap/index';
import { McapBuilder } from '../../src/sources/mcap/write';

// The data-path benchmark's helpers: the file ByteSource and IWritable, the statistics, the
// synthetic lidar (it must decode like a real cloud) and the BENCHMARKS.md section insertion.

let dir: string;
beforeAll(async () => { dir = await mkdtemp(path.join(os.tmpdir(), 'bench-data-test-')); });
afterAll(async () => { await rm(dir, { recursive: true, force: true }); });

describe('file I/O', () => {
  test('bytes written in pieces read back at any offset, with the bytes counted', async () => {
    const file = path.join(dir, 'bytes.bin');
    const w = await fileWritable(file);
    const buf = new Uint8Array(3);
    for (let i = 0; i < 100; i++) {
      buf.set([i, i + 1, i + 2]); // the writer reuses its buffer after each await
      await w.write(buf);
    }
    expect(w.position()).toBe(300n);
    await w.close();

    const src = await fileSource(file);
    expect(await src.size()).toBe(300);
    expect([...await src.read(0, 4)]).toEqual([0, 1, 2, 1]);
    expect([...await src.read(297, 3)]).toEqual([99, 100, 101]);
    expect([...await src.read(150, 3)]).toEqual([50, 51, 52]);
    expect(src.bytesRead).toBe(10);
    expect(src.reads).toBe(3);
    await expect(src.read(298, 3)).rejects.toThrow(/outside/);
    src.resetCounters();
    expect(src.bytesRead).toBe(0);
    await src.close();
  });
});

describe('statistics', () => {
  test('median of odd and even counts, unsorted input left alone', () => {
    const v = [5, 1, 3];
    expect(median(v)).toBe(3);
    expect(v).toEqual([5, 1, 3]);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(median([])).toBeNaN();
  });

  test('the PRNG repeats per seed and stays in [0, 1)', () => {
    const a = prng(42), b = prng(42), c = prng(43);
    const xs = Array.from({ length: 1000 }, a);
    expect(Array.from({ length: 1000 }, b)).toEqual(xs);
    expect(c()).not.toBe(xs[0]);
    expect(Math.min(...xs)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...xs)).toBeLessThan(1);
    expect(median(xs)).toBeCloseTo(0.5, 1);
  });

  test('the expected scan is the last one at or before t', () => {
    const s0 = 1_000n;
    expect(expectedScan(s0, s0)).toBe(s0);
    expect(expectedScan(s0 + LIDAR_PERIOD_NS - 1n, s0)).toBe(s0);
    expect(expectedScan(s0 + 3n * LIDAR_PERIOD_NS, s0)).toBe(s0 + 3n * LIDAR_PERIOD_NS);
  });
});

describe('synthetic lidar', () => {
  test('a scan written as CDR PointCloud2 decodes to 32×1024 points with their ring', async () => {
    const synth = new LidarSynth(3);
    const b = await McapBuilder.create({ compression: 'none' });
    const ch = await b.addChannel({ topic: '/lidar/points', encoding: 'cdr', schemaName: 'sensor_msgs/msg/PointCloud2' });
    await b.write(ch, 5n, pointCloud2(5n, synth.scan()));
    const rec = await openMcap(await b.finish());
    const decoder = new MessageDecoder();
    let cloud;
    for await (const m of rec.readMessages()) cloud = decoder.decode(m.channel, m.data);
    expect(cloud?.status).toBe('ok');
    if (cloud?.status !== 'ok' || cloud.message.kind !== 'point-cloud') throw new Error('no cloud');
    const c = cloud.message;
    expect(c.width * c.height).toBe(BEAMS * AZIMUTHS);
    expect(c.pointStride).toBe(POINT_STEP);
    expect(c.fields.map((f) => `${f.name}:${f.type}`)).toEqual(['x:float32', 'y:float32', 'z:float32', 'intensity:float32', 'ring:uint16']);
    const v = new DataView(c.data.buffer, c.data.byteOffset, c.data.byteLength);
    const last = BEAMS * AZIMUTHS - 1;
    expect(v.getUint16(16, true)).toBe(0);
    expect(v.getUint16(last * POINT_STEP + 16, true)).toBe(BEAMS - 1);
    // Every point lies within the 100 m range cap and no lower than the ground 1.8 m below.
    for (const i of [0, 1000, 20_000, last]) {
      const [x, y, z] = [v.getFloat32(i * POINT_STEP, true), v.getFloat32(i * POINT_STEP + 4, true), v.getFloat32(i * POINT_STEP + 8, true)];
      expect(Math.hypot(x, y, z)).toBeLessThan(100.5);
      expect(z).toBeGreaterThan(-1.9);
    }
  });
});

describe('BENCHMARKS.md sections', () => {
  test('a new section goes below the introduction, above the newest section', async () => {
    const file = path.join(dir, 'BENCHMARKS.md');
    await writeFile(file, '# Benchmarks\n\nintro\n\n## 2026-01-01 — old\n\nrows\n');
    insertSection(file, '## 2026-02-02 — new\n\nmore rows\n', '# unused');
    expect(await readFile(file, 'utf8')).toBe('# Benchmarks\n\nintro\n\n## 2026-02-02 — new\n\nmore rows\n\n## 2026-01-01 — old\n\nrows\n');
  });

  test('a missing file starts from the introduction', async () => {
    const file = path.join(dir, 'NEW.md');
    insertSection(file, '## s\n\nx', '# Benchmarks\n\nintro\n');
    expect(await readFile(file, 'utf8')).toBe('# Benchmarks\n\nintro\n\n## s\n\nx\n\n');
  });
});
