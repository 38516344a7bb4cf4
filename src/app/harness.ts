import { liveResourceCounts } from '../engine/gpu/resources';
import { Renderer, type RendererOptions } from '../engine/renderer';
import type { Tonemap } from '../engine/present/tonemap';
import { ROBOT_LOOK, type LookPatch } from '../engine/look/look';
import { runBenchmark, type BenchResult } from '../scenes/bench-runner';
import { eyeAltitude, type GlobeView } from '../core/camera';
import { globeViewFromOrbit } from '../core/globe-camera/index';
import { median } from '../engine/frame/frame-stats';
import { TilesLayer } from '../layers/tiles/tiles-layer';
import { createSceneRenderer } from '../scenes/mount';
import type { TilesetSource } from '../sources/tiles/tileset-source';
import type { SceneParams } from '../scenes/scene-types';

// The render harness page: what the render CLI, the render tests and the browser benchmarks
// call through Playwright. Every entry point uses the public engine API only.

export interface HarnessRenderRequest {
  scene: string;
  params?: SceneParams;
  width: number;
  height: number;
  tonemap?: Tonemap;
  exposure?: number;
  /** 'robot' (the robotics defaults: SSAO, EDL, saturation) or a partial look. */
  look?: 'robot' | LookPatch;
  /** Longest wait for streamed data before the pixels are read (ms). */
  settleMs?: number;
}

export interface HarnessImage {
  width: number;
  height: number;
  /** RGBA8 rows, base64. */
  rgba: string;
}

function toBase64(bytes: Uint8Array): string {
  let s = '';
  const chunk = 0x8000;
  for (let i = 0; i < bytes.length; i += chunk) s += String.fromCharCode(...bytes.subarray(i, i + chunk));
  return btoa(s);
}

function overrides(req: HarnessRenderRequest): Partial<RendererOptions> {
  return {
    ...(req.tonemap ? { tonemap: req.tonemap } : {}), ...(req.exposure !== undefined ? { exposure: req.exposure } : {}),
    ...(req.look ? { look: req.look === 'robot' ? ROBOT_LOOK : req.look } : {}),
  };
}

/** Errors the renderer reported so far (also those raised while the scene was being built). */
function errorsOf(r: Renderer): string[] {
  return r.errors.map((e) => `${e.source}: ${e.message}`);
}

async function render(req: HarnessRenderRequest): Promise<HarnessImage & { errors: string[]; credits: string[] }> {
  const r = await createSceneRenderer({ width: req.width, height: req.height }, req.scene, req.params, overrides(req));
  try {
    const settled = await r.settle(req.settleMs ?? 30_000);
    const px = await r.readPixels();
    const errors = errorsOf(r);
    if (!settled) errors.push('harness: the view did not settle (data still loading)');
    return { width: px.width, height: px.height, rgba: toBase64(px.data), errors, credits: r.credits };
  } finally {
    r.dispose();
  }
}

/** Creates and disposes `count` renderers (canvases and headless, own and shared devices). */
async function lifecycle(count: number) {
  const baseline = liveResourceCounts();
  const shared = await Renderer.create({ width: 8, height: 8 });
  const sharedDevice = shared.device!;
  await shared.renderNow();
  const afterShared = liveResourceCounts();
  const renderers: Renderer[] = [];
  const canvases: HTMLCanvasElement[] = [];
  for (let i = 0; i < count; i++) {
    let target: HTMLCanvasElement | { width: number; height: number } = { width: 64, height: 48 };
    if (i % 2 === 0) {
      const c = document.createElement('canvas');
      c.style.width = '64px';
      c.style.height = '48px';
      document.body.append(c);
      canvases.push(c);
      target = c;
    }
    const r = await createSceneRenderer(target, i % 3 === 0 ? 'street' : 'globe', {}, i % 4 === 1 ? { device: sharedDevice } : {});
    await r.renderNow();
    renderers.push(r);
  }
  const peak = liveResourceCounts();
  for (const r of renderers) r.dispose();
  for (const c of canvases) c.remove();
  const afterDispose = liveResourceCounts();
  // Renderers given a device never destroy it: the lender's device still works.
  const sharedDeviceStillUsable = await deviceUsable(sharedDevice);
  shared.dispose();
  const end = liveResourceCounts();
  return { baseline, afterShared, peak, afterDispose, end, sharedDeviceStillUsable };
}

async function deviceUsable(device: GPUDevice): Promise<boolean> {
  try {
    device.pushErrorScope('validation');
    device.createBuffer({ size: 4, usage: GPUBufferUsage.COPY_DST }).destroy();
    return (await device.popErrorScope()) === null;
  } catch {
    return false;
  }
}

/** Renders, forces device.destroy(), waits for recovery, renders again. */
async function deviceLoss(req: HarnessRenderRequest) {
  const r = await createSceneRenderer({ width: req.width, height: req.height }, req.scene, req.params, overrides(req));
  const events: string[] = [];
  r.events.on('device-lost', (e) => events.push(`lost:${e.reason}`));
  const restored = new Promise<void>((resolve) => r.events.on('device-restored', () => (events.push('restored'), resolve())));
  try {
    await r.settle(req.settleMs ?? 30_000);
    const before = await r.readPixels();
    const generationBefore = r.generation;
    r.forceDeviceLoss();
    await Promise.race([restored, new Promise((_, rej) => setTimeout(() => rej(new Error('no device-restored within 20 s')), 20_000))]);
    await r.settle(req.settleMs ?? 30_000);
    const after = await r.readPixels();
    return {
      events,
      generationBefore,
      generationAfter: r.generation,
      before: { width: before.width, height: before.height, rgba: toBase64(before.data) },
      after: { width: after.width, height: after.height, rgba: toBase64(after.data) },
    };
  } finally {
    r.dispose();
  }
}

async function bench(req: HarnessRenderRequest & { frames: number; warmup: number }): Promise<BenchResult> {
  const r = await createSceneRenderer({ width: req.width, height: req.height }, req.scene, req.params, overrides(req));
  try {
    return await runBenchmark(r, { frames: req.frames, warmup: req.warmup });
  } finally {
    r.dispose();
  }
}

async function webgpuInfo() {
  const adapter = await navigator.gpu?.requestAdapter();
  return { available: !!adapter, features: adapter ? [...adapter.features] : [], info: adapter?.info ? { ...summarize(adapter.info) } : null };
}

function summarize(i: GPUAdapterInfo) {
  return { vendor: i.vendor, architecture: i.architecture, device: i.device, description: i.description };
}

/** Renders a scene until it settles and reports what its layers say about themselves. */
async function inspect(req: HarnessRenderRequest) {
  const r = await createSceneRenderer({ width: req.width, height: req.height }, req.scene, req.params, overrides(req));
  try {
    const settled = await r.settle(req.settleMs ?? 30_000);
    const layers = r.layers.map((l) => ({ id: l.id, stats: (l as { stats?: unknown }).stats ?? null, busy: l.busy?.() ?? false }));
    return { settled, layers, errors: errorsOf(r), frames: r.stats.frames, groundUnderEye: r.groundUnderEye, eyeAltitude: eyeAltitude(r.cameraMatrices) };
  } finally {
    r.dispose();
  }
}

export interface FlightRequest extends HarnessRenderRequest {
  /** Key views; the flight interpolates between them (range geometrically). */
  path: GlobeView[];
  framesPerLeg: number;
}

function lerpView(a: GlobeView, b: GlobeView, t: number): GlobeView {
  const s = t * t * (3 - 2 * t);
  const mix = (x: number, y: number) => x + (y - x) * s;
  let dh = b.heading - a.heading;
  if (dh > 180) dh -= 360;
  if (dh < -180) dh += 360;
  return {
    lat: mix(a.lat, b.lat), lng: mix(a.lng, b.lng), altitude: mix(a.altitude, b.altitude),
    range: a.range * (b.range / a.range) ** s, heading: a.heading + dh * s, tilt: mix(a.tilt, b.tilt),
  };
}

/**
 * Flies a scripted path through a tiles scene and reports what streaming did: peak cached
 * bytes against the budget, how every request ended, GPU errors (a tile drawn from a freed
 * buffer would be one), and frame timings while flying.
 */
async function fly(req: FlightRequest) {
  const t0 = performance.now();
  const r = await createSceneRenderer({ width: req.width, height: req.height }, req.scene, req.params, overrides(req));
  try {
    const tiles = r.layers.find((l): l is TilesLayer => l instanceof TilesLayer);
    if (!tiles) throw new Error(`scene ${req.scene} has no tiles layer`);
    r.setCamera({ globe: req.path[0] });
    const firstSettled = await r.settle(req.settleMs ?? 120_000);
    const firstFullFrameMs = performance.now() - t0;
    const stream = tiles.stream as TilesetSource;
    const wall: number[] = [];
    const cpu: number[] = [];
    let maxBytes = 0;
    for (let leg = 0; leg + 1 < req.path.length; leg++) {
      for (let f = 1; f <= req.framesPerLeg; f++) {
        r.setCamera({ globe: lerpView(req.path[leg], req.path[leg + 1], f / req.framesPerLeg) });
        const s = performance.now();
        await r.renderNow();
        wall.push(performance.now() - s);
        cpu.push(r.lastFrame.cpuMs);
        maxBytes = Math.max(maxBytes, stream.memoryBytes);
      }
    }
    const endSettled = await r.settle(req.settleMs ?? 120_000);
    const gpu = r.recentGpuMs(wall.length);
    return {
      firstSettled, endSettled, firstFullFrameMs,
      frames: wall.length,
      frameMs: median(wall), cpuMs: median(cpu), gpuMs: gpu.length ? median(gpu) : null,
      maxBytes, peakBytes: stream.peakMemoryBytes, counts: { ...stream.counts },
      uploads: tiles.stats.uploads, uploadMs: tiles.stats.uploadMs,
      errors: errorsOf(r), adapter: r.adapterLabel,
    };
  } finally {
    r.dispose();
  }
}

/** flyTo() through the public API: lands exactly on its target; a setCamera() interrupts it. */
async function flyToCheck(target: GlobeView) {
  const r = await createSceneRenderer({ width: 64, height: 40 }, 'street', {});
  try {
    const landed = await r.flyTo(target, { durationMs: 300 });
    const cam = r.camera;
    const final = 'orbit' in cam ? globeViewFromOrbit(cam.orbit) : null;
    const interrupted = r.flyTo({ ...target, range: target.range * 10 }, { durationMs: 5000 });
    r.setCamera({ globe: target });
    return { landed, final, interruptedResult: await interrupted, frames: r.stats.frames };
  } finally {
    r.dispose();
  }
}

const harness = { render, inspect, fly, flyToCheck, lifecycle, deviceLoss, bench, webgpuInfo, ready: true };
export type Harness = typeof harness;
(window as unknown as { __harness: Harness }).__harness = harness;
