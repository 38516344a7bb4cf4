import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import type { AddressInfo } from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { ensureBuilt } from '../../src/cli/ensure-build';
import { imageToPng, openHarness, type HarnessSession } from '../../src/cli/harness-driver';
import { defaultDataDir } from '../../src/cli/serve-options';
import { writeDracoFixtures } from '../support/draco-fixture';
import { compareWithGolden } from '../support/golden';

// The CesiumGS 3D Tiles samples streamed through loaders.gl and drawn by the tiles layer, and
// broken tilesets that must be reported by URL and reason while the renderer keeps going.

const W = 256;
const H = 160;
const samples = path.join(defaultDataDir()!, '3d-tiles-samples');
let fixtures: string;
let harness: HarnessSession;

beforeAll(async () => {
  fixtures = mkdtempSync(path.join(os.tmpdir(), 'wf-tiles-'));
  // A corrupted GLB: the BoundingBoxTests tileset with its content overwritten by garbage.
  cpSync(path.join(samples, '1.1/BoundingBoxTests/0_0_2-1_1_4'), path.join(fixtures, 'corrupt'), { recursive: true });
  const glb = path.join(fixtures, 'corrupt', '0_0_2-1_1_4.glb');
  const bytes = readFileSync(glb);
  bytes.fill(0x5a, 12, bytes.length); // keep the 12-byte GLB header, scramble the chunks
  writeFileSync(glb, bytes);
  writeFileSync(path.join(fixtures, 'invalid.json'), '{ "asset": { "version": "1.1" }, "root": ');
  await writeDracoFixtures(fixtures);
  harness = await openHarness({ dist: ensureBuilt(), mounts: { '/fixtures/': fixtures } });
});

afterAll(async () => {
  await harness?.close();
  if (fixtures) rmSync(fixtures, { recursive: true, force: true });
});

async function render(params: Record<string, string>) {
  return harness.call('render', { scene: 'tiles-sample', params, width: W, height: H });
}

describe('3D Tiles samples', () => {
  test.each(['dragon', 'implicit', 'multiple', 'bbox'])('%s matches its golden', async (sample) => {
    const img = await render({ sample });
    expect(img.errors).toEqual([]);
    const r = compareWithGolden(`tiles-${sample}`, imageToPng(img));
    expect(r.ok, r.message).toBe(true);
  });

  test('TilesetWithDiscreteLOD close up: the missing dragon_high.b3dm is an error, the medium level shows', async () => {
    const img = await render({ sample: 'dragon', range: '450' });
    expect(img.errors.some((e) => /dragon_high\.b3dm/.test(e) && /404/.test(e)), img.errors.join('\n')).toBe(true);
    const r = compareWithGolden('tiles-dragon-near', imageToPng(img));
    expect(r.ok, r.message).toBe(true);
  });

});

describe('Draco', () => {
  test('a KHR_draco_mesh_compression tile decodes offline (served decoder) and looks like its plain twin', async () => {
    const plain = await render({ sample: 'bbox', url: '/fixtures/plain/tileset.json', range: '55' });
    const draco = await render({ sample: 'bbox', url: '/fixtures/draco/tileset.json', range: '55' });
    expect(plain.errors).toEqual([]);
    expect(draco.errors).toEqual([]);
    const r = compareWithGolden('tiles-draco-surface', imageToPng(plain));
    expect(r.ok, r.message).toBe(true);
    // 14-bit quantisation moves vertices by < 0.1 mm here: the same picture.
    const same = compareWithGolden('tiles-draco-surface', imageToPng(draco));
    expect(same.ok, same.message).toBe(true);
  });
});

describe('device loss with streamed tiles', () => {
  test('after device.destroy() every tile is fetched and uploaded again, and the view matches its golden', async () => {
    const r = await harness.call('deviceLoss', { scene: 'tiles-sample', params: { sample: 'bbox' }, width: W, height: H });
    expect(r.events).toContain('restored');
    const before = compareWithGolden('tiles-bbox', imageToPng(r.before));
    expect(before.ok, before.message).toBe(true);
    const after = compareWithGolden('tiles-bbox', imageToPng(r.after));
    expect(after.ok, `after recovery: ${after.message}`).toBe(true);
  });
});

describe('bad tilesets are reported, and the renderer carries on', () => {
  test('a 404 tileset, a corrupted GLB and an invalid tileset.json each name their URL and reason', async () => {
    const missing = await render({ sample: 'bbox', url: '/fixtures/nope/tileset.json' });
    expect(missing.errors.join('\n')).toMatch(/\/fixtures\/nope\/tileset\.json.*(404|Not Found)/);
    const corrupt = await render({ sample: 'bbox', url: '/fixtures/corrupt/tileset.json' });
    expect(corrupt.errors.join('\n')).toMatch(/\/fixtures\/corrupt\/0_0_2-1_1_4\.glb/);
    const invalid = await render({ sample: 'bbox', url: '/fixtures/invalid.json' });
    expect(invalid.errors.join('\n')).toMatch(/\/fixtures\/invalid\.json.*could not be loaded/);
    // The same page renders a good tileset afterwards.
    const good = await render({ sample: 'bbox' });
    expect(good.errors).toEqual([]);
    expect(compareWithGolden('tiles-bbox', imageToPng(good)).ok).toBe(true);
  });
});

describe('Google Photorealistic 3D Tiles', () => {
  test('without a key: a readable message, never a black screen', async () => {
    const img = await harness.call('render', { scene: 'google', width: 64, height: 40 });
    expect(img.errors.join('\n')).toMatch(/need a Google Maps Platform API key/);
  });

  test('a refused API is reported with its reason, and the key never appears', async () => {
    // A real HTTP server standing in for the Map Tiles API, refusing like it does.
    const server = http.createServer((req, res) => {
      res.writeHead(403, { 'content-type': 'application/json', 'access-control-allow-origin': '*' });
      res.end(JSON.stringify({ error: { code: 403, message: 'Map Tiles API has not been used in project 123 before or it is disabled.' } }));
    });
    await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
    const port = (server.address() as AddressInfo).port;
    try {
      const key = 'AIzaSyTEST-secret-key_0123456789';
      const img = await harness.call('render', { scene: 'google', params: { key, url: `http://127.0.0.1:${port}/v1/3dtiles/root.json` }, width: 64, height: 40 });
      const text = img.errors.join('\n');
      expect(text).toMatch(/403/);
      expect(text).not.toContain(key);
      expect(harness.errors.join('\n')).not.toContain(key);
    } finally {
      server.close();
    }
  });
});

describe('Helsinki, the default scene (OpenStreetMap, generated offline)', () => {
  test('the ground probe reads the height under the eye back from the tiles', async () => {
    const r = await harness.call('inspect', { scene: 'helsinki', params: { view: 'street' }, width: 96, height: 64, settleMs: 120_000 });
    expect(r.errors).toEqual([]);
    // The generated ground stands 25.7 m above WGS84; under the eye there is ground or a roof.
    expect(r.groundUnderEye).not.toBeNull();
    expect(r.groundUnderEye!).toBeGreaterThan(25.5);
    expect(r.groundUnderEye!).toBeLessThan(r.eyeAltitude);
  });

  test.each(['street', 'drone', 'orbit'])('%s view matches its golden and credits OpenStreetMap', async (view) => {
    const img = await harness.call('render', { scene: 'helsinki', params: { view }, width: W, height: H, settleMs: 120_000 });
    expect(img.errors).toEqual([]);
    if (view !== 'orbit') expect(img.credits).toContain('© OpenStreetMap contributors');
    const r = compareWithGolden(`helsinki-${view}`, imageToPng(img));
    expect(r.ok, r.message).toBe(true);
  });
});
