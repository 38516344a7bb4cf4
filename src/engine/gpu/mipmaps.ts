import tgpu, { type TgpuRoot } from 'typegpu';
import * as d from 'typegpu/data';
import * as std from 'typegpu/std';

// Mip chains generated on the GPU: each level is a linear-filtered draw of the level above.
// One pipeline per renderer (and per format), shared by every texture it uploads.

const mipLayout = tgpu.bindGroupLayout({
  src: { texture: d.texture2d(d.f32) },
  smp: { sampler: 'filtering' },
});

const mipVertex = tgpu.vertexFn({
  in: { vid: d.builtin.vertexIndex },
  out: { pos: d.builtin.position, uv: d.vec2f },
})((i) => {
  'use gpu';
  const x = d.f32(d.i32(i.vid & 1) * 4 - 1);
  const y = d.f32(d.i32(i.vid >>> 1) * 4 - 1);
  return { pos: d.vec4f(x, y, 0, 1), uv: d.vec2f((x + 1) * 0.5, (1 - y) * 0.5) };
});

const mipFragment = tgpu.fragmentFn({ in: { uv: d.vec2f }, out: d.vec4f })((i) => {
  'use gpu';
  return std.textureSample(mipLayout.$.src, mipLayout.$.smp, i.uv);
});

export const mipLevelCount = (w: number, h: number): number => Math.floor(Math.log2(Math.max(w, h, 1))) + 1;

export class MipmapGenerator {
  readonly #pipelines = new Map<GPUTextureFormat, ReturnType<MipmapGenerator['create']>>();
  readonly #sampler: GPUSampler;

  constructor(private readonly root: TgpuRoot) {
    this.#sampler = root.device.createSampler({ minFilter: 'linear', magFilter: 'linear' });
  }

  private create(format: GPUTextureFormat) {
    return this.root.createRenderPipeline({ vertex: mipVertex, fragment: mipFragment, targets: { format } });
  }

  /** Fills levels 1… of `texture` from level 0 (needs RENDER_ATTACHMENT and TEXTURE_BINDING). */
  generate(texture: GPUTexture): void {
    if (texture.mipLevelCount < 2) return;
    let pipeline = this.#pipelines.get(texture.format);
    if (!pipeline) this.#pipelines.set(texture.format, (pipeline = this.create(texture.format)));
    const encoder = this.root.device.createCommandEncoder({ label: 'mipmaps' });
    for (let level = 1; level < texture.mipLevelCount; level++) {
      const src = texture.createView({ baseMipLevel: level - 1, mipLevelCount: 1 });
      const dst = texture.createView({ baseMipLevel: level, mipLevelCount: 1 });
      const group = this.root.createBindGroup(mipLayout, { src, smp: this.#sampler });
      const pass = encoder.beginRenderPass({ colorAttachments: [{ view: dst, loadOp: 'clear', storeOp: 'store' }] });
      pipeline.with(pass).with(group).draw(3);
      pass.end();
    }
    this.root.device.queue.submit([encoder.finish()]);
  }
}
