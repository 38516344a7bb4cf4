import type { ResourceRegistry } from '../gpu/resources';

// The HDR scene target: MSAA linear colour (alpha = tonemap marker), an R8 is-mesh mask and
// reversed-Z depth, resolved into single-sample textures the screen-space passes read.

export const HDR_FORMAT: GPUTextureFormat = 'rgba16float';
export const MASK_FORMAT: GPUTextureFormat = 'r8unorm';
export const DEPTH_FORMAT: GPUTextureFormat = 'depth32float';
export const SCENE_SAMPLES = 4;

/** Reversed-Z: near is 1, far is 0, so the depth clear is 0 and the test is `greater`. */
export const REVERSED_Z_DEPTH: GPUDepthStencilState = {
  format: DEPTH_FORMAT,
  depthWriteEnabled: true,
  depthCompare: 'greater',
};

export interface SceneTarget {
  readonly width: number;
  readonly height: number;
  readonly color: GPUTexture;
  readonly mask: GPUTexture;
  readonly depth: GPUTexture;
  readonly resolvedColor: GPUTexture;
  readonly resolvedMask: GPUTexture;
}

export function createSceneTarget(device: GPUDevice, reg: ResourceRegistry, width: number, height: number): SceneTarget {
  const size = { width, height };
  const attach = GPUTextureUsage.RENDER_ATTACHMENT;
  const sampled = GPUTextureUsage.TEXTURE_BINDING;
  // MSAA colour attachments are render-only: wgpu on lavapipe silently skipped the resolve of
  // a multisampled colour texture that also had TEXTURE_BINDING. Depth is never resolved, so
  // it may be bound: the look passes (EDL, SSAO) read sample 0 of it.
  const msaa = (label: string, format: GPUTextureFormat, extra = 0) =>
    reg.texture(device, { label, size, format, sampleCount: SCENE_SAMPLES, usage: attach | extra });
  const single = (label: string, format: GPUTextureFormat) =>
    reg.texture(device, { label, size, format, usage: attach | sampled | GPUTextureUsage.COPY_SRC });
  return {
    width,
    height,
    color: msaa('scene-hdr-msaa', HDR_FORMAT),
    mask: msaa('scene-mask-msaa', MASK_FORMAT),
    depth: msaa('scene-depth-msaa', DEPTH_FORMAT, sampled),
    resolvedColor: single('scene-hdr', HDR_FORMAT),
    resolvedMask: single('scene-mask', MASK_FORMAT),
  };
}

export function releaseSceneTarget(reg: ResourceRegistry, t: SceneTarget | undefined): void {
  if (!t) return;
  for (const tex of [t.color, t.mask, t.depth, t.resolvedColor, t.resolvedMask]) reg.release(tex);
}

/**
 * Colour targets every scene-pass pipeline declares, keyed as the fragment outputs are
 * (`color` at location 0, `mask` at 1); only mesh draws write the mask.
 */
export function sceneColorTargets(opts: { blend?: GPUBlendState; writesMask?: boolean } = {}): {
  color: GPUColorTargetState;
  mask: GPUColorTargetState;
} {
  return {
    color: { format: HDR_FORMAT, ...(opts.blend ? { blend: opts.blend } : {}) },
    mask: { format: MASK_FORMAT, writeMask: opts.writesMask ? GPUColorWrite.ALL : 0 },
  };
}

/** The scene pass: background in linear light with alpha 0 (presented untouched), depth 0. */
export function scenePassDescriptor(t: SceneTarget, background: readonly [number, number, number]): GPURenderPassDescriptor {
  return {
    label: 'scene',
    colorAttachments: [
      {
        view: t.color.createView(),
        resolveTarget: t.resolvedColor.createView(),
        clearValue: { r: background[0], g: background[1], b: background[2], a: 0 },
        loadOp: 'clear',
        storeOp: 'discard',
      },
      {
        view: t.mask.createView(),
        resolveTarget: t.resolvedMask.createView(),
        clearValue: { r: 0, g: 0, b: 0, a: 0 },
        loadOp: 'clear',
        storeOp: 'discard',
      },
    ],
    depthStencilAttachment: {
      view: t.depth.createView(),
      depthClearValue: 0,
      depthLoadOp: 'clear',
      depthStoreOp: 'store',
    },
  };
}
