// End to end, through npm start's own code path: the dist/ that scripts/lib/setup.mjs
// build() produces, served by the same option parsing and server as src/cli/serve-main.ts,
// opened in Debian's headless Chromium (WebGPU on SwiftShader, and with WebGPU off).
//
// App contract checked here:
//   window.__worldframe = { ready, framesDrawn, stats } once the first frame is drawn;
//   <canvas id="view">, a stats panel #stats ("… fps … ms"), repaint on demand;
//   without WebGPU: a visible #no-webgpu element naming browsers to use instead.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { existsSync } from 'node:fs';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { build } from '../../scripts/lib/setup.mjs';
import { startServer } from '../../src/cli/serve';
import type { RunningServer } from '../../src/cli/serve';
import { parseServeArgs, startServerWithFallback } from '../../src/cli/serve-options';
import { collectPageErrors, launchChromium, probeWebGPU } from '../support/browser';
import { fractionDifferentFromFirstPixel } from '../support/png';

const READY_TIMEOUT_MS = 120_000;
const VIEWPORT = { width: 800, height: 600 };

interface WorldframeProbe {
  ready?: boolean;
  framesDrawn?: number;
  stats?: unknown;
}

function framesDrawn(page: Page): Promise<number> {
  return page.evaluate(() => (window as unknown as { __worldframe?: WorldframeProbe }).__worldframe?.framesDrawn ?? -1);
}

/** Waits until framesDrawn has not changed for `quietMs`; false if that never happens within `timeoutMs`. */
async function waitForIdle(page: Page, quietMs = 1000, timeoutMs = 30_000): Promise<boolean> {
  const deadline = Date.now() + timeoutMs;
  let last = await framesDrawn(page);
  let since = Date.now();
  while (Date.now() < deadline) {
    await page.waitForTimeout(100);
    const now = await framesDrawn(page);
    if (now !== last) {
      last = now;
      since = Date.now();
    } else if (Date.now() - since >= quietMs) {
      return true;
    }
  }
  return false;
}

function explain(errors: string[]): string {
  return errors.length ? `\npage errors:\n  ${errors.slice(-20).join('\n  ')}` : '';
}

describe('Chromium launch helper', () => {
  // Independent of the app: a blank page on 127.0.0.1 (a secure context) tells whether
  // the flags give WebGPU or take it away. If this fails, the app tests cannot pass.
  let dir: string;
  let server: RunningServer;
  beforeAll(async () => {
    dir = await mkdtemp(path.join(os.tmpdir(), 'wf-probe-'));
    await writeFile(path.join(dir, 'index.html'), '<!doctype html><title>probe</title><p>probe</p>');
    server = await startServer({ root: dir, port: 0 });
  });
  afterAll(async () => {
    await server?.close();
    if (dir) await rm(dir, { recursive: true, force: true });
  });

  it.each([
    [true, ['adapter']],
    [false, ['no-navigator-gpu', 'no-adapter']],
  ] as const)('webgpu=%s gives the expected WebGPU state', async (webgpu, expected) => {
    const browser = await launchChromium({ webgpu });
    try {
      const page = await browser.newPage();
      await page.goto(server.url);
      expect(expected).toContain(await probeWebGPU(page));
    } finally {
      await browser.close();
    }
  });
});

describe('npm start: the viewer in headless Chromium', () => {
  let server: RunningServer;

  beforeAll(async () => {
    const opts = parseServeArgs([], { ...process.env, PORT: '0' });
    // scripts/test.mjs builds once before the browser suites; build here only if it did not.
    if (!existsSync(path.join(opts.root, 'index.html'))) await build();
    server = await startServerWithFallback(opts);
  });

  afterAll(async () => {
    await server?.close();
  });

  describe('with WebGPU (SwiftShader)', () => {
    let browser: Browser;
    let page: Page;
    let errors: string[];

    beforeAll(async () => {
      browser = await launchChromium();
      page = await browser.newPage({ viewport: VIEWPORT });
      errors = collectPageErrors(page);
      await page.goto(server.url, { waitUntil: 'load' });
      try {
        await page.waitForFunction(
          () => (window as unknown as { __worldframe?: WorldframeProbe }).__worldframe?.ready === true,
          null,
          { timeout: READY_TIMEOUT_MS, polling: 100 },
        );
      } catch (err) {
        throw new Error(`window.__worldframe.ready never became true: ${(err as Error).message}${explain(errors)}`);
      }
    });

    afterAll(async () => {
      await browser?.close();
    });

    it('draws into a non-empty #view canvas', async () => {
      const canvas = await page.$('canvas#view');
      expect(canvas, '#view canvas missing').not.toBeNull();
      const box = await canvas!.boundingBox();
      expect(box?.width ?? 0).toBeGreaterThan(0);
      expect(box?.height ?? 0).toBeGreaterThan(0);
      const size = await canvas!.evaluate((c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height]);
      expect(size[0]).toBeGreaterThan(0);
      expect(size[1]).toBeGreaterThan(0);

      const shot = await canvas!.screenshot({ type: 'png' });
      const fraction = fractionDifferentFromFirstPixel(shot);
      expect(fraction, `canvas looks blank (${(fraction * 100).toFixed(2)}% of pixels differ)${explain(errors)}`).toBeGreaterThan(0.01);
      expect(await framesDrawn(page)).toBeGreaterThan(0);
    });

    it('shows fps and frame time in #stats', async () => {
      const stats = page.locator('#stats');
      await expect.poll(async () => (await stats.count()) > 0, { timeout: 10_000 }).toBe(true);
      await expect.poll(async () => (await stats.innerText()).toLowerCase(), { timeout: 10_000 }).toMatch(/fps/);
      const text = await stats.innerText();
      expect(text, `#stats text: ${JSON.stringify(text)}`).toMatch(/\d+(?:\.\d+)?\s*ms/i);
    });

    it('repaints on demand: idle draws nothing, a wheel over the canvas draws', async () => {
      // The default scene plays the demo recording; paused, nothing may move.
      await page.waitForFunction(() => (window as unknown as { __worldframe?: { robot?: { session?: unknown } } }).__worldframe?.robot?.session !== undefined, null, { timeout: READY_TIMEOUT_MS });
      await page.evaluate(() => (window as unknown as { __worldframe: { robot: { session: { pause(): void } } } }).__worldframe.robot.session.pause());
      // Loading may still cause frames after ready; the view must settle.
      expect(await waitForIdle(page, 1000, 30_000), `framesDrawn never stopped changing${explain(errors)}`).toBe(true);
      const idleStart = await framesDrawn(page);
      await page.waitForTimeout(1000);
      expect(await framesDrawn(page), 'frames were drawn with no interaction').toBe(idleStart);

      const box = (await (await page.$('canvas#view'))!.boundingBox())!;
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.wheel(0, -240);
      await expect.poll(() => framesDrawn(page), { timeout: 10_000, message: 'wheel over the canvas drew no frame' }).toBeGreaterThan(idleStart);

      // And it settles again afterwards.
      expect(await waitForIdle(page, 1000, 30_000), 'view kept drawing after the interaction ended').toBe(true);
      expect(errors.filter((e) => e.startsWith('pageerror')), explain(errors)).toEqual([]);
    });
  });

  describe('device loss on a canvas', () => {
    let browser: Browser;

    beforeAll(async () => {
      browser = await launchChromium();
    });

    afterAll(async () => {
      await browser?.close();
    });

    it('recovers from device.destroy(): the canvas draws again on a new device', async () => {
      const page = await browser.newPage({ viewport: { width: 320, height: 200 } });
      const errors = collectPageErrors(page);
      await page.goto(`${server.url}?scene=globe`, { waitUntil: 'load' });
      await page.waitForFunction(() => (window as unknown as { __worldframe?: WorldframeProbe }).__worldframe?.ready === true, null, { timeout: READY_TIMEOUT_MS });
      const generation = () => page.evaluate(() => (window as unknown as { __worldframe: { renderer: { generation: number } } }).__worldframe.renderer.generation);
      expect(await generation()).toBe(0);
      const before = await framesDrawn(page);
      await page.evaluate(() => (window as unknown as { __worldframe: { renderer: { forceDeviceLoss(): void } } }).__worldframe.renderer.forceDeviceLoss());
      await expect.poll(generation, { timeout: 20_000, message: `no recovery${explain(errors)}` }).toBe(1);
      await expect.poll(() => framesDrawn(page), { timeout: 10_000 }).toBeGreaterThan(before);
      await expect.poll(() => page.locator('#status').innerText(), { timeout: 10_000 }).toBe('');
      const shot = await (await page.$('canvas#view'))!.screenshot({ type: 'png' });
      expect(fractionDifferentFromFirstPixel(shot), 'canvas blank after recovery').toBeGreaterThan(0.05);
      await page.close();
    });
  });

  describe('pixel ratio and resize', () => {
    let browser: Browser;

    beforeAll(async () => {
      browser = await launchChromium();
    });

    afterAll(async () => {
      await browser?.close();
    });

    it('sizes the canvas by devicePixelRatio and follows the window', async () => {
      const context = await browser.newContext({ viewport: { width: 320, height: 200 }, deviceScaleFactor: 2 });
      const page = await context.newPage();
      const errors = collectPageErrors(page);
      await page.goto(`${server.url}?scene=street`, { waitUntil: 'load' });
      await page.waitForFunction(() => (window as unknown as { __worldframe?: WorldframeProbe }).__worldframe?.ready === true, null, { timeout: READY_TIMEOUT_MS });
      const size = () => page.$eval('canvas#view', (c) => [(c as HTMLCanvasElement).width, (c as HTMLCanvasElement).height]);
      expect(await size(), explain(errors)).toEqual([640, 400]);
      const before = await framesDrawn(page);
      await page.setViewportSize({ width: 400, height: 240 });
      await expect.poll(size, { timeout: 10_000 }).toEqual([800, 480]);
      await expect.poll(() => framesDrawn(page), { timeout: 10_000, message: 'no frame after the resize' }).toBeGreaterThan(before);
      await context.close();
    });
  });

  describe('without WebGPU', () => {
    let browser: Browser;

    beforeAll(async () => {
      browser = await launchChromium({ webgpu: false });
    });

    afterAll(async () => {
      await browser?.close();
    });

    it('explains that WebGPU is needed and names browsers to use', async () => {
      const page = await browser.newPage({ viewport: VIEWPORT });
      const errors = collectPageErrors(page);
      await page.goto(server.url, { waitUntil: 'load' });
      // The launch really has no WebGPU (checked on the app's own secure-context page).
      expect(['no-navigator-gpu', 'no-adapter']).toContain(await probeWebGPU(page));

      const notice = page.locator('#no-webgpu');
      try {
        await notice.waitFor({ state: 'visible', timeout: 60_000 });
      } catch (err) {
        throw new Error(`#no-webgpu never became visible: ${(err as Error).message}${explain(errors)}`);
      }
      const text = await notice.innerText();
      expect(text).toMatch(/WebGPU/);
      expect(text, `#no-webgpu should name browsers to use: ${JSON.stringify(text)}`).toMatch(/Chrome|Chromium|Edge|Firefox|Safari/);

      // Not blank: visible text, and some ink on the page (a notice can be small, hence 0.2%).
      expect((await page.locator('body').innerText()).trim().length).toBeGreaterThan(0);
      const shot = await page.screenshot({ type: 'png' });
      expect(fractionDifferentFromFirstPixel(shot), 'page looks blank').toBeGreaterThan(0.002);
      await page.close();
    });
  });
});
