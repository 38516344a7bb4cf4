import { frustumPlanes, sphereInFrustum } from '../../core/frustum';
import type { TilePrimitive, TileTexture } from '../../core/tiles/tile-geometry';
import type { TileRecord, TileStream } from '../../core/tiles/tile-stream';
import type { FrameInfo } from '../../engine/frame/frame-info';
import { HDR_FORMAT, MASK_FORMAT, REVERSED_Z_DEPTH, SCENE_SAMPLES } from '../../engine/frame/scene-target';
import { mipLevelCount } from '../../engine/gpu/mipmaps';
import type { Layer, LayerContext } from '../../engine/layer';
import { TransformTable } from '../common/transform-table';
import { tileShaderCode } from './tile-shader';
import { interleave, TILE_VERTEX_STRIDE } from './tile-vertices';

// Draws a tile stream: uploads each tile once (vertex/index buffers, baseColor textures with
// GPU mips), frees the decoded copy, and draws every visible tile of the frame in the one scene
// pass, per-tile clip matrices folded in f64 into one storage buffer. Eviction (the stream's
// unload) is the one place a tile's GPU objects are freed.

export interface TilesLayerOptions {
  /** Keep drawing a just-deselected tile this long (ms) while its replacement arrives. */
  hysteresisMs?: number;
  /** Most tiles drawn in one frame (sizes the transform buffer). */
  maxTiles?: number;
}

interface GpuPrimitive {
  pipeline: GPURenderPipeline;
  topology: TilePrimitive['topology'];
  vertices: GPUBuffer;
  vertexCount: number;
  indices: GPUBuffer | null;
  indexFormat: GPUIndexFormat;
  indexCount: number;
  group: GPUBindGroup;
  owned: Array<{ destroy(): void }>;
}

interface GpuTile {
  record: TileRecord;
  primitives: GpuPrimitive[];
  bytes: number;
  lastSelectedMs: number;
}

const TILE_VERTEX_LAYOUT: GPUVertexBufferLayout = {
  arrayStride: TILE_VERTEX_STRIDE,
  attributes: [
    { shaderLocation: 0, offset: 0, format: 'float32x3' },
    { shaderLocation: 1, offset: 12, format: 'float32x3' },
    { shaderLocation: 2, offset: 24, format: 'float32x2' },
    { shaderLocation: 3, offset: 32, format: 'unorm8x4' },
  ],
};

/** Tiles the ground probe can look at in one frame (its column is a few metres wide). */
const PROBE_MAX_TILES = 64;

const WRAP: Record<number, GPUAddressMode> = { 33071: 'clamp-to-edge', 33648: 'mirror-repeat', 10497: 'repeat' };

export class TilesLayer implements Layer {
  readonly id: string;
  #stream: TileStream | undefined;
  #streamError: string | undefined;
  readonly #opts: Required<TilesLayerOptions>;
  readonly #tiles = new Map<string, GpuTile>();
  readonly #table: TransformTable;
  readonly #planes = new Float64Array(24);
  readonly #visible: GpuTile[] = [];
  readonly #probeHits: GpuTile[] = [];
  readonly #probeTable = new TransformTable(PROBE_MAX_TILES);
  #unlisten: (() => void) | undefined;
  #attachedBefore = false;
  #holding = false;
  readonly #light = new Float32Array(8);
  #gpu:
    | {
        ctx: LayerContext;
        pipelines: Map<string, GPURenderPipeline>;
        module: GPUShaderModule;
        frameLayout: GPUBindGroupLayout;
        materialLayout: GPUBindGroupLayout;
        pipelineLayout: GPUPipelineLayout;
        frameGroup: GPUBindGroup;
        xforms: GPUBuffer;
        light: GPUBuffer;
        white: GPUTexture;
        probe: { pipeline: GPURenderPipeline; xforms: GPUBuffer; group: GPUBindGroup };
      }
    | undefined;
  /** Stats of the last frame. */
  stats = { selected: 0, drawn: 0, uploaded: 0, gpuBytes: 0, cachedBytes: 0, budgetBytes: 0, uploads: 0, uploadMs: 0 };

  /** `stream` may still be opening: a failure is reported on the renderer, which keeps running. */
  constructor(stream: TileStream | Promise<TileStream>, options: TilesLayerOptions & { id?: string } = {}) {
    this.id = options.id ?? 'tiles';
    if ('then' in stream) {
      stream.then(
        (s) => {
          this.#stream = s;
          if (this.#gpu) this.#listen(this.#gpu.ctx);
        },
        (err: Error) => {
          this.#streamError = err.message;
          this.#gpu?.ctx.reportError(err.message);
        },
      );
    } else {
      this.#stream = stream;
    }
    this.#opts = { hysteresisMs: options.hysteresisMs ?? 250, maxTiles: options.maxTiles ?? 4096 };
    this.#table = new TransformTable(this.#opts.maxTiles);
  }

  attach(ctx: LayerContext): void {
    const { device, resources } = ctx;
    const module = device.createShaderModule({ label: 'tiles', code: tileShaderCode() });
    const frameLayout = device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
      ],
    });
    const materialLayout = device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float' } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' } },
        { binding: 2, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
      ],
    });
    const xforms = resources.buffer(device, { label: 'tile-xforms', size: this.#opts.maxTiles * 64, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    const light = resources.buffer(device, { label: 'tile-light', size: 32, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    const white = resources.texture(device, { size: [1, 1], format: 'rgba8unorm-srgb', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
    device.queue.writeTexture({ texture: white }, new Uint8Array([255, 255, 255, 255]), { bytesPerRow: 4 }, [1, 1]);
    const probeXforms = resources.buffer(device, { label: 'tile-probe-xforms', size: PROBE_MAX_TILES * 64, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    const probeLayout = device.createBindGroupLayout({ entries: [{ binding: 0, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } }] });
    const probe = {
      // Depth only, one sample: the ground probe needs heights, not colours.
      pipeline: device.createRenderPipeline({
        label: 'tiles-probe',
        layout: device.createPipelineLayout({ bindGroupLayouts: [probeLayout] }),
        vertex: { module, entryPoint: 'tileVertex', buffers: [TILE_VERTEX_LAYOUT] },
        primitive: { topology: 'triangle-list', cullMode: 'none' },
        depthStencil: REVERSED_Z_DEPTH,
      }),
      xforms: probeXforms,
      group: device.createBindGroup({ layout: probeLayout, entries: [{ binding: 0, resource: { buffer: probeXforms } }] }),
    };
    this.#gpu = {
      ctx,
      probe,
      module,
      frameLayout,
      materialLayout,
      pipelineLayout: device.createPipelineLayout({ bindGroupLayouts: [frameLayout, materialLayout] }),
      pipelines: new Map(),
      frameGroup: device.createBindGroup({ layout: frameLayout, entries: [{ binding: 0, resource: { buffer: xforms } }, { binding: 1, resource: { buffer: light } }] }),
      xforms,
      light,
      white,
    };
    if (this.#stream) this.#listen(ctx);
    if (this.#streamError) ctx.reportError(this.#streamError);
    // Attached again (a device loss): the stream must hand every tile over anew.
    if (this.#attachedBefore) this.#stream?.reload?.();
    this.#attachedBefore = true;
    ctx.hook('prepare', (frame) => this.#prepare(frame));
    ctx.hook('scene', (pass, frame) => this.#draw(pass, frame));
    ctx.hook('probe', (pass, frame) => this.#drawProbe(pass, frame));
  }

  /** Depth of the tiles under the eye, for the camera's ground probe (triangles only). */
  #drawProbe(pass: GPURenderPassEncoder, frame: FrameInfo): void {
    const g = this.#gpu;
    if (!g) return;
    frustumPlanes(frame.camera.viewProj, this.#planes);
    const hits = this.#probeHits;
    hits.length = 0;
    for (const t of this.#tiles.values()) {
      if (frame.timeMs - t.lastSelectedMs > this.#opts.hysteresisMs) continue;
      const c = t.record.centre;
      if (sphereInFrustum(this.#planes, c[0], c[1], c[2], t.record.radius) === 'outside') continue;
      if (hits.length >= PROBE_MAX_TILES) break;
      frame.clipFromCentre(c, this.#probeTable.scratch, hits.length * 16);
      hits.push(t);
    }
    if (!hits.length) return;
    this.#probeTable.upload(g.ctx.device, g.probe.xforms, hits.length);
    pass.setPipeline(g.probe.pipeline);
    pass.setBindGroup(0, g.probe.group);
    for (let slot = 0; slot < hits.length; slot++) {
      for (const p of hits[slot].primitives) {
        if (!p.indices || p.topology !== 'triangle-list') continue;
        pass.setVertexBuffer(0, p.vertices);
        pass.setIndexBuffer(p.indices, p.indexFormat);
        pass.drawIndexed(p.indexCount, 1, 0, 0, slot);
      }
    }
  }

  credits(): string[] {
    return this.#stream?.attributions() ?? [];
  }

  busy(): boolean {
    const s = this.#stream;
    if (!s) return this.#streamError === undefined;
    // A just-deselected tile still held on screen is part of a transition, not the settled view.
    return this.#holding || s.loading > 0 || s.selected.some((r) => r.geometry !== null && !this.#tiles.has(r.id));
  }

  /** The tile stream, once it has opened. */
  get stream(): TileStream | undefined {
    return this.#stream;
  }

  #listen(ctx: LayerContext): void {
    this.#unlisten?.();
    this.#unlisten = this.#stream!.listen({
      loaded: () => ctx.requestRender(),
      unloaded: (id) => this.#free(id),
      error: (url, message) => {
        ctx.reportError(`tile ${url}: ${message}`);
        ctx.requestRender();
      },
    });
    ctx.requestRender();
  }

  detach(): void {
    this.#unlisten?.();
    // GPU objects die with the layer's registry; the decoded copies are gone, so a re-attach
    // (device loss) needs the stream to hand the tiles over again.
    for (const t of this.#tiles.values()) for (const p of t.primitives) for (const o of p.owned) o.destroy();
    this.#tiles.clear();
    this.#gpu = undefined;
  }

  #pipeline(topology: GPUPrimitiveTopology, doubleSided: boolean): GPURenderPipeline {
    const g = this.#gpu!;
    const key = `${topology}:${doubleSided}`;
    let p = g.pipelines.get(key);
    if (!p) {
      p = g.ctx.device.createRenderPipeline({
        label: `tiles-${key}`,
        layout: g.pipelineLayout,
        vertex: {
          module: g.module,
          entryPoint: 'tileVertex',
          buffers: [TILE_VERTEX_LAYOUT],
        },
        fragment: {
          module: g.module,
          entryPoint: 'tileFragment',
          targets: [{ format: HDR_FORMAT }, { format: MASK_FORMAT }],
        },
        primitive: { topology, cullMode: topology === 'triangle-list' && !doubleSided ? 'back' : 'none', frontFace: 'ccw' },
        depthStencil: REVERSED_Z_DEPTH,
        multisample: { count: SCENE_SAMPLES },
      });
      g.pipelines.set(key, p);
    }
    return p;
  }

  #uploadTexture(tex: TileTexture, owned: Array<{ destroy(): void }>): { view: GPUTextureView; sampler: GPUSampler } {
    const g = this.#gpu!;
    const { device, resources } = g.ctx;
    const { width, height } = tex.image;
    const texture = resources.texture(device, {
      label: 'tile-basecolor',
      size: [width, height],
      format: 'rgba8unorm-srgb',
      mipLevelCount: mipLevelCount(width, height),
      usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | GPUTextureUsage.RENDER_ATTACHMENT,
    });
    owned.push({ destroy: () => resources.release(texture) });
    if ('data' in tex.image) {
      device.queue.writeTexture({ texture }, tex.image.data as Uint8Array<ArrayBuffer>, { bytesPerRow: width * 4 }, [width, height]);
    } else {
      device.queue.copyExternalImageToTexture({ source: tex.image }, { texture }, [width, height]);
    }
    g.ctx.mipmaps.generate(texture);
    const sampler = device.createSampler({
      addressModeU: WRAP[tex.wrapS] ?? 'repeat',
      addressModeV: WRAP[tex.wrapT] ?? 'repeat',
      magFilter: 'linear',
      minFilter: 'linear',
      mipmapFilter: 'linear',
      maxAnisotropy: 4,
    });
    return { view: texture.createView(), sampler };
  }

  #upload(record: TileRecord): void {
    const g = this.#gpu;
    const geometry = record.geometry;
    if (!g || !geometry) return;
    const t0 = performance.now();
    const { device, resources } = g.ctx;
    const primitives: GpuPrimitive[] = [];
    let bytes = 0;
    for (const p of geometry.primitives) {
      const owned: Array<{ destroy(): void }> = [];
      const il = interleave(p);
      const vertices = resources.buffer(device, { label: 'tile-vertices', size: Math.max(il.vertices.byteLength, 4), usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST });
      device.queue.writeBuffer(vertices, 0, il.vertices);
      owned.push({ destroy: () => resources.release(vertices) });
      bytes += il.vertices.byteLength;
      let indices: GPUBuffer | null = null;
      if (il.indices) {
        const size = Math.ceil(il.indices.byteLength / 4) * 4;
        const ib = resources.buffer(device, { label: 'tile-indices', size: Math.max(size, 4), usage: GPUBufferUsage.INDEX | GPUBufferUsage.COPY_DST });
        const padded = new Uint8Array(size);
        padded.set(new Uint8Array(il.indices.buffer, il.indices.byteOffset, il.indices.byteLength));
        device.queue.writeBuffer(ib, 0, padded);
        owned.push({ destroy: () => resources.release(ib) });
        indices = ib;
        bytes += size;
      }
      const tex = p.texture ? this.#uploadTexture(p.texture, owned) : { view: g.white.createView(), sampler: device.createSampler() };
      if (p.texture) bytes += Math.ceil(p.texture.image.width * p.texture.image.height * 4 * (4 / 3));
      const material = resources.buffer(device, { label: 'tile-material', size: 32, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
      owned.push({ destroy: () => resources.release(material) });
      device.queue.writeBuffer(material, 0, new Float32Array([...p.baseColor, p.texture ? 1 : 0, p.topology === 'triangle-list' ? 0 : 1, 0, 0]));
      primitives.push({
        pipeline: this.#pipeline(p.topology, p.doubleSided),
        topology: p.topology,
        vertices,
        vertexCount: il.vertexCount,
        indices,
        indexFormat: il.indices instanceof Uint32Array ? 'uint32' : 'uint16',
        indexCount: il.indices?.length ?? 0,
        group: device.createBindGroup({
          layout: g.materialLayout,
          entries: [{ binding: 0, resource: tex.view }, { binding: 1, resource: tex.sampler }, { binding: 2, resource: { buffer: material } }],
        }),
        owned,
      });
    }
    this.#tiles.set(record.id, { record, primitives, bytes, lastSelectedMs: 0 });
    this.#stream?.releaseCpu(record.id, bytes);
    this.stats.uploads++;
    this.stats.uploadMs += performance.now() - t0;
  }

  #free(id: string): void {
    const t = this.#tiles.get(id);
    if (!t) return;
    for (const p of t.primitives) for (const o of p.owned) o.destroy();
    this.#tiles.delete(id);
  }

  #prepare(frame: FrameInfo): void {
    const stream = this.#stream;
    if (!this.#gpu || !stream) return;
    stream.update(frame.camera);
    const now = frame.timeMs;
    for (const r of stream.selected) {
      if (!this.#tiles.has(r.id) && r.geometry) {
        try {
          this.#upload(r);
        } catch (err) {
          this.#gpu.ctx.reportError(`tile ${r.id}: upload failed: ${(err as Error).message}`);
        }
      }
      const t = this.#tiles.get(r.id);
      if (t) t.lastSelectedMs = now;
    }
    // Keep asking for frames while requests are in flight, so loads land without input.
    if (stream.loading > 0) this.#gpu.ctx.requestRender();
  }

  /**
   * Until the sun model drives it, the key light stands high in the south-east of wherever the
   * camera is (a fixed ECEF direction would light one side of the planet only).
   */
  #writeLight(frame: FrameInfo): void {
    const g = this.#gpu!;
    const e = frame.camera.eye;
    const r = Math.hypot(e[0], e[1], e[2]) || 1;
    // Scalars only: this runs every frame.
    const ux = e[0] / r, uy = e[1] / r, uz = e[2] / r;
    const el = Math.hypot(uy, ux) || 1;
    const ex = -uy / el, ey = ux / el; // east (horizontal)
    const nx = -uz * ey, ny = uz * ex, nz = ux * ey - uy * ex; // north = up × east
    const l = this.#light;
    l[0] = ux * 0.75 + ex * 0.5 - nx * 0.45;
    l[1] = uy * 0.75 + ey * 0.5 - ny * 0.45;
    l[2] = uz * 0.75 - nz * 0.45;
    const n = Math.hypot(l[0], l[1], l[2]);
    l[0] /= n;
    l[1] /= n;
    l[2] /= n;
    l[3] = 1.0; // sun intensity
    l[4] = 0.35; // ambient
    g.ctx.device.queue.writeBuffer(g.light, 0, l);
  }

  #draw(pass: GPURenderPassEncoder, frame: FrameInfo): void {
    const g = this.#gpu;
    if (!g) return;
    frustumPlanes(frame.camera.viewProj, this.#planes);
    const visible = this.#visible;
    visible.length = 0;
    let gpuBytes = 0;
    let held = false;
    for (const t of this.#tiles.values()) {
      gpuBytes += t.bytes;
      const age = frame.timeMs - t.lastSelectedMs;
      if (age > this.#opts.hysteresisMs) continue;
      if (age > 0) held = true;
      const c = t.record.centre;
      if (sphereInFrustum(this.#planes, c[0], c[1], c[2], t.record.radius) === 'outside') continue;
      if (visible.length >= this.#opts.maxTiles) break;
      frame.clipFromCentre(c, this.#table.scratch, visible.length * 16);
      visible.push(t);
    }
    this.stats.selected = this.#stream?.selected.length ?? 0;
    this.stats.drawn = visible.length;
    this.stats.uploaded = this.#tiles.size;
    this.stats.gpuBytes = gpuBytes;
    this.stats.cachedBytes = this.#stream?.memoryBytes ?? 0;
    this.stats.budgetBytes = this.#stream?.memoryBudgetBytes ?? 0;
    this.#holding = held;
    if (held) g.ctx.requestRender(); // a held tile must be let go once its time is up
    if (!visible.length) return;
    this.#table.upload(g.ctx.device, g.xforms, visible.length);
    this.#writeLight(frame);
    pass.setBindGroup(0, g.frameGroup);
    let current: GPURenderPipeline | undefined;
    for (let slot = 0; slot < visible.length; slot++) {
      const t = visible[slot];
      for (const p of t.primitives) {
        if (p.pipeline !== current) {
          pass.setPipeline(p.pipeline);
          current = p.pipeline;
        }
        pass.setBindGroup(1, p.group);
        pass.setVertexBuffer(0, p.vertices);
        if (p.indices) {
          pass.setIndexBuffer(p.indices, p.indexFormat);
          pass.drawIndexed(p.indexCount, 1, 0, 0, slot);
        } else {
          pass.draw(p.vertexCount, 1, 0, slot);
        }
      }
      this.#stream?.markDrawn(t.record.id);
    }
  }
}
