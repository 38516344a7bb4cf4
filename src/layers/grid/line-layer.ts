import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import * as std from 'typegpu/std';
import type { FrameInfo } from '../../engine/frame/frame-info';
import { REVERSED_Z_DEPTH, SCENE_SAMPLES, sceneColorTargets } from '../../engine/frame/scene-target';
import type { Layer, LayerContext } from '../../engine/layer';
import type { LineSet } from './grid-geometry';

// Coloured line segments in a local frame placed on the globe (grids, frame links).
// Drawn as annotations: alpha 0 in the scene target, so their theme colours are shown exactly.

const lineLayout = tgpu.bindGroupLayout({ clip: { uniform: d.mat4x4f } });
const LineVertex = d.unstruct({ position: d.float32x3, color: d.float32x3 });
const lineVertexLayout = tgpu.vertexLayout((n: number) => d.disarrayOf(LineVertex, n));

const lineVertex = tgpu.vertexFn({
  in: { position: d.vec3f, color: d.vec3f },
  out: { pos: d.builtin.position, color: d.vec3f },
})((i) => {
  'use gpu';
  return { pos: std.mul(lineLayout.$.clip, d.vec4f(i.position, 1)), color: i.color };
});

const lineFragment = tgpu.fragmentFn({
  in: { color: d.vec3f },
  out: { color: d.vec4f, mask: d.vec4f },
})((i) => {
  'use gpu';
  return { color: d.vec4f(i.color, 0), mask: d.vec4f(0) };
});

function interleave(lines: LineSet): Float32Array<ArrayBuffer> {
  const n = lines.positions.length / 3;
  const data = new Float32Array(n * 6);
  for (let i = 0; i < n; i++) {
    data.set(lines.positions.subarray(i * 3, i * 3 + 3), i * 6);
    data.set(lines.colors.subarray(i * 3, i * 3 + 3), i * 6 + 3);
  }
  return data;
}

export class LineLayer implements Layer {
  readonly #clip = new Float32Array(16);
  #gpu: {
    ctx: LayerContext; clip: GPUBuffer; vertices: GPUBuffer; capacity: number;
    draw: (pass: GPURenderPassEncoder, vertices: GPUBuffer, n: number) => void;
  } | undefined;
  #lines: LineSet;
  #ecefFromLocal: ArrayLike<number>;
  #dirty = true;

  constructor(readonly id: string, lines: LineSet, ecefFromLocal: ArrayLike<number>) {
    this.#lines = lines;
    this.#ecefFromLocal = ecefFromLocal;
  }

  get lines(): LineSet { return this.#lines; }
  get ecefFromLocal(): ArrayLike<number> { return this.#ecefFromLocal; }

  /** Replaces the segments (and optionally the frame); uploaded with the next frame. */
  setLines(lines: LineSet, ecefFromLocal: ArrayLike<number> = this.#ecefFromLocal): void {
    this.#lines = lines;
    this.#ecefFromLocal = ecefFromLocal;
    this.#dirty = true;
    this.#gpu?.ctx.requestRender();
  }

  attach(ctx: LayerContext): void {
    const { device, root, resources } = ctx;
    const capacity = Math.max(this.#lines.positions.byteLength * 2, 16);
    const vertices = resources.buffer(device, { label: `${this.id}-lines`, size: capacity, usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST });
    this.#dirty = true;
    const clip = resources.buffer(device, { label: `${this.id}-clip`, size: 64, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    const pipeline = root.createRenderPipeline({
      attribs: lineVertexLayout.attrib,
      vertex: lineVertex,
      fragment: lineFragment,
      targets: sceneColorTargets(),
      depthStencil: REVERSED_Z_DEPTH,
      multisample: { count: SCENE_SAMPLES },
      primitive: { topology: 'line-list' },
    });
    const bindGroup = root.createBindGroup(lineLayout, { clip });
    this.#gpu = {
      ctx, clip, vertices, capacity,
      draw: (pass, v, n) => pipeline.with(pass).with(lineVertexLayout, v).with(bindGroup).draw(n),
    };
    ctx.hook('scene', (pass, frame) => this.#record(pass, frame));
  }

  detach(): void {
    this.#gpu = undefined;
  }

  #record(pass: GPURenderPassEncoder, frame: FrameInfo): void {
    const g = this.#gpu;
    if (!g) return;
    const n = this.#lines.positions.length / 3;
    if (this.#dirty) {
      const data = interleave(this.#lines);
      if (data.byteLength > g.capacity) {
        g.ctx.resources.release(g.vertices);
        g.capacity = data.byteLength * 2;
        g.vertices = g.ctx.resources.buffer(g.ctx.device, { label: `${this.id}-lines`, size: g.capacity, usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST });
      }
      g.ctx.device.queue.writeBuffer(g.vertices, 0, data);
      this.#dirty = false;
    }
    if (n === 0) return;
    frame.clipFromLocal(this.#ecefFromLocal, this.#clip);
    g.ctx.device.queue.writeBuffer(g.clip, 0, this.#clip);
    g.draw(pass, g.vertices, n);
  }
}
