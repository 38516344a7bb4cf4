import tgpu, { type TgpuRoot } from 'typegpu';
import {
  cameraFromGlobeView, cameraFromLookAt, createCameraMatrices,
  type CameraMatrices, type GlobeView, type LookAtView,
} from '../core/camera';
import { type OrbitState, cameraFromOrbit, orbitFromGlobeView } from '../core/globe-camera/index';
import { CameraFlight } from './camera-flight';
import { redactSecrets } from '../core/redact';
import { Emitter } from './events';
import { FrameGraph, type PassName, type PassHook } from './frame/frame-graph';
import { frameMatrixHelpers, type FrameInfo } from './frame/frame-info';
import { CanvasOutput, TextureOutput, type Output } from './frame/output';
import { createSceneTarget, releaseSceneTarget, scenePassDescriptor, type SceneTarget } from './frame/scene-target';
import { acquireDevice, adapterLabel, adoptDevice, type AcquiredDevice } from './gpu/device';
import { GpuTimer } from './gpu/gpu-timer';
import { MipmapGenerator } from './gpu/mipmaps';
import { HeightProbe } from './probe/height-probe';
import { ReadbackBelt, type Pixels } from './gpu/readback';
import { ResourceRegistry } from './gpu/resources';
import { fitCanvas } from './canvas/fit-canvas';
import { attachPointerControls } from './canvas/pointer-controls';
import type { Layer, LayerContext } from './layer';
import { PresentPass } from './present/present-pass';
import type { Tonemap } from './present/tonemap';
import { GLOBE_LOOK, mergeLook, type Look, type LookPatch } from './look/look';
import { SsaoPass } from './look/ssao-pass';
import { FrameStatsTracker, type FrameStats } from './frame/frame-stats';

export type RenderTarget = HTMLCanvasElement | OffscreenCanvas | { width: number; height: number };
/** `orbit` is the globe camera's own state (what the pointer controls set); `globe` converts to it. */
export type CameraSpec = { globe: GlobeView } | { lookAt: LookAtView } | { orbit: OrbitState };

export interface RendererOptions {
  /** Share a device between renderers; otherwise each asks navigator.gpu for its own. */
  device?: GPUDevice;
  tonemap?: Tonemap;
  exposure?: number;
  /** AO, eye-dome lighting, saturation (and tonemap/exposure, which the two above override). */
  look?: LookPatch;
  /** Background colour in display sRGB (0..1); presented exactly, never tonemapped. */
  background?: readonly [number, number, number];
  /** Canvas pixels per CSS pixel (default: devicePixelRatio for a canvas, 1 headless). */
  pixelRatio?: number;
  camera?: CameraSpec;
  /** Vertical field of view, degrees. */
  fovY?: number;
  /** Fixed near/far instead of the adaptive ones (tests, benchmarks). */
  nearFar?: { near: number; far: number };
  /** Pointer controls on a canvas (default true). */
  controls?: boolean;
}

export interface RendererStats extends FrameStats {
  adapter: string;
  gpuTiming: boolean;
  width: number;
  height: number;
  layers: Record<string, unknown>;
  credits: string[];
  busy: boolean;
}

export interface RendererEvents extends Record<string, unknown> {
  frame: FrameStats;
  'camera-change': CameraSpec;
  'device-lost': { reason: string; message: string };
  'device-restored': { generation: number };
  error: { source: string; message: string };
  resize: { width: number; height: number };
}

const isCanvas = (t: RenderTarget): t is HTMLCanvasElement | OffscreenCanvas =>
  typeof (t as HTMLCanvasElement).getContext === 'function';

const srgbToLinear = (c: number) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

const schedule: (fn: () => void) => void =
  typeof requestAnimationFrame === 'function' ? (fn) => requestAnimationFrame(() => fn()) : (fn) => setTimeout(fn, 0);

interface Gpu {
  acquired: AcquiredDevice;
  root: TgpuRoot;
  /** Engine-owned objects of this device generation. */
  resources: ResourceRegistry;
  present: PresentPass;
  ssao: SsaoPass;
  timer: GpuTimer | undefined;
  readback: ReadbackBelt;
  mipmaps: MipmapGenerator;
  probe: { probe: HeightProbe; helpers: Pick<FrameInfo, 'clipFromCentre' | 'clipFromLocal'> } | undefined;
  target: SceneTarget | undefined;
}

export class Renderer {
  readonly events = new Emitter<RendererEvents>();
  readonly #graph = new FrameGraph();
  /** Listeners and other instance-lifetime resources (not tied to a device). */
  readonly #instance = new ResourceRegistry();
  readonly #layers = new Map<Layer, ResourceRegistry>();
  readonly #output: Output;
  readonly #camera: CameraMatrices = createCameraMatrices();
  readonly #stats = new FrameStatsTracker();
  readonly #errors: Array<{ source: string; message: string }> = [];
  readonly #startMs = performance.now();
  readonly #matrixHelpers = frameMatrixHelpers(this.#camera);
  #gpu: Gpu | undefined;
  #cameraSpec: CameraSpec;
  #look: Look;
  #background: [number, number, number];
  #scheduled = false;
  #disposed = false;
  #generation = 0;
  #frameIndex = 0;
  #pixelRatio: number;
  readonly #fovY: number;
  readonly #nearFar: { near: number; far: number } | undefined;

  private constructor(target: RenderTarget, readonly options: RendererOptions) {
    this.#output = isCanvas(target) ? new CanvasOutput(target) : new TextureOutput(target.width, target.height);
    this.#cameraSpec = options.camera ?? { globe: { lat: 20, lng: 0, altitude: 0, range: 2.2e7, heading: 0, tilt: 0 } };
    this.#look = mergeLook(mergeLook(GLOBE_LOOK, options.look ?? {}), { tonemap: options.tonemap, exposure: options.exposure });
    const bg = options.background ?? [0.02, 0.02, 0.03];
    this.#background = [srgbToLinear(bg[0]), srgbToLinear(bg[1]), srgbToLinear(bg[2])];
    this.#fovY = options.fovY ?? 45;
    this.#nearFar = options.nearFar;
    this.#pixelRatio = options.pixelRatio ?? (isCanvas(target) && typeof devicePixelRatio === 'number' ? devicePixelRatio : 1);
  }

  /** Creates a renderer over a canvas or a headless size; rejects with WebGPUUnavailableError. */
  static async create(target: RenderTarget, options: RendererOptions = {}): Promise<Renderer> {
    const r = new Renderer(target, options);
    const acquired = options.device ? adoptDevice(options.device) : await acquireDevice();
    r.#initGpu(acquired);
    if (typeof HTMLCanvasElement !== 'undefined' && target instanceof HTMLCanvasElement) r.#attachCanvas(target);
    r.requestRender();
    return r;
  }

  // ---- state -------------------------------------------------------------------------------

  get device(): GPUDevice | undefined {
    return this.#gpu?.acquired.device;
  }
  get adapterLabel(): string {
    return this.#gpu ? adapterLabel(this.#gpu.acquired.adapter) : 'no device';
  }
  get hasGpuTiming(): boolean {
    return !!this.#gpu?.timer;
  }
  get generation(): number {
    return this.#generation;
  }
  get stats(): FrameStats {
    return this.#stats.snapshot();
  }
  get lastFrame(): { cpuMs: number } {
    return { cpuMs: this.#stats.lastCpuMs };
  }
  /** GPU times (ms) of up to the last `n` frames that had timestamps. */
  recentGpuMs(n: number): number[] {
    return this.#stats.recentGpu(n);
  }
  get camera(): CameraSpec {
    return this.#cameraSpec;
  }
  get cameraMatrices(): Readonly<CameraMatrices> {
    return this.#camera;
  }
  get size(): { width: number; height: number } {
    return { width: this.#output.width, height: this.#output.height };
  }
  get tonemap(): Tonemap {
    return this.#look.tonemap;
  }
  get exposure(): number {
    return this.#look.exposure;
  }
  get look(): Readonly<Look> {
    return this.#look;
  }
  get disposed(): boolean {
    return this.#disposed;
  }

  /**
   * Flies the camera along a smooth arc to a view (GlobeView or orbit state) and resolves when it
   * lands exactly there; a later setCamera() or flyTo() interrupts it (resolving false).
   */
  flyTo(target: GlobeView | OrbitState, opts: { durationMs?: number } = {}): Promise<boolean> {
    const to = 'lat' in target ? orbitFromGlobeView(target) : target;
    const from = this.#orbitNow();
    if (!from || this.#disposed) {
      this.setCamera({ orbit: to });
      return Promise.resolve(true);
    }
    return this.#flight.start(from, to, (s) => this.#setCameraInternal({ orbit: s }), opts.durationMs);
  }

  readonly #flight = new CameraFlight(schedule);

  #orbitNow(): OrbitState | undefined {
    const c = this.#cameraSpec;
    if ('orbit' in c) return c.orbit;
    if ('globe' in c) return orbitFromGlobeView(c.globe);
    return undefined;
  }

  setCamera(spec: CameraSpec): void {
    this.#flight.cancel();
    this.#setCameraInternal(spec);
  }

  #setCameraInternal(spec: CameraSpec): void {
    this.#cameraSpec = spec;
    this.events.emit('camera-change', spec);
    this.requestRender();
  }

  setTonemap(t: Tonemap): void {
    this.setLook({ tonemap: t });
  }

  setExposure(e: number): void {
    this.setLook({ exposure: e });
  }

  /** Changes part of the look (AO, EDL, saturation, tonemap, exposure); numbers are clamped. */
  setLook(patch: LookPatch): void {
    this.#look = mergeLook(this.#look, patch);
    this.requestRender();
  }

  /** Resizes in CSS pixels (scaled by the pixel ratio) for a canvas, in pixels headless. */
  resize(width: number, height: number, pixelRatio = this.#pixelRatio): void {
    this.#pixelRatio = pixelRatio;
    const w = Math.max(1, Math.round(width * (this.#output instanceof CanvasOutput ? pixelRatio : 1)));
    const h = Math.max(1, Math.round(height * (this.#output instanceof CanvasOutput ? pixelRatio : 1)));
    if (w === this.#output.width && h === this.#output.height) return;
    this.#output.setSize(w, h);
    this.events.emit('resize', { width: w, height: h });
    this.requestRender();
  }

  // ---- layers --------------------------------------------------------------------------------

  addLayer(layer: Layer): void {
    if (this.#layers.has(layer)) return;
    this.#layers.set(layer, new ResourceRegistry());
    if (this.#gpu) this.#attachLayer(layer);
    this.requestRender();
  }

  removeLayer(layer: Layer): void {
    const reg = this.#layers.get(layer);
    if (!reg) return;
    this.#detachLayer(layer, reg);
    this.#layers.delete(layer);
    this.requestRender();
  }

  get layers(): Layer[] {
    return [...this.#layers.keys()];
  }

  /** Engine-level hooks (the app's own overlays, tests); prefer layers for drawing data. */
  hook<P extends PassName>(pass: P, owner: string, fn: PassHook<P>, order = 0): () => void {
    return this.#graph.hook(pass, owner, fn, order);
  }

  // ---- frames --------------------------------------------------------------------------------

  /** Asks for a frame; many requests before it is drawn make one frame. */
  requestRender(): void {
    if (this.#scheduled || this.#disposed) return;
    this.#scheduled = true;
    schedule(() => {
      this.#scheduled = false;
      this.#drawFrame();
    });
  }

  /** Draws a frame now and waits until the GPU has finished it. */
  async renderNow(): Promise<void> {
    this.#drawFrame();
    await this.#gpu?.acquired.device.queue.onSubmittedWorkDone();
  }

  /**
   * Everything the stats panel shows: frame, CPU encode and GPU times, the adapter, and each
   * layer's own figures (tiles selected/cached, draws, memory, builds, loading).
   */
  getStats(): RendererStats {
    const layers: Record<string, unknown> = {};
    for (const l of this.layers) {
      const s = (l as { stats?: unknown }).stats;
      if (s) layers[l.id] = { ...(s as object), busy: l.busy?.() ?? false };
    }
    return { ...this.#stats.snapshot(), adapter: this.adapterLabel, gpuTiming: this.hasGpuTiming, ...this.size, layers, credits: this.credits, busy: this.busy };
  }

  /** Every credit the layers ask the screen to show now, de-duplicated, in layer order. */
  get credits(): string[] {
    return [...new Set(this.layers.flatMap((l) => l.credits?.() ?? []))];
  }

  /** True while some layer still loads or uploads something that will change the picture. */
  get busy(): boolean {
    return this.layers.some((l) => l.busy?.() ?? false);
  }

  /**
   * Draws frames until no layer is busy (all data in view loaded and uploaded), or the
   * timeout passes; resolves with whether the view settled.
   */
  async settle(timeoutMs = 30_000): Promise<boolean> {
    const end = performance.now() + timeoutMs;
    for (;;) {
      await this.renderNow();
      if (!this.busy) {
        await this.renderNow(); // one more frame with everything that just arrived
        if (!this.busy) return true;
      }
      if (performance.now() > end) return false;
      await new Promise((r) => setTimeout(r, 15));
    }
  }

  /** Draws a frame and reads the presented image back as RGBA8. */
  async readPixels(): Promise<Pixels> {
    this.#drawFrame();
    const gpu = this.#gpu;
    const tex = this.#output.last();
    if (!gpu || !tex) throw new Error('readPixels: no frame could be drawn (no device)');
    return gpu.readback.readRgba8(tex);
  }

  /** Ground metres per CSS pixel at the looked-at point (for pan speed). */
  metresPerPixel(): number {
    const spec = this.#cameraSpec;
    const range = 'globe' in spec ? spec.globe.range : 'orbit' in spec ? spec.orbit.range : 100;
    const cssHeight = this.#output.height / (this.#output instanceof CanvasOutput ? this.#pixelRatio : 1);
    return (2 * range * Math.tan((this.#fovY * Math.PI) / 360)) / Math.max(cssHeight, 1);
  }

  #updateCamera(): void {
    const { width, height } = this.#output;
    if ('globe' in this.#cameraSpec) cameraFromGlobeView(this.#cameraSpec.globe, width, height, this.#fovY, this.#camera, this.#nearFar);
    else if ('orbit' in this.#cameraSpec) {
      cameraFromOrbit(this.#cameraSpec.orbit, width, height, this.#fovY, this.#camera, { nearFar: this.#nearFar, groundHeight: this.groundUnderEye });
    }
    else cameraFromLookAt(this.#cameraSpec.lookAt, width, height, this.#fovY, this.#camera, this.#nearFar);
  }

  #drawFrame(): void {
    const gpu = this.#gpu;
    if (!gpu || this.#disposed) return;
    const t0 = performance.now();
    const device = gpu.acquired.device;
    const { width, height } = this.#output;
    if (!gpu.target || gpu.target.width !== width || gpu.target.height !== height) {
      releaseSceneTarget(gpu.resources, gpu.target);
      gpu.target = createSceneTarget(device, gpu.resources, width, height);
    }
    this.#updateCamera();
    gpu.present.setSettings(this.#look, this.#camera.proj);
    const frame: FrameInfo = {
      index: this.#frameIndex++,
      timeMs: t0 - this.#startMs,
      camera: this.#camera,
      target: gpu.target,
      ...this.#matrixHelpers,
    };
    const onError = (owner: string, err: unknown) => this.#reportError(owner, err);
    this.#graph.run('prepare', onError, frame);

    const encoder = device.createCommandEncoder({ label: 'frame' });
    if (gpu.timer) encoder.beginComputePass({ label: 'frame-start', timestampWrites: gpu.timer.beginWrites() }).end();
    this.#graph.run('compute', onError, encoder, frame);
    this.#graph.run('shadow', onError, encoder, frame);
    const scene = encoder.beginRenderPass(scenePassDescriptor(gpu.target, this.#background));
    this.#graph.run('scene', onError, scene, frame);
    scene.end();
    this.#graph.run('screen', onError, encoder, frame);
    this.#graph.run('composite', onError, encoder, frame);
    const ao = this.#look.ssao.enabled ? gpu.ssao.record(encoder, gpu.target, this.#camera, this.#look.ssao.radius) : gpu.target.resolvedMask;
    const present = encoder.beginRenderPass({
      label: 'present',
      colorAttachments: [{ view: this.#output.current().createView(), loadOp: 'clear', storeOp: 'store', clearValue: { r: 0, g: 0, b: 0, a: 1 } }],
      ...(gpu.timer ? { timestampWrites: gpu.timer.endWrites() } : {}),
    });
    gpu.present.record(present, { hdr: gpu.target.resolvedColor, mask: gpu.target.resolvedMask, depth: gpu.target.depth, ao });
    this.#graph.run('overlay', onError, present, frame);
    present.end();
    const readProbe = this.#recordProbe(gpu, encoder, frame, onError);
    const readTimer = gpu.timer?.resolve(encoder);
    device.queue.submit([encoder.finish()]);
    const cpuMs = performance.now() - t0;
    this.#stats.frameSubmitted(t0, cpuMs);
    void device.queue.onSubmittedWorkDone().then(() => {
      this.#stats.frameDone(performance.now() - t0);
      if (!this.#disposed) this.events.emit('frame', this.#stats.snapshot());
    }, () => undefined);
    void readTimer?.().then((ms) => this.#stats.gpuTime(ms));
    readProbe?.();
  }

  /** The ground probe under the eye, when some layer draws into it (see HeightProbe). */
  #recordProbe(gpu: Gpu, encoder: GPUCommandEncoder, frame: FrameInfo, onError: (owner: string, err: unknown) => void): (() => void) | undefined {
    if (!this.#graph.has('probe')) return undefined;
    if (!gpu.probe) {
      const probe = new HeightProbe(gpu.acquired.device, gpu.resources);
      gpu.probe = { probe, helpers: frameMatrixHelpers(probe.camera) };
    }
    const begun = gpu.probe.probe.begin(encoder, this.#camera.eye);
    if (!begun) return undefined;
    this.#graph.run('probe', onError, begun.pass, { ...frame, camera: begun.camera, ...gpu.probe.helpers });
    return gpu.probe.probe.end(encoder, begun.pass);
  }

  /** Ellipsoid height of the ground under the eye from the probe (null: unknown). */
  get groundUnderEye(): number | null {
    return this.#gpu?.probe?.probe.groundHeight ?? null;
  }

  // ---- device --------------------------------------------------------------------------------

  #initGpu(acquired: AcquiredDevice): void {
    const device = acquired.device;
    const resources = new ResourceRegistry();
    const root = tgpu.initFromDevice({ device });
    this.#output.attach(device, resources);
    this.#gpu = {
      acquired,
      root,
      resources,
      present: new PresentPass(device, resources, this.#output.format),
      ssao: new SsaoPass(device, resources),
      timer: acquired.timestamps ? new GpuTimer(device, resources) : undefined,
      readback: new ReadbackBelt(device, resources),
      mipmaps: new MipmapGenerator(root),
      probe: undefined,
      target: undefined,
    };
    // A listener, not onuncapturederror: renderers sharing a device must not replace each other's.
    resources.listen<GPUUncapturedErrorEvent>(device, 'uncapturederror', (e) => this.#reportError('webgpu', e.error.message));
    const generation = this.#generation;
    void device.lost.then((info) => {
      if (this.#disposed || generation !== this.#generation) return;
      this.events.emit('device-lost', { reason: info.reason ?? 'unknown', message: info.message });
      void this.#recover();
    });
    for (const layer of this.#layers.keys()) this.#attachLayer(layer);
  }

  async #recover(): Promise<void> {
    this.#teardownGpu();
    this.#generation++;
    try {
      const acquired = await acquireDevice();
      if (this.#disposed) {
        acquired.device.destroy();
        return;
      }
      this.#initGpu(acquired);
      this.events.emit('device-restored', { generation: this.#generation });
      this.requestRender();
    } catch (err) {
      this.#reportError('device', `could not get a new GPU device after a loss: ${(err as Error).message}`);
    }
  }

  #teardownGpu(): void {
    for (const [layer, reg] of this.#layers) this.#detachLayer(layer, reg);
    const gpu = this.#gpu;
    this.#gpu = undefined;
    if (!gpu) return;
    gpu.resources.releaseAll();
    gpu.root.destroy();
  }

  /** Forces a device loss as a real one would happen (tests, the viewer's debug panel). */
  forceDeviceLoss(): void {
    this.#gpu?.acquired.device.destroy();
  }

  #attachLayer(layer: Layer): void {
    const gpu = this.#gpu;
    const reg = this.#layers.get(layer);
    if (!gpu || !reg) return;
    const ctx: LayerContext = {
      root: gpu.root,
      device: gpu.acquired.device,
      resources: reg,
      outputFormat: this.#output.format,
      mipmaps: gpu.mipmaps,
      hook: (pass, fn, order) => void this.#graph.hook(pass, layer.id, fn, order),
      requestRender: () => this.requestRender(),
      reportError: (message) => this.#reportError(layer.id, message),
    };
    try {
      layer.attach(ctx);
    } catch (err) {
      this.#reportError(layer.id, err);
      this.#detachLayer(layer, reg);
    }
  }

  #detachLayer(layer: Layer, reg: ResourceRegistry): void {
    this.#graph.removeOwner(layer.id);
    try {
      layer.detach?.();
    } catch (err) {
      this.#reportError(layer.id, err);
    }
    reg.releaseAll();
  }

  #reportError(source: string, err: unknown): void {
    const message = redactSecrets(err instanceof Error ? err.message : String(err));
    this.#errors.push({ source, message });
    if (this.#errors.length > 100) this.#errors.shift();
    this.events.emit('error', { source, message });
  }

  /** The most recent errors (up to 100), including those before anyone listened. */
  get errors(): ReadonlyArray<{ source: string; message: string }> {
    return [...this.#errors];
  }

  // ---- canvas --------------------------------------------------------------------------------

  #attachCanvas(canvas: HTMLCanvasElement): void {
    fitCanvas(canvas, this.#instance, (w, h, r) => this.resize(w, h, r), () => this.options.pixelRatio ?? devicePixelRatio);
    if (this.options.controls !== false) {
      attachPointerControls(canvas, this.#instance, {
        getOrbit: () => {
          const spec = this.#cameraSpec;
          return 'orbit' in spec ? spec.orbit : 'globe' in spec ? orbitFromGlobeView(spec.globe) : undefined;
        },
        setOrbit: (orbit) => this.setCamera({ orbit }),
        fovY: () => this.#fovY,
        groundUnderEye: () => this.groundUnderEye,
      });
    }
  }

  /** Releases every GPU resource and listener of this renderer. Safe to call twice. */
  dispose(): void {
    if (this.#disposed) return;
    this.#disposed = true;
    this.#flight.cancel();
    const gpu = this.#gpu;
    this.#teardownGpu();
    this.#layers.clear();
    this.#graph.clear();
    this.#instance.releaseAll();
    if (this.#output instanceof CanvasOutput) this.#output.unconfigure();
    if (gpu && !this.options.device) gpu.acquired.device.destroy();
    this.events.clear();
  }
}

export const create = Renderer.create;
