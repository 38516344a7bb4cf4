import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { build } from 'esbuild';
import type { Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { launchChromium } from '../../src/cli/chromium';
import { imageToPng } from '../../src/cli/harness-driver';
import { startServer, type RunningServer } from '../../src/cli/serve';
import { findRepoRoot } from '../../src/cli/serve-options';
import { compareWithGolden } from '../support/golden';

// The built library bundle (dist-lib/worldframe.js), bundled again by a consumer with esbuild,
// must render the same globe as the app: TypeGPU's side effects must survive both bundlers.

const root = findRepoRoot();
const outDir = path.join(root, 'test-results', 'lib-consumer');
let server: RunningServer;
let browser: Browser;

beforeAll(async () => {
  if (!existsSync(path.join(root, 'dist-lib', 'worldframe.js'))) throw new Error('dist-lib/worldframe.js missing: run npm run build');
  mkdirSync(outDir, { recursive: true });
  await build({
    entryPoints: [path.join(root, 'tests/fixtures/lib-consumer.ts')],
    outfile: path.join(outDir, 'consumer.js'),
    bundle: true,
    format: 'esm',
    platform: 'browser',
    target: 'es2022',
    logLevel: 'warning',
  });
  writeFileSync(path.join(outDir, 'index.html'), '<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><script type="module" src="consumer.js"></script>');
  server = await startServer({ root: outDir, port: 0 });
  browser = await launchChromium();
});

afterAll(async () => {
  await browser?.close();
  await server?.close();
});

describe('library bundle', () => {
  test('a consumer bundle of dist-lib renders the globe golden', async () => {
    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(server.url);
    await page.waitForFunction(() => (window as unknown as { __consumer?: { ready: boolean } }).__consumer?.ready === true, null, { timeout: 30_000 });
    const img = await page.evaluate(() =>
      (window as unknown as { __consumer: { renderGlobe(w: number, h: number): Promise<{ width: number; height: number; rgba: string }> } }).__consumer.renderGlobe(256, 160),
    );
    expect(errors).toEqual([]);
    const r = compareWithGolden('globe', imageToPng(img));
    expect(r.ok, r.message).toBe(true);
  });
});
