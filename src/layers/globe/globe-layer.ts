import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import * as std from 'typegpu/std';
import { frustumPlanes, sphereInFrustum } from '../../core/frustum';
import type { FrameInfo } from '../../engine/frame/frame-info';
import { REVERSED_Z_DEPTH, SCENE_SAMPLES, sceneColorTargets } from '../../engine/frame/scene-target';
import type { Layer, LayerContext } from '../../engine/layer';
import { mipLevelCount } from '../../engine/gpu/mipmaps';
import { DrawList } from '../common/draw-list';
import { TransformArray, TransformTable } from '../common/transform-table';
import { ellipsoidPatches, PATCH_VERTEX_FLOATS, type EllipsoidPatch, type PatchOptions } from './ellipsoid-patches';
import { geodeticTmsLevel } from './imagery-tiles';
import { ecefToGeodetic } from '../../core/wgs84';

// The bare WGS84 globe: a lit ellipsoid with a graticule every 15°. Until the tiles and the
// sky arrive it is what proves the chain; later it is the ground beyond the loaded tiles.

const GlobeLight = d.struct({
  /** Unit direction to the sun, ECEF. */
  sunDir: d.vec3f,
  sunIntensity: d.f32,
  ambient: d.f32,
  /** 1 once the imagery texture is complete. */
  hasImagery: d.f32,
});

const globeLayout = tgpu.bindGroupLayout({
  xforms: { storage: TransformArray },
  light: { uniform: GlobeLight },
  imagery: { texture: d.texture2d(d.f32) },
  smp: { sampler: 'filtering' },
});

const GlobeVertex = d.unstruct({ position: d.float32x3, normal: d.float32x3, latlng: d.float32x2 });
const globeVertexLayout = tgpu.vertexLayout((n: number) => d.disarrayOf(GlobeVertex, n));

const globeVertex = tgpu.vertexFn({
  in: { position: d.vec3f, normal: d.vec3f, latlng: d.vec2f, iid: d.builtin.instanceIndex },
  out: { pos: d.builtin.position, normal: d.vec3f, latlng: d.vec2f },
})((i) => {
  'use gpu';
  return { pos: std.mul(globeLayout.$.xforms[i.iid], d.vec4f(i.position, 1)), normal: i.normal, latlng: i.latlng };
});

const globeFragment = tgpu.fragmentFn({
  in: { normal: d.vec3f, latlng: d.vec2f },
  out: { color: d.vec4f, mask: d.vec4f },
})((i) => {
  'use gpu';
  const l = globeLayout.$.light;
  const n = std.normalize(i.normal);
  const ndl = std.dot(n, l.sunDir);
  // A soft terminator rather than a hard Lambert edge.
  const day = std.smoothstep(-0.08, 0.25, ndl) * std.max(ndl, 0.05);
  // Graticule every 15°, about one pixel wide at any distance (derivatives), fading at the poles.
  const cell = std.div(i.latlng, 15);
  const dist = std.abs(std.sub(std.fract(std.add(cell, d.vec2f(0.5))), d.vec2f(0.5)));
  const w = std.max(std.fwidth(cell), d.vec2f(1e-6));
  const lineX = 1 - std.smoothstep(0.25, 1.0, dist.x / w.x);
  const lineY = 1 - std.smoothstep(0.25, 1.0, dist.y / w.y);
  const line = std.max(lineX, lineY);
  const ocean = d.vec3f(0.012, 0.04, 0.1);
  // Equirectangular imagery: u from longitude, v from latitude (north at the top).
  const uv = d.vec2f((i.latlng.y + 180) / 360, (90 - i.latlng.x) / 180);
  const photo = std.textureSample(globeLayout.$.imagery, globeLayout.$.smp, uv).xyz;
  const base = std.mix(ocean, photo, l.hasImagery);
  const albedo = std.mix(base, d.vec3f(0.2, 0.24, 0.28), line * 0.5 * (1 - l.hasImagery * 0.7));
  const lit = std.mul(albedo, l.sunIntensity * day + l.ambient);
  return { color: d.vec4f(lit, 1), mask: d.vec4f(1, 0, 0, 0) };
});

export interface GlobeOptions {
  /** Equirectangular imagery from a geodetic TMS pyramid (Natural Earth II layout). */
  imagery?: { baseUrl: string; level: number };
  /** Below this eye altitude (m) the globe is not drawn (its facets would show under local content). */
  minEyeAltitude?: number;
  patches?: Partial<PatchOptions>;
  /** Unit direction to the sun in ECEF (until the sun model drives it). */
  sunDirection?: readonly [number, number, number];
  sunIntensity?: number;
  ambient?: number;
}

export class GlobeLayer implements Layer {
  readonly id = 'globe';
  readonly #patches: EllipsoidPatch[];
  readonly #table: TransformTable;
  readonly #planes = new Float64Array(24);
  readonly #draws: DrawList;
  #sun: [number, number, number];
  #gpu: { ctx: LayerContext; draw: (pass: GPURenderPassEncoder) => void; xforms: GPUBuffer; writeLight: () => void } | undefined;
  #indicesPerPatch = 0;
  #verticesPerPatch = 0;
  /** Patches drawn in the last frame (after frustum culling). */
  drawn = 0;

  constructor(readonly options: GlobeOptions = {}) {
    this.#patches = ellipsoidPatches(options.patches);
    this.#table = new TransformTable(this.#patches.length);
    this.#draws = new DrawList(this.#patches.length);
    this.#verticesPerPatch = this.#patches[0].vertices.length / PATCH_VERTEX_FLOATS;
    this.#indicesPerPatch = this.#patches[0].indices.length;
    const s = options.sunDirection ?? [0.62, -0.35, 0.7];
    const l = Math.hypot(...s);
    this.#sun = [s[0] / l, s[1] / l, s[2] / l];
  }

  get patchCount(): number {
    return this.#patches.length;
  }

  setSunDirection(dir: readonly [number, number, number]): void {
    const l = Math.hypot(...dir);
    this.#sun = [dir[0] / l, dir[1] / l, dir[2] / l];
    this.#gpu?.writeLight();
    this.#gpu?.ctx.requestRender();
  }

  attach(ctx: LayerContext): void {
    const { device, root, resources } = ctx;
    const vdata = new Float32Array(this.#patches.length * this.#patches[0].vertices.length);
    this.#patches.forEach((p, i) => vdata.set(p.vertices, i * p.vertices.length));
    const vertices = resources.buffer(device, { label: 'globe-vertices', size: vdata.byteLength, usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST });
    device.queue.writeBuffer(vertices, 0, vdata);
    // Every patch has the same topology: one index list, offset per patch by baseVertex.
    const idata = this.#patches[0].indices;
    const indices = resources.buffer(device, { label: 'globe-indices', size: Math.ceil(idata.byteLength / 4) * 4, usage: GPUBufferUsage.INDEX | GPUBufferUsage.COPY_DST });
    device.queue.writeBuffer(indices, 0, idata.buffer, idata.byteOffset, Math.ceil(idata.byteLength / 4) * 4);
    const xforms = resources.buffer(device, { label: 'globe-xforms', size: this.#patches.length * 64, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    const light = resources.track(root.createBuffer(GlobeLight).$usage('uniform'), 'buffer');
    let hasImagery = 0;
    const writeLight = () =>
      light.write({ sunDir: d.vec3f(...this.#sun), sunIntensity: this.options.sunIntensity ?? 3, ambient: this.options.ambient ?? 0.04, hasImagery });
    writeLight();
    const imagery = this.#createImagery(ctx, () => {
      hasImagery = 1;
      writeLight();
      ctx.requestRender();
    });
    const sampler = device.createSampler({ magFilter: 'linear', minFilter: 'linear', mipmapFilter: 'linear', addressModeU: 'repeat', maxAnisotropy: 4 });
    const pipeline = root.createRenderPipeline({
      attribs: globeVertexLayout.attrib,
      vertex: globeVertex,
      fragment: globeFragment,
      targets: sceneColorTargets({ writesMask: true }),
      depthStencil: REVERSED_Z_DEPTH,
      multisample: { count: SCENE_SAMPLES },
      primitive: { topology: 'triangle-list', cullMode: 'back', frontFace: 'ccw' },
    });
    const bindGroup = root.createBindGroup(globeLayout, { xforms, light, imagery: imagery.createView(), smp: sampler });
    this.#gpu = {
      ctx,
      xforms,
      writeLight,
      draw: (pass) =>
        this.#draws.record(pipeline.with(pass).with(globeVertexLayout, vertices).with(bindGroup).withIndexBuffer(indices, 'uint16'), pass),
    };
    ctx.hook('scene', (pass, frame) => this.#record(pass, frame));
  }

  detach(): void {
    this.#gpu = undefined;
    this.#pendingImagery = 0;
    this.#imageryToken = undefined;
  }

  #pendingImagery = 0;
  #imageryToken: object | undefined;

  busy(): boolean {
    return this.#pendingImagery > 0;
  }

  /** The imagery texture, filled tile by tile as they arrive (a 1×1 placeholder without imagery). */
  #createImagery(ctx: LayerContext, done: () => void): GPUTexture {
    const { device, resources } = ctx;
    const opt = this.options.imagery;
    const level = opt ? geodeticTmsLevel(opt.baseUrl, opt.level) : { width: 1, height: 1, tiles: [] };
    const texture = resources.texture(device, {
      label: 'globe-imagery',
      size: [level.width, level.height],
      format: 'rgba8unorm-srgb',
      mipLevelCount: opt ? mipLevelCount(level.width, level.height) : 1,
      usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST | GPUTextureUsage.RENDER_ATTACHMENT,
    });
    if (!opt) return texture;
    this.#pendingImagery = level.tiles.length;
    let failed = 0;
    const token = {};
    this.#imageryToken = token;
    for (const t of level.tiles) {
      fetch(t.url)
        .then((r) => (r.ok ? r.blob() : Promise.reject(new Error(`${r.status} ${r.statusText}`))))
        .then((b) => createImageBitmap(b))
        .then((bmp) => {
          if (this.#imageryToken !== token) return; // detached (or the device was replaced) meanwhile
          device.queue.copyExternalImageToTexture({ source: bmp }, { texture, origin: [t.x, t.y] }, [bmp.width, bmp.height]);
        })
        .catch((err: Error) => {
          failed++;
          ctx.reportError(`globe imagery ${t.url}: ${err.message}`);
        })
        .finally(() => {
          if (this.#imageryToken !== token) return;
          if (--this.#pendingImagery === 0 && failed < level.tiles.length) {
            ctx.mipmaps.generate(texture);
            done();
          }
        });
    }
    return texture;
  }

  #record(pass: GPURenderPassEncoder, frame: FrameInfo): void {
    const g = this.#gpu;
    if (!g) return;
    const e = frame.camera.eye;
    if (this.options.minEyeAltitude !== undefined && ecefToGeodetic(e[0], e[1], e[2]).height < this.options.minEyeAltitude) {
      this.drawn = 0;
      return;
    }
    frustumPlanes(frame.camera.viewProj, this.#planes);
    const eye = frame.camera.eye;
    const eyeR = Math.hypot(eye[0], eye[1], eye[2]);
    this.#draws.clear();
    for (let i = 0; i < this.#patches.length; i++) {
      const p = this.#patches[i];
      const c = p.centre;
      if (sphereInFrustum(this.#planes, c[0], c[1], c[2], p.radius) === 'outside') continue;
      // Back-side cull: a patch whose whole bounding sphere lies behind the horizon plane.
      const dot = (c[0] * eye[0] + c[1] * eye[1] + c[2] * eye[2]) / eyeR;
      if (dot + p.radius < 0 && eyeR > 7e6) continue;
      frame.clipFromCentre(c, this.#table.scratch, i * 16);
      this.#draws.push(this.#indicesPerPatch, 0, i * this.#verticesPerPatch, i);
    }
    this.drawn = this.#draws.length;
    if (!this.drawn) return;
    this.#table.upload(g.ctx.device, g.xforms, this.#patches.length);
    g.draw(pass);
  }
}
