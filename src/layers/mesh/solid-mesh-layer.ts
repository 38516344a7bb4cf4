import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import * as std from 'typegpu/std';
import { frustumPlanes, sphereInFrustum } from '../../core/frustum';
import { transformPoint } from '../../core/mat4';
import type { FrameInfo } from '../../engine/frame/frame-info';
import { REVERSED_Z_DEPTH, SCENE_SAMPLES, sceneColorTargets } from '../../engine/frame/scene-target';
import type { Layer, LayerContext } from '../../engine/layer';
import { DrawList, type DrawPath } from '../common/draw-list';
import { TransformArray, TransformTable } from '../common/transform-table';
import type { ColoredMesh } from './shapes';

// Coloured meshes placed anywhere on the globe, each by its own ECEF-from-local matrix.
// Vertices stay in their small local frame; the placement is folded into the clip matrix in
// f64 per frame. All meshes share one vertex/index buffer, one pipeline and one bind group.

export interface PlacedMesh {
  mesh: ColoredMesh;
  /** ECEF from the mesh's local frame, column-major f64. */
  ecefFromLocal: ArrayLike<number>;
  /** 'data' draws are tonemapped; 'annotation' draws are presented flat (exact colours). */
  kind?: 'data' | 'annotation';
  /** Light the mesh from its local +Z (true) or show its colours unlit (false). */
  lit?: boolean;
}

const DrawParams = d.struct({ marker: d.f32, lit: d.f32 });

const meshLayout = tgpu.bindGroupLayout({
  xforms: { storage: TransformArray },
  params: { storage: (n: number) => d.arrayOf(DrawParams, n) },
});

const MeshVertex = d.unstruct({ position: d.float32x3, normal: d.float32x3, color: d.float32x3 });
const meshVertexLayout = tgpu.vertexLayout((n: number) => d.disarrayOf(MeshVertex, n));

const meshVertex = tgpu.vertexFn({
  in: { position: d.vec3f, normal: d.vec3f, color: d.vec3f, iid: d.builtin.instanceIndex },
  out: { pos: d.builtin.position, normal: d.vec3f, color: d.vec3f, marker: d.interpolate('flat', d.f32), lit: d.interpolate('flat', d.f32) },
})((i) => {
  'use gpu';
  const m = meshLayout.$.xforms[i.iid];
  const p = meshLayout.$.params[i.iid];
  return { pos: std.mul(m, d.vec4f(i.position, 1)), normal: i.normal, color: i.color, marker: p.marker, lit: p.lit };
});

const meshFragment = tgpu.fragmentFn({
  in: { normal: d.vec3f, color: d.vec3f, marker: d.interpolate('flat', d.f32), lit: d.interpolate('flat', d.f32) },
  out: { color: d.vec4f, mask: d.vec4f },
})((i) => {
  'use gpu';
  const key = std.normalize(d.vec3f(0.35, 0.55, 0.76));
  const shade = 0.4 + 0.6 * std.max(std.dot(std.normalize(i.normal), key), 0);
  const k = std.mix(1, shade, i.lit);
  return { color: d.vec4f(std.mul(i.color, k), i.marker), mask: d.vec4f(1, 0, 0, 0) };
});

export class SolidMeshLayer implements Layer {
  readonly #meshes: PlacedMesh[];
  readonly #table: TransformTable;
  readonly #centres: Float64Array;
  readonly #radii: Float64Array;
  readonly #planes = new Float64Array(24);
  readonly #draws: DrawList;
  #gpu: {
    ctx: LayerContext;
    pipeline: ReturnType<typeof createPipeline>;
    vertices: GPUBuffer;
    indices: GPUBuffer;
    xforms: GPUBuffer;
    bindGroup: ReturnType<LayerContext['root']['createBindGroup']>;
  } | undefined;
  #firstIndex: Uint32Array;
  #baseVertex: Uint32Array;
  /** Meshes drawn in the last frame (after frustum culling). */
  drawn = 0;

  constructor(
    readonly id: string,
    meshes: PlacedMesh[],
    /** How the draws are recorded (see DrawList); 'typegpu' is kept for benchmarks. */
    readonly drawPath: DrawPath = 'raw',
  ) {
    this.#draws = new DrawList(meshes.length);
    this.#meshes = meshes;
    this.#table = new TransformTable(meshes.length);
    this.#centres = new Float64Array(meshes.length * 3);
    this.#radii = new Float64Array(meshes.length);
    this.#firstIndex = new Uint32Array(meshes.length);
    this.#baseVertex = new Uint32Array(meshes.length);
    const c = [0, 0, 0];
    meshes.forEach((m, i) => {
      const { centre, radius } = boundingSphere(m.mesh.positions);
      transformPoint(c, m.ecefFromLocal, centre);
      this.#centres.set(c, i * 3);
      this.#radii[i] = radius;
    });
  }

  attach(ctx: LayerContext): void {
    const { device, root, resources } = ctx;
    const nv = this.#meshes.reduce((s, m) => s + m.mesh.positions.length / 3, 0);
    const ni = this.#meshes.reduce((s, m) => s + m.mesh.indices.length, 0);
    const interleaved = new Float32Array(Math.max(nv, 1) * 9);
    const indices = new Uint16Array(Math.ceil(Math.max(ni, 2) / 2) * 2);
    let v = 0;
    let ix = 0;
    this.#meshes.forEach((m, k) => {
      const n = m.mesh.positions.length / 3;
      for (let j = 0; j < n; j++) {
        interleaved.set(m.mesh.positions.subarray(j * 3, j * 3 + 3), (v + j) * 9);
        interleaved.set(m.mesh.normals.subarray(j * 3, j * 3 + 3), (v + j) * 9 + 3);
        interleaved.set(m.mesh.colors.subarray(j * 3, j * 3 + 3), (v + j) * 9 + 6);
      }
      indices.set(m.mesh.indices, ix);
      this.#firstIndex[k] = ix;
      this.#baseVertex[k] = v;
      v += n;
      ix += m.mesh.indices.length;
    });
    const upload = (data: ArrayBufferView, usage: number, label: string) => {
      const b = resources.buffer(device, { label, size: Math.max(data.byteLength, 16), usage: usage | GPUBufferUsage.COPY_DST });
      device.queue.writeBuffer(b, 0, data.buffer, data.byteOffset, data.byteLength);
      return b;
    };
    const count = Math.max(this.#meshes.length, 1);
    const params = new Float32Array(count * 2);
    this.#meshes.forEach((m, k) => {
      params[k * 2] = m.kind === 'annotation' ? 0 : 1;
      params[k * 2 + 1] = m.lit === false ? 0 : 1;
    });
    const xforms = resources.buffer(device, { label: `${this.id}-xforms`, size: count * 64, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    const paramBuffer = upload(params, GPUBufferUsage.STORAGE, `${this.id}-params`);
    const pipeline = createPipeline(root);
    this.#gpu = {
      ctx,
      pipeline,
      vertices: upload(interleaved, GPUBufferUsage.VERTEX, `${this.id}-vertices`),
      indices: upload(indices, GPUBufferUsage.INDEX, `${this.id}-indices`),
      xforms,
      bindGroup: root.createBindGroup(meshLayout, { xforms, params: paramBuffer }),
    };
    ctx.hook('scene', (pass, frame) => this.#draw(pass, frame));
  }

  detach(): void {
    this.#gpu = undefined;
  }

  #draw(pass: GPURenderPassEncoder, frame: FrameInfo): void {
    const g = this.#gpu;
    if (!g) return;
    frustumPlanes(frame.camera.viewProj, this.#planes);
    const draws = this.#draws;
    draws.clear();
    for (let i = 0; i < this.#meshes.length; i++) {
      const c = this.#centres;
      if (sphereInFrustum(this.#planes, c[i * 3], c[i * 3 + 1], c[i * 3 + 2], this.#radii[i]) === 'outside') continue;
      frame.clipFromLocal(this.#meshes[i].ecefFromLocal, this.#table.scratch, i * 16);
      draws.push(this.#meshes[i].mesh.indices.length, this.#firstIndex[i], this.#baseVertex[i], i);
    }
    this.drawn = draws.length;
    if (!draws.length) return;
    this.#table.upload(g.ctx.device, g.xforms, this.#meshes.length);
    draws.record(g.pipeline.with(pass).with(meshVertexLayout, g.vertices).with(g.bindGroup).withIndexBuffer(g.indices, 'uint16'), pass, this.drawPath);
  }
}

function createPipeline(root: LayerContext['root']) {
  return root.createRenderPipeline({
    attribs: meshVertexLayout.attrib,
    vertex: meshVertex,
    fragment: meshFragment,
    targets: sceneColorTargets({ writesMask: true }),
    depthStencil: REVERSED_Z_DEPTH,
    multisample: { count: SCENE_SAMPLES },
    primitive: { topology: 'triangle-list', cullMode: 'none' },
  });
}

/** A bounding sphere around the box of the points (cheap and conservative). */
export function boundingSphere(p: Float32Array): { centre: [number, number, number]; radius: number } {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k], p[i + k]);
      hi[k] = Math.max(hi[k], p[i + k]);
    }
  }
  if (p.length === 0) return { centre: [0, 0, 0], radius: 0 };
  const centre: [number, number, number] = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  return { centre, radius: Math.hypot(hi[0] - centre[0], hi[1] - centre[1], hi[2] - centre[2]) };
}
