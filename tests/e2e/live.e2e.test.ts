// The live path for real: a Foxglove WebSocket server (@foxglove/ws-protocol, tests' own
// replay of the demo recording) on loopback, the viewer connected with ?ws=. It subscribes,
// receives and places the robot; the server restarts with its clock set back, and the viewer
// reconnects and resets instead of freezing TF; a burst leaves its queues bounded.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { build } from '../../scripts/lib/setup.mjs';
import { LiveReplayServer } from '../../src/cli/live-replay';
import type { RunningServer } from '../../src/cli/serve';
import { parseServeArgs, startServerWithFallback } from '../../src/cli/serve-options';
import { openMcap } from '../../src/sources/mcap/index';
import { ecefToGeodetic } from '../../src/core/wgs84';
import type { McapRecording } from '../../src/sources/mcap/types';
import { collectPageErrors, launchChromium } from '../support/browser';

const RECORDING = path.resolve('assets/generated/demo-recording/helsinki-drive.cdr.mcap');

type Probe = { __worldframe: { robot: { live?: LiveProbe } } };
interface LiveProbe {
  timeNs: bigint | undefined;
  view: { world?: unknown };
  frameEcef(frame: string): [number, number, number] | undefined;
  client: { state: string; stats(): { received: number; dropped: number; resets: number; queued: number; connects: number } };
}

describe('live Foxglove WebSocket in the viewer', () => {
  let web: RunningServer;
  let replay: LiveReplayServer;
  let recording: McapRecording;
  let browser: Browser;
  let page: Page;
  let errors: string[];

  const live = () => page.evaluate(() => {
    const l = (window as unknown as Probe).__worldframe.robot.live;
    if (!l) return undefined;
    return { ...l.client.stats(), state: l.client.state, t: String(l.timeNs ?? ''), anchored: l.view.world !== undefined, base: l.frameEcef('base_link') };
  });

  beforeAll(async () => {
    const opts = parseServeArgs([], { ...process.env, PORT: '0' });
    if (!existsSync(path.join(opts.root, 'index.html')) || !existsSync(RECORDING)) await build();
    web = await startServerWithFallback(opts);
    recording = await openMcap(new Uint8Array(await readFile(RECORDING)));
    replay = await LiveReplayServer.start({ recording, speed: 2 });
    browser = await launchChromium();
    page = await browser.newPage({ viewport: { width: 320, height: 200 } });
    errors = collectPageErrors(page);
    await page.goto(`${web.url}?scene=globe&ws=${encodeURIComponent(replay.url)}`, { waitUntil: 'load' });
  });

  afterAll(async () => {
    await browser?.close();
    await replay?.stop();
    await web?.close();
  });

  it('subscribes, receives, and places the robot from the stream\'s GNSS', async () => {
    await expect.poll(async () => (await live())?.state, { timeout: 60_000 }).toBe('connected');
    await expect.poll(async () => (await live())?.received ?? 0, { timeout: 60_000 }).toBeGreaterThan(200);
    await expect.poll(async () => (await live())?.anchored, { timeout: 30_000 }).toBe(true);
    const s = (await live())!;
    expect(s.base, 'base_link not placed').toBeDefined();
    // On the Helsinki street the recording drives, at street level
    const g = ecefToGeodetic(...s.base!);
    expect(g.lat).toBeGreaterThan(60.168);
    expect(g.lat).toBeLessThan(60.172);
    expect(g.lon).toBeGreaterThan(24.944);
    expect(g.lon).toBeLessThan(24.952);
    expect(Math.abs(g.height - 25.7)).toBeLessThan(1);
    expect(await page.locator('#live-info').innerText()).toMatch(/connected · \d+ received/);
  });

  it('survives a server restart with time going back: reconnects, resets, receives again', async () => {
    const before = (await live())!;
    const port = replay.port;
    await replay.stop();
    await expect.poll(async () => (await live())?.state, { timeout: 20_000 }).toBe('reconnecting');
    // Replaying from the start again: time goes back by everything played so far.
    expect(BigInt(before.t) - recording.timeRange!.startNs).toBeGreaterThan(1_500_000_000n);
    replay = await LiveReplayServer.start({ recording, port, speed: 2 });
    await expect.poll(async () => (await live())?.state, { timeout: 30_000 }).toBe('connected');
    await expect.poll(async () => (await live())?.resets ?? 0, { timeout: 30_000 }).toBeGreaterThan(before.resets);
    await expect.poll(async () => (await live())?.received ?? 0, { timeout: 30_000 }).toBeGreaterThan(before.received + 100);
    const after = (await live())!;
    expect(BigInt(after.t)).toBeLessThan(BigInt(before.t)); // the new, earlier timeline is current
    await expect.poll(async () => (await live())?.anchored, { timeout: 30_000 }).toBe(true);
    expect((await live())!.base).toBeDefined();
  });

  it('a burst as fast as possible keeps the queues bounded', async () => {
    const port = replay.port;
    await replay.stop();
    replay = await LiveReplayServer.start({ recording, port, speed: Infinity });
    await expect.poll(async () => (await live())?.received ?? 0, { timeout: 60_000 }).toBeGreaterThan(4000);
    const s = (await live())!;
    // 12 topics × 500 messages is the cap; a drained viewer holds far less
    expect(s.queued).toBeLessThanOrEqual(12 * 500);
    expect(errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  });
});
