import * as d from 'typegpu/data';
import type { FrameInfo } from '../../engine/frame/frame-info';
import { REVERSED_Z_DEPTH, SCENE_SAMPLES, sceneColorTargets } from '../../engine/frame/scene-target';
import type { Layer, LayerContext } from '../../engine/layer';
import { CloudParams, COLOR_KIND, pointBoundsShaderCode, pointShaderCode } from './point-shader';
import type { CloudWords } from './cloud-words';
import { DEFAULT_POINT_SETTINGS, type PointColorSettings } from './color-modes';
import { colormapTable } from './colormaps';
import { floatFromKey } from './float-key';

// Point clouds on the globe. Each cloud keeps its own GPU buffer (its words, uploaded once)
// and its own uniform block (clip-from-cloud, recomposed per frame in f64 from its ECEF
// placement); buffers of clouds that stay on screen across frames (decay, a paused view,
// scrubbing back) are reused by identity of the decoded cloud. With an automatic colour
// range, the scalar's min/max come from a compute pass (atomic min/max of order-preserving
// keys) read back asynchronously: no pass over the points on the main thread.

export interface PlacedCloud {
  /** The decoded words; the same object again means the same GPU buffer. */
  words: CloudWords;
  /** ECEF from the cloud's own frame at its stamp (f64, column-major). */
  ecefFromCloud: ArrayLike<number>;
  /** Fixed frame from cloud frame (f64), for colour by axis; identity when absent. */
  fixedFromCloud?: ArrayLike<number>;
}

interface GpuCloud {
  buffer: GPUBuffer; uniform: GPUBuffer; group: GPUBindGroup; bytes: number; lastFrame: number;
  /** What the bounds were computed for (colour mode, field, axis row), and the result. */
  boundsKey?: string; bounds?: [number, number]; boundsPending?: boolean;
}

const PARAM_BYTES = d.sizeOf(CloudParams);
/** Buffers of clouds no longer shown are kept (for scrubbing back) up to this much. */
const KEEP_BYTES = 96 * 1024 * 1024;

export class PointCloudLayer implements Layer {
  #clouds: PlacedCloud[] = [];
  #style: PointColorSettings;
  #gpu: {
    ctx: LayerContext; pipeline: GPURenderPipeline; listPipeline: GPURenderPipeline; cloudLayout: GPUBindGroupLayout; mapGroup: GPUBindGroup; colormap: GPUBuffer;
    bounds: GPUComputePipeline; boundsLayout: GPUBindGroupLayout;
  } | undefined;
  readonly #cache = new Map<CloudWords, GpuCloud>();
  readonly #tooBig = new WeakSet<CloudWords>();
  readonly #params = new ArrayBuffer(PARAM_BYTES);
  readonly #f32 = new Float32Array(this.#params);
  readonly #u32 = new Uint32Array(this.#params);
  #frame = 0;
  #drawn = 0;

  constructor(readonly id: string, style: Partial<PointColorSettings> = {}) {
    this.#style = { ...DEFAULT_POINT_SETTINGS, ...style };
  }

  get style(): PointColorSettings { return this.#style; }
  /** Points drawn in the last frame. */
  get pointsDrawn(): number { return this.#drawn; }

  setStyle(style: Partial<PointColorSettings>): void {
    const colormapChanged = style.colormap !== undefined && style.colormap !== this.#style.colormap;
    this.#style = { ...this.#style, ...style };
    if (colormapChanged && this.#gpu) this.#gpu.ctx.device.queue.writeBuffer(this.#gpu.colormap, 0, colormapTable(this.#style.colormap));
    this.#gpu?.ctx.requestRender();
  }

  /**
   * The clouds to draw now (one, or the last N seconds of them with decay). From a prepare
   * hook, pass `{ requestRender: false }`: that frame is being drawn already.
   */
  setClouds(clouds: PlacedCloud[], opts: { requestRender?: boolean } = {}): void {
    this.#clouds = clouds;
    if (opts.requestRender !== false) this.#gpu?.ctx.requestRender();
  }

  attach(ctx: LayerContext): void {
    const { device, resources } = ctx;
    const module = device.createShaderModule({ label: `${this.id}-points`, code: pointShaderCode() });
    const mapLayout = device.createBindGroupLayout({ entries: [{ binding: 0, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } }] });
    const cloudLayout = device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.VERTEX | GPUShaderStage.COMPUTE, buffer: { type: 'read-only-storage' } },
        { binding: 1, visibility: GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT | GPUShaderStage.COMPUTE, buffer: { type: 'uniform' } },
      ],
    });
    const boundsLayout = device.createBindGroupLayout({ entries: [{ binding: 0, visibility: GPUShaderStage.COMPUTE, buffer: { type: 'storage' } }] });
    const bounds = device.createComputePipeline({
      label: `${this.id}-bounds`,
      layout: device.createPipelineLayout({ bindGroupLayouts: [mapLayout, cloudLayout, boundsLayout] }),
      compute: { module: device.createShaderModule({ label: `${this.id}-bounds`, code: pointBoundsShaderCode() }), entryPoint: 'boundsMain' },
    });
    const colormap = resources.buffer(device, { label: `${this.id}-colormap`, size: 256 * 16, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    device.queue.writeBuffer(colormap, 0, colormapTable(this.#style.colormap));
    const pipelineFor = (entryPoint: string, topology: GPUPrimitiveTopology) => device.createRenderPipeline({
      label: `${this.id}-points-${topology}`,
      layout: device.createPipelineLayout({ bindGroupLayouts: [mapLayout, cloudLayout] }),
      vertex: { module, entryPoint },
      fragment: { module, entryPoint: 'pointFragment', targets: Object.values(sceneColorTargets()) },
      depthStencil: REVERSED_Z_DEPTH,
      multisample: { count: SCENE_SAMPLES },
      primitive: { topology },
    });
    const pipeline = pipelineFor('pointVertex', 'triangle-list');
    // 1 px points need no quad: one vertex each (what a software rasteriser copes with best).
    const listPipeline = pipelineFor('pointVertexList', 'point-list');
    const mapGroup = device.createBindGroup({ layout: mapLayout, entries: [{ binding: 0, resource: { buffer: colormap } }] });
    this.#cache.clear(); // a new device: every buffer is gone with the old one
    this.#gpu = { ctx, pipeline, listPipeline, cloudLayout, mapGroup, colormap, bounds, boundsLayout };
    ctx.hook('compute', (encoder, frame) => this.#computeBounds(encoder, frame));
    ctx.hook('scene', (pass, frame) => this.#record(pass, frame));
  }

  detach(): void {
    this.#gpu = undefined;
    this.#cache.clear();
  }

  #gpuCloud(words: CloudWords): GpuCloud | undefined {
    const g = this.#gpu!;
    let c = this.#cache.get(words);
    if (c) return c;
    const { device, resources } = g.ctx;
    if (words.byteLength > device.limits.maxStorageBufferBindingSize) {
      if (!this.#tooBig.has(words)) {
        this.#tooBig.add(words);
        g.ctx.reportError(`a cloud of ${words.count} points (${words.byteLength} bytes) is larger than this GPU binds at once (${device.limits.maxStorageBufferBindingSize} bytes); not drawn`);
      }
      return undefined;
    }
    const bytes = Math.max(16, words.byteLength);
    const buffer = resources.buffer(device, { label: `${this.id}-cloud`, size: Math.ceil(bytes / 4) * 4, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    // The message's own bytes, straight from its ArrayBuffer (no CPU pass over the points).
    if (words.byteLength > 0) device.queue.writeBuffer(buffer, 0, words.source.buffer, words.source.byteOffset, words.byteLength);
    const uniform = resources.buffer(device, { label: `${this.id}-cloud-params`, size: PARAM_BYTES, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    const group = device.createBindGroup({ layout: g.cloudLayout, entries: [{ binding: 0, resource: { buffer } }, { binding: 1, resource: { buffer: uniform } }] });
    c = { buffer, uniform, group, bytes, lastFrame: this.#frame };
    this.#cache.set(words, c);
    return c;
  }

  #evict(): void {
    let total = 0;
    for (const c of this.#cache.values()) total += c.bytes;
    // Oldest first (Map order is insertion order; used entries are re-inserted).
    for (const [k, c] of this.#cache) {
      if (total <= KEEP_BYTES) break;
      if (c.lastFrame === this.#frame) continue;
      this.#gpu!.ctx.resources.release(c.buffer);
      this.#gpu!.ctx.resources.release(c.uniform);
      this.#cache.delete(k);
      total -= c.bytes;
    }
  }

  /** The colour mode's shader kind for this cloud (solid when it has no such colour). */
  #kind(w: CloudWords): number {
    const s = this.#style;
    if (s.mode === 'solid') return COLOR_KIND.solid;
    if (s.mode === 'axis') return COLOR_KIND.axis;
    const k = w.color?.kind ?? COLOR_KIND.solid;
    const isRgb = k === COLOR_KIND.rgb || k === COLOR_KIND.rgba;
    return (s.mode === 'rgb') === isRgb ? k : COLOR_KIND.solid;
  }

  /** Fills the uniform block of one cloud for this frame (no allocation: runs per cloud per frame). */
  #writeParams(placed: PlacedCloud, frame: FrameInfo, range: readonly [number, number]): void {
    const s = this.#style, cam = frame.camera, w = placed.words, f = this.#f32, u = this.#u32;
    frame.clipFromLocal(placed.ecefFromCloud, f, 0);
    this.#writeAxisRow(placed, 16);
    f.set(s.solid, 20);
    f[24] = range[0]; f[25] = range[1]; f[26] = s.pointSize; f[27] = s.sizeUnit === 'm' ? 1 : 0;
    f[28] = cam.width; f[29] = cam.height; f[30] = cam.proj[5] * cam.height * 0.5; f[31] = s.shape === 'round' ? 1 : 0;
    u[32] = w.strideWords; u[33] = w.xWord; u[34] = w.yWord; u[35] = w.zWord;
    u[36] = w.color?.word ?? 0; u[37] = this.#kind(w); u[38] = w.color?.byte ?? 0; u[39] = w.count;
    const dp = w.depth;
    f[40] = dp?.fx ?? 0; f[41] = dp?.fy ?? 0; f[42] = dp?.cx ?? 0; f[43] = dp?.cy ?? 0;
    u[44] = dp?.width ?? 0; u[45] = dp?.height ?? 0; u[46] = dp?.stride ?? 0;
    f[47] = 1; // depth scale: the words already hold metres
  }

  /**
   * Row `axis` of fixed_from_cloud into the params at `at`: the value stays put in the fixed
   * frame as the robot moves.
   */
  #writeAxisRow(placed: PlacedCloud, at: number): void {
    const axis = this.#style.axis === 'x' ? 0 : this.#style.axis === 'y' ? 1 : 2;
    const fx = placed.fixedFromCloud, f = this.#f32;
    for (let c = 0; c < 4; c++) f[at + c] = fx ? fx[c * 4 + axis] : c === axis ? 1 : 0;
  }

  #boundsKey(placed: PlacedCloud): string {
    const s = this.#style;
    if (s.mode !== 'axis') return `${s.mode}:${s.field ?? ''}`;
    this.#writeAxisRow(placed, 16);
    return `axis:${this.#f32.subarray(16, 20).join(',')}`;
  }

  /** Dispatches the bounds reduction for clouds whose automatic range is not known yet. */
  #computeBounds(encoder: GPUCommandEncoder, frame: FrameInfo): void {
    const g = this.#gpu;
    const s = this.#style;
    if (!g || s.range !== 'auto' || s.mode === 'solid' || s.mode === 'rgb') return;
    const { device, resources } = g.ctx;
    for (const placed of this.#clouds) {
      const w = placed.words;
      if (w.count === 0 || this.#kind(w) === COLOR_KIND.solid) continue;
      const c = this.#gpuCloud(w);
      if (!c) continue;
      const key = this.#boundsKey(placed);
      if (c.boundsKey === key && (c.bounds || c.boundsPending)) continue;
      c.boundsKey = key;
      c.boundsPending = true;
      c.bounds = undefined;
      this.#writeParams(placed, frame, [0, 1]);
      device.queue.writeBuffer(c.uniform, 0, this.#params);
      const acc = resources.buffer(device, { label: `${this.id}-bounds`, size: 8, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC | GPUBufferUsage.COPY_DST });
      const read = resources.buffer(device, { label: `${this.id}-bounds-read`, size: 8, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
      device.queue.writeBuffer(acc, 0, new Uint32Array([0xffffffff, 0]));
      const pass = encoder.beginComputePass({ label: `${this.id}-bounds` });
      pass.setPipeline(g.bounds);
      pass.setBindGroup(0, g.mapGroup);
      pass.setBindGroup(1, c.group);
      pass.setBindGroup(2, device.createBindGroup({ layout: g.boundsLayout, entries: [{ binding: 0, resource: { buffer: acc } }] }));
      pass.dispatchWorkgroups(Math.ceil(w.count / 256));
      pass.end();
      encoder.copyBufferToBuffer(acc, 0, read, 0, 8);
      // After this frame is submitted (the renderer submits before any promise callback runs).
      void Promise.resolve().then(() => read.mapAsync(GPUMapMode.READ)).then(() => {
        const [lo, hi] = new Uint32Array(read.getMappedRange());
        read.unmap();
        if (c.boundsKey === key) {
          c.bounds = lo <= hi ? [floatFromKey(lo), floatFromKey(hi)] : undefined;
          c.boundsPending = false;
          g.ctx.requestRender();
        }
      }, () => { c.boundsPending = false; }).finally(() => { resources.release(acc); resources.release(read); });
    }
  }

  /** The colour range now: fixed, or the union of the clouds' reduced bounds. */
  #range(): [number, number] | undefined {
    const s = this.#style;
    if (s.range !== 'auto') return s.range;
    if (s.mode === 'solid' || s.mode === 'rgb') return [0, 1];
    let lo = Infinity, hi = -Infinity;
    for (const p of this.#clouds) {
      const b = this.#cache.get(p.words)?.bounds;
      if (b) { lo = Math.min(lo, b[0]); hi = Math.max(hi, b[1]); }
    }
    return lo <= hi ? [lo, hi] : undefined;
  }

  #record(pass: GPURenderPassEncoder, frame: FrameInfo): void {
    const g = this.#gpu;
    if (!g) return;
    this.#frame++;
    this.#drawn = 0;
    if (!this.#clouds.length) return;
    // Until the first bounds arrive, a neutral range (the reduction lands a frame later).
    const range = this.#range() ?? [0, 1];
    const s = this.#style;
    const list = s.sizeUnit === 'px' && s.pointSize <= 1;
    pass.setPipeline(list ? g.listPipeline : g.pipeline);
    pass.setBindGroup(0, g.mapGroup);
    for (const placed of this.#clouds) {
      const w = placed.words;
      if (w.count === 0) continue;
      const c = this.#gpuCloud(w);
      if (!c) continue;
      this.#cache.delete(w);
      this.#cache.set(w, c);
      c.lastFrame = this.#frame;
      this.#writeParams(placed, frame, range);
      g.ctx.device.queue.writeBuffer(c.uniform, 0, this.#params);
      pass.setBindGroup(1, c.group);
      if (list) pass.draw(w.count); else pass.draw(6, w.count);
      this.#drawn += w.count;
    }
    this.#evict();
  }

  busy(): boolean {
    for (const p of this.#clouds) if (this.#cache.get(p.words)?.boundsPending) return true;
    return false;
  }
}
