// Debian's headless Chromium driven by playwright-core, with WebGPU on SwiftShader (or with
// WebGPU turned off): shared by the render CLI, the browser benchmarks and the browser tests.

import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';
import type { Browser, LaunchOptions, Page } from 'playwright-core';

export const CHROMIUM_PATH = '/usr/bin/chromium';

/** Flags that turn WebGPU on, on SwiftShader's Vulkan (no GPU needed). */
export const WEBGPU_FLAGS: readonly string[] = [
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  '--use-vulkan=swiftshader',
  '--use-webgpu-adapter=swiftshader',
];

/** Flags used in every launch: software GL, no sandbox (containers), no background traffic. */
export const COMMON_FLAGS: readonly string[] = [
  '--use-angle=swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

/** Flags that make sure WebGPU is off (navigator.gpu absent or no adapter). */
export const NO_WEBGPU_FLAGS: readonly string[] = [
  '--disable-features=WebGPU',
  '--disable-blink-features=WebGPU',
  '--disable-unsafe-webgpu',
];

/** The full flag list of a WebGPU launch, in the order given to Chromium. */
export const CHROMIUM_FLAGS: readonly string[] = [...WEBGPU_FLAGS, ...COMMON_FLAGS];

/**
 * Chromium keeps only the last --enable-features / --disable-features switch, so
 * repeated ones are merged into one each (Playwright's own defaults come earlier on
 * the command line and are replaced by ours when we pass one).
 */
export function mergeFeatureSwitches(args: readonly string[]): string[] {
  const merged = new Map<string, string[]>();
  const out: string[] = [];
  for (const arg of args) {
    const m = /^(--(?:enable|disable)-(?:blink-)?features)=(.*)$/.exec(arg);
    if (!m) {
      out.push(arg);
      continue;
    }
    if (!merged.has(m[1])) {
      merged.set(m[1], []);
      out.push(m[1]); // placeholder, filled below
    }
    merged.get(m[1])!.push(...m[2].split(',').filter(Boolean));
  }
  return out.map((a) => (merged.has(a) ? `${a}=${[...new Set(merged.get(a))].join(',')}` : a));
}

/** The argument list of a launch. */
export function chromiumArgs({ webgpu = true, extraArgs = [] }: { webgpu?: boolean; extraArgs?: readonly string[] } = {}): string[] {
  return mergeFeatureSwitches(webgpu ? [...CHROMIUM_FLAGS, ...extraArgs] : [...COMMON_FLAGS, ...NO_WEBGPU_FLAGS, ...extraArgs]);
}

export interface LaunchChromiumOptions extends Omit<LaunchOptions, 'executablePath' | 'args'> {
  /** WebGPU on SwiftShader (default) or WebGPU disabled. */
  webgpu?: boolean;
  /** More Chromium flags, appended after ours. */
  extraArgs?: readonly string[];
}

/** Launches Debian's headless Chromium with WebGPU on SwiftShader, or with WebGPU disabled. */
export async function launchChromium({ webgpu = true, extraArgs = [], ...options }: LaunchChromiumOptions = {}): Promise<Browser> {
  if (!existsSync(CHROMIUM_PATH)) {
    throw new Error(`${CHROMIUM_PATH} not found: run "npm test" (it installs Debian's chromium) or apt-get install chromium`);
  }
  return chromium.launch({
    headless: true,
    timeout: 60_000,
    ...options,
    executablePath: CHROMIUM_PATH,
    args: chromiumArgs({ webgpu, extraArgs }),
  });
}

/** Collects console errors and uncaught page errors, for failure messages. */
export function collectPageErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(`console.error: ${msg.text()}`);
  });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
  page.on('requestfailed', (req) => errors.push(`requestfailed: ${req.url()} ${req.failure()?.errorText ?? ''}`));
  return errors;
}

/** What the page reports about WebGPU: no navigator.gpu, no adapter, or an adapter. */
export function probeWebGPU(page: Page): Promise<'no-navigator-gpu' | 'no-adapter' | 'adapter'> {
  return page.evaluate(async () => {
    const gpu = (navigator as Navigator & { gpu?: GPU }).gpu;
    if (!gpu) return 'no-navigator-gpu' as const;
    try {
      return (await gpu.requestAdapter()) ? ('adapter' as const) : ('no-adapter' as const);
    } catch {
      return 'no-adapter' as const;
    }
  });
}
