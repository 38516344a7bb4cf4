import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import type { Browser, Page } from 'playwright-core';
import type { Harness, HarnessImage } from '../app/harness';
import { collectPageErrors, launchChromium } from './chromium';
import { startServer, type RunningServer } from './serve';
import { defaultDataDir, demoTilesDir, findRepoRoot } from './serve-options';

// Node side of the render harness: serves the built app, opens harness.html in headless
// Chromium and calls the page's functions. Used by `npm run render`, `npm run bench` and tests.

export interface HarnessSession {
  page: Page;
  errors: string[];
  call<K extends keyof Harness>(name: K, ...args: Harness[K] extends (...a: infer A) => unknown ? A : never): Promise<Awaited<ReturnType<Extract<Harness[K], (...a: never[]) => unknown>>>>;
  close(): Promise<void>;
}

/** `mounts` adds URL prefixes served from folders (tests' fixtures); /data/ is ../shared/data. */
export async function openHarness(opts: { dist?: string; browser?: Browser; mounts?: Record<string, string> } = {}): Promise<HarnessSession> {
  const dist = opts.dist ?? path.join(findRepoRoot(), 'dist');
  if (!existsSync(path.join(dist, 'harness.html'))) throw new Error(`${dist}/harness.html is missing: run the build first (npm run build)`);
  const data = defaultDataDir();
  const server: RunningServer = await startServer({ root: dist, port: 0, mounts: { '/demo-tiles/': demoTilesDir(), ...(data ? { '/data/': data } : {}), ...opts.mounts } });
  const ownBrowser = !opts.browser;
  const browser = opts.browser ?? (await launchChromium());
  const page = await browser.newPage();
  const errors = collectPageErrors(page);
  try {
    await page.goto(`${server.url}harness.html`);
    await page.waitForFunction(() => (window as unknown as { __harness?: { ready: boolean } }).__harness?.ready === true, null, { timeout: 60_000 });
  } catch (err) {
    await page.close();
    if (ownBrowser) await browser.close();
    await server.close();
    throw new Error(`the render harness did not start: ${(err as Error).message}\n${errors.join('\n')}`);
  }
  return {
    page,
    errors,
    call: (name, ...args) =>
      page.evaluate(
        ([n, a]) => ((window as unknown as { __harness: Record<string, (...x: unknown[]) => unknown> }).__harness[n as string](...(a as unknown[]))),
        [name, args] as const,
      ) as never,
    close: async () => {
      await page.close();
      if (ownBrowser) await browser.close();
      await server.close();
    },
  };
}

export function imageToPng(img: HarnessImage): PNG {
  const png = new PNG({ width: img.width, height: img.height });
  Buffer.from(img.rgba, 'base64').copy(png.data);
  return png;
}

export function writePng(file: string, png: PNG): void {
  mkdirSync(path.dirname(path.resolve(file)), { recursive: true });
  writeFileSync(file, PNG.sync.write(png));
}
