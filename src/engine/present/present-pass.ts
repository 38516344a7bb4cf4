import tgpu, { type TgpuRoot } from 'typegpu';
import * as d from 'typegpu/data';
import * as std from 'typegpu/std';
import type { ResourceRegistry } from '../gpu/resources';
import { applyTonemap, srgbEncode, tonemapIndex, type Tonemap } from './tonemap';

// The last pass: exposure → tonemap → sRGB encode, from the resolved HDR scene into the
// output. Alpha in the scene is the tonemap marker: data draws write 1 and are graded;
// background (cleared with alpha 0) and annotations (alpha 0) are shown exactly as given.

export const PresentParams = d.struct({
  exposure: d.f32,
  tonemap: d.u32,
});

export const presentLayout = tgpu.bindGroupLayout({
  hdr: { texture: d.texture2d(d.f32) },
  params: { uniform: PresentParams },
});

export const presentFragment = tgpu.fragmentFn({
  in: { pos: d.builtin.position },
  out: d.vec4f,
})((input) => {
  'use gpu';
  const c = std.textureLoad(presentLayout.$.hdr, d.vec2i(input.pos.xy), 0);
  const p = presentLayout.$.params;
  const graded = applyTonemap(std.mul(c.xyz, p.exposure), p.tonemap);
  const flat = std.clamp(c.xyz, d.vec3f(0), d.vec3f(1));
  return d.vec4f(srgbEncode(std.mix(flat, graded, std.clamp(c.w, 0, 1))), 1);
});

const fullScreenVertex = tgpu.vertexFn({
  in: { vid: d.builtin.vertexIndex },
  out: { pos: d.builtin.position },
})((input) => {
  'use gpu';
  const x = d.f32(d.i32(input.vid & 1) * 4 - 1);
  const y = d.f32(d.i32(input.vid >>> 1) * 4 - 1);
  return { pos: d.vec4f(x, y, 0, 1) };
});

export interface PresentSettings {
  exposure: number;
  tonemap: Tonemap;
}

export class PresentPass {
  readonly #root: TgpuRoot;
  readonly #pipeline;
  readonly #params;
  #bindGroup: ReturnType<TgpuRoot['createBindGroup']> | undefined;
  #boundTexture: GPUTexture | undefined;

  constructor(root: TgpuRoot, reg: ResourceRegistry, outputFormat: GPUTextureFormat) {
    this.#root = root;
    this.#params = reg.track(root.createBuffer(PresentParams).$usage('uniform'), 'buffer');
    this.#pipeline = root.createRenderPipeline({
      vertex: fullScreenVertex,
      fragment: presentFragment,
      targets: { format: outputFormat },
    });
  }

  setSettings(s: PresentSettings): void {
    this.#params.write({ exposure: s.exposure, tonemap: tonemapIndex(s.tonemap) });
  }

  /** Draws the tonemapped scene into an already-begun pass over the output. */
  record(pass: GPURenderPassEncoder, hdr: GPUTexture): void {
    if (this.#boundTexture !== hdr || !this.#bindGroup) {
      this.#bindGroup = this.#root.createBindGroup(presentLayout, { hdr: hdr.createView(), params: this.#params });
      this.#boundTexture = hdr;
    }
    this.#pipeline.with(pass).with(this.#bindGroup).draw(3);
  }
}
