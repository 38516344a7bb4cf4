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

export class LineLayer implements Layer {
  readonly #clip = new Float32Array(16);
  #gpu: { ctx: LayerContext; draw: (pass: GPURenderPassEncoder) => void; clip: GPUBuffer } | undefined;

  constructor(readonly id: string, readonly lines: LineSet, readonly ecefFromLocal: ArrayLike<number>) {}

  attach(ctx: LayerContext): void {
    const { device, root, resources } = ctx;
    const n = this.lines.positions.length / 3;
    const data = new Float32Array(n * 6);
    for (let i = 0; i < n; i++) {
      data.set(this.lines.positions.subarray(i * 3, i * 3 + 3), i * 6);
      data.set(this.lines.colors.subarray(i * 3, i * 3 + 3), i * 6 + 3);
    }
    const vertices = resources.buffer(device, { label: `${this.id}-lines`, size: Math.max(data.byteLength, 16), usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST });
    device.queue.writeBuffer(vertices, 0, data);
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
      ctx,
      clip,
      draw: (pass) => pipeline.with(pass).with(lineVertexLayout, vertices).with(bindGroup).draw(n),
    };
    ctx.hook('scene', (pass, frame) => this.#record(pass, frame));
  }

  detach(): void {
    this.#gpu = undefined;
  }

  #record(pass: GPURenderPassEncoder, frame: FrameInfo): void {
    const g = this.#gpu;
    if (!g) return;
    frame.clipFromLocal(this.ecefFromLocal, this.#clip);
    g.ctx.device.queue.writeBuffer(g.clip, 0, this.#clip);
    g.draw(pass);
  }
}
