// npm start's default: the demo recording over the Helsinki tiles. Plays, seeks back and
// forth, and the robot's TF frames sit where the recording says, checked through the public
// API (window.__worldframe.robot.session) against values read from the file here in Node:
// the antenna frame on its GNSS fix, and base_link composed by hand from map→odom→base_link
// and the recorded map origin.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { build } from '../../scripts/lib/setup.mjs';
import type { RunningServer } from '../../src/cli/serve';
import { parseServeArgs, startServerWithFallback } from '../../src/cli/serve-options';
import { enuToEcefMatrix } from '../../src/core/enu';
import { geodeticToEcef } from '../../src/core/wgs84';
import { collectPageErrors, launchChromium } from '../support/browser';
import { composeRigid, decodeAll, ofKind, type Rigid } from '../support/demo-recording';

const RECORDING = path.resolve('assets/generated/demo-recording/helsinki-drive.cdr.mcap');
const S = 1_000_000_000n;

type Probe = { __worldframe: { framesDrawn: number; robot: { session?: Session } } };
interface Session {
  player: { timeNs: bigint; clock: { startNs: bigint; playing: boolean } };
  world?: { from: string; fixedFrame: string };
  data: { topics: unknown[] };
  play(): void; pause(): void; seek(t: bigint): Promise<void>;
  frameEcef(frame: string, t?: bigint): [number, number, number] | undefined;
}

/** Zero-order hold: the last sample at or before t. */
function holdAt<T extends { stamp: bigint }>(list: T[], t: bigint): T {
  let best = list[0];
  for (const x of list) if (x.stamp <= t) best = x;
  return best;
}

describe('npm start opens the demo recording over Helsinki', () => {
  let server: RunningServer;
  let browser: Browser;
  let page: Page;
  let errors: string[];
  let ref: {
    startNs: bigint;
    fixes: { stamp: bigint; ecef: number[] }[];
    mapOdom: { stamp: bigint; rigid: Rigid }[];
    odomBase: { stamp: bigint; rigid: Rigid }[];
    ecefFromMap: Float64Array;
  };

  beforeAll(async () => {
    const opts = parseServeArgs([], { ...process.env, PORT: '0' });
    if (!existsSync(path.join(opts.root, 'index.html')) || !existsSync(RECORDING)) await build();
    server = await startServerWithFallback(opts);

    const { messages } = await decodeAll(new Uint8Array(await readFile(RECORDING)));
    const rigid = (tr: { translation: { x: number; y: number; z: number }; rotation: { x: number; y: number; z: number; w: number } }): Rigid => ({
      t: [tr.translation.x, tr.translation.y, tr.translation.z], q: [tr.rotation.x, tr.rotation.y, tr.rotation.z, tr.rotation.w],
    });
    const tf = ofKind(messages, '/tf', 'frame-transforms').flatMap((m) => m.transforms);
    const origin = { lat: 60.1699, lng: 24.9469, altitude: 25.7 }; // the recording's worldframe.map_origin, yaw 0
    ref = {
      startNs: messages.reduce((a, m) => (m.logTime < a ? m.logTime : a), messages[0].logTime),
      fixes: ofKind(messages, '/gnss', 'gnss-fix').map((f) => ({ stamp: f.stamp, ecef: [...geodeticToEcef(f.latitude, f.longitude, f.altitude)] })),
      mapOdom: tf.filter((t) => t.parentFrameId === 'map' && t.childFrameId === 'odom').map((t) => ({ stamp: t.stamp, rigid: rigid(t) })),
      odomBase: tf.filter((t) => t.parentFrameId === 'odom' && t.childFrameId === 'base_link').map((t) => ({ stamp: t.stamp, rigid: rigid(t) })),
      ecefFromMap: enuToEcefMatrix(origin.lat, origin.lng, origin.altitude),
    };

    browser = await launchChromium();
    page = await browser.newPage({ viewport: { width: 480, height: 320 } });
    errors = collectPageErrors(page);
    await page.goto(server.url, { waitUntil: 'load' });
    await page.waitForFunction(() => (window as unknown as Probe).__worldframe?.robot?.session !== undefined, null, { timeout: 120_000 });
  });

  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });

  const at = (tNs: bigint, frame: string) => page.evaluate(async ([t, f]) => {
    const s = (window as unknown as Probe).__worldframe.robot.session!;
    s.pause();
    await s.seek(BigInt(t));
    return { t: String(s.player.timeNs), p: s.frameEcef(f) };
  }, [String(tNs), frame] as const);

  const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

  it('opens with its topics listed, anchored from GNSS, and plays', async () => {
    const info = await page.evaluate(() => {
      const s = (window as unknown as Probe).__worldframe.robot.session!;
      return { from: s.world?.from, fixed: s.world?.fixedFrame, topics: s.data.topics.length, playing: s.player.clock.playing, t: String(s.player.timeNs) };
    });
    expect(info).toMatchObject({ from: 'gnss', fixed: 'map', topics: 12, playing: true });
    expect(await page.locator('#topics tbody tr').count()).toBe(12);
    await expect.poll(() => page.evaluate(() => String((window as unknown as Probe).__worldframe.robot.session!.player.timeNs)), { timeout: 20_000 })
      .not.toBe(info.t);
    await expect.poll(() => page.locator('#time').innerText()).toMatch(/\/ 39\.98 s$/);
  });

  it('the antenna frame sits on its GNSS fix after seeking back and forth', async () => {
    for (const sec of [30, 5, 22]) {
      const fix = ref.fixes.find((f) => f.stamp >= ref.startNs + BigInt(sec) * S)!;
      const r = await at(fix.stamp, 'gnss_link');
      expect(BigInt(r.t)).toBe(fix.stamp);
      expect(r.p, `gnss_link unplaced at ${sec} s`).toBeDefined();
      expect(dist(r.p!, fix.ecef), `gnss_link vs fix at ${sec} s`).toBeLessThan(0.02);
    }
  });

  it('base_link is map→odom→base_link at the playhead, placed through the recorded map origin', async () => {
    for (const sec of [12, 3, 35]) {
      const t = ref.startNs + BigInt(sec) * S + 123_000_000n;
      const r = await at(t, 'base_link');
      const local = composeRigid(holdAt(ref.mapOdom, t).rigid, holdAt(ref.odomBase, t).rigid).t;
      const m = ref.ecefFromMap;
      const want = [0, 1, 2].map((i) => m[i] * local[0] + m[4 + i] * local[1] + m[8 + i] * local[2] + m[12 + i]);
      expect(dist(r.p!, want), `base_link at ${sec}.123 s`).toBeLessThan(0.02);
    }
  });

  it('paused, the view draws nothing', async () => {
    await page.evaluate(() => (window as unknown as Probe).__worldframe.robot.session!.pause());
    // Let what is still arriving (tiles, a colour-range readback) land: wait for 1.5 s without a frame.
    const frames = () => page.evaluate(() => (window as unknown as Probe).__worldframe.framesDrawn);
    let last = await frames(), since = Date.now();
    for (const end = Date.now() + 30_000; Date.now() < end && Date.now() - since < 1500;) {
      await page.waitForTimeout(100);
      const now = await frames();
      if (now !== last) { last = now; since = Date.now(); }
    }
    const n = await frames();
    await page.waitForTimeout(1000);
    expect(await page.evaluate(() => (window as unknown as Probe).__worldframe.framesDrawn)).toBe(n);
    expect(errors.filter((e) => e.startsWith('pageerror'))).toEqual([]);
  });
});
