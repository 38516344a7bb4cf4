import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import type { Look } from '../look/look';
import type { ResourceRegistry } from '../gpu/resources';
import { applyTonemap, srgbEncode, tonemapIndex } from './tonemap';

// The last pass: AO and eye-dome lighting multiply the HDR colour, then exposure → tonemap →
// saturation → sRGB encode into the output. Alpha in the scene is the tonemap marker: data
// draws write 1 and are graded and shaded; background (cleared with alpha 0) and annotations
// (alpha 0) are shown exactly as given. The WGSL body calls the TGSL tonemap functions that
// the unit tests check against published values.

export const PresentParams = d.struct({
  /** P[10], P[11], P[14], P[15]: view depth from NDC depth, for any projection. */
  depthFromNdc: d.vec4f,
  exposure: d.f32,
  tonemap: d.u32,
  saturation: d.f32,
  /** bit 0: EDL, bit 1: EDL on points, bit 2: SSAO. */
  flags: d.u32,
  edlStrength: d.f32,
  edlRadius: d.f32,
  aoIntensity: d.f32,
  pad: d.f32,
});

const template = /* wgsl */ `
@group(0) @binding(0) var hdr: texture_2d<f32>;
@group(0) @binding(1) var mask: texture_2d<f32>;
@group(0) @binding(2) var depth: texture_depth_multisampled_2d;
@group(0) @binding(3) var ao: texture_2d<f32>;
@group(0) @binding(4) var<uniform> params: PresentParams;

@vertex fn presentVertex(@builtin(vertex_index) vid: u32) -> @builtin(position) vec4f {
  let x = f32(i32(vid & 1u) * 4 - 1);
  let y = f32(i32(vid >> 1u) * 4 - 1);
  return vec4f(x, y, 0.0, 1.0);
}

/** Distance along the view axis, or 0 where nothing was drawn (reversed-Z clears to 0). */
fn viewDepth(p: vec2i) -> f32 {
  let size = vec2i(textureDimensions(depth));
  let q = clamp(p, vec2i(0), size - 1);
  let ndc = textureLoad(depth, q, 0);
  if (ndc <= 0.0) { return 0.0; }
  let k = params.depthFromNdc;
  return max(-(k.z - ndc * k.w) / (ndc * k.y - k.x), 0.0);
}

const EDL_GAP = 2.0;   // a neighbour over the edge of the geometry counts as this log2 step
const EDL_FLOOR = 0.2; // never fully black

// Potree's response compares the centre with each neighbour, which also darkens a plane seen
// at a grazing angle (half its neighbours are nearer). Comparing with the mean of two
// opposite neighbours measures the bend of log depth instead: zero on any plane, positive
// on the far side of a silhouette and in creases, as the outline should be.
fn edl(p: vec2i, centre: f32) -> f32 {
  let lc = log2(centre);
  var sum = 0.0;
  for (var i = 0; i < 4; i++) {
    let a = f32(i) * 0.7853982;
    let o = vec2i(round(vec2f(cos(a), sin(a)) * params.edlRadius));
    let n1 = viewDepth(p + o);
    let n2 = viewDepth(p - o);
    if (n1 <= 0.0 || n2 <= 0.0) { sum += EDL_GAP; continue; }
    sum += clamp(lc - 0.5 * (log2(n1) + log2(n2)), 0.0, EDL_GAP);
  }
  return max(EDL_FLOOR, exp(-sum / 4.0 * 300.0 * params.edlStrength));
}

/** A 4x4 box over the raw AO, which was computed with a 4x4 rotating kernel. */
fn blurredAo(p: vec2i) -> f32 {
  let size = vec2i(textureDimensions(ao));
  var s = 0.0;
  for (var y = -2; y < 2; y++) {
    for (var x = -2; x < 2; x++) { s += textureLoad(ao, clamp(p + vec2i(x, y), vec2i(0), size - 1), 0).r; }
  }
  return s / 16.0;
}

@fragment fn presentFragment(@builtin(position) pos: vec4f) -> @location(0) vec4f {
  let p = vec2i(pos.xy);
  let c = textureLoad(hdr, p, 0);
  var rgb = c.rgb;
  let isData = c.a > 0.5;
  if (isData) {
    let isMesh = textureLoad(mask, p, 0).r > 0.5;
    let centre = viewDepth(p);
    if ((params.flags & 1u) != 0u && centre > 0.0 && (isMesh || (params.flags & 2u) != 0u)) { rgb *= edl(p, centre); }
    if ((params.flags & 4u) != 0u) { rgb *= mix(1.0, blurredAo(p), params.aoIntensity); }
  }
  var graded = applyTonemap(rgb * params.exposure, params.tonemap);
  let luma = dot(graded, vec3f(0.2126, 0.7152, 0.0722));
  graded = max(mix(vec3f(luma), graded, params.saturation), vec3f(0.0));
  let flat = clamp(c.rgb, vec3f(0.0), vec3f(1.0));
  return vec4f(srgbEncode(mix(flat, graded, clamp(c.a, 0.0, 1.0))), 1.0);
}
`;

export const presentShaderCode = (): string => tgpu.resolve({ template, externals: { PresentParams, applyTonemap, srgbEncode } });

export interface PresentInputs { hdr: GPUTexture; mask: GPUTexture; depth: GPUTexture; ao: GPUTexture }

export class PresentPass {
  readonly #device: GPUDevice;
  readonly #pipeline: GPURenderPipeline;
  readonly #layout: GPUBindGroupLayout;
  readonly #params: GPUBuffer;
  readonly #data = new ArrayBuffer(d.sizeOf(PresentParams));
  readonly #f32 = new Float32Array(this.#data);
  readonly #u32 = new Uint32Array(this.#data);
  #group: GPUBindGroup | undefined;
  #bound: PresentInputs | undefined;

  constructor(device: GPUDevice, reg: ResourceRegistry, outputFormat: GPUTextureFormat) {
    this.#device = device;
    const module = device.createShaderModule({ label: 'present', code: presentShaderCode() });
    this.#layout = device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'unfilterable-float' } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'unfilterable-float' } },
        { binding: 2, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'depth', multisampled: true } },
        { binding: 3, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'unfilterable-float' } },
        { binding: 4, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
      ],
    });
    this.#params = reg.buffer(device, { label: 'present-params', size: this.#data.byteLength, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.#pipeline = device.createRenderPipeline({
      label: 'present',
      layout: device.createPipelineLayout({ bindGroupLayouts: [this.#layout] }),
      vertex: { module, entryPoint: 'presentVertex' },
      fragment: { module, entryPoint: 'presentFragment', targets: [{ format: outputFormat }] },
    });
  }

  /** Writes the look and the projection's depth terms (each frame: near/far move with the eye). */
  setSettings(look: Look, proj: ArrayLike<number>): void {
    const f = this.#f32, u = this.#u32;
    f[0] = proj[10]; f[1] = proj[11]; f[2] = proj[14]; f[3] = proj[15];
    f[4] = look.exposure;
    u[5] = tonemapIndex(look.tonemap);
    f[6] = look.saturation;
    u[7] = (look.edl.enabled ? 1 : 0) | (look.edl.onPoints ? 2 : 0) | (look.ssao.enabled ? 4 : 0);
    f[8] = look.edl.strength;
    f[9] = look.edl.radius;
    f[10] = look.ssao.intensity;
    this.#device.queue.writeBuffer(this.#params, 0, this.#data);
  }

  /** Draws the graded scene into an already-begun pass over the output. */
  record(pass: GPURenderPassEncoder, inputs: PresentInputs): void {
    const b = this.#bound;
    if (!this.#group || !b || b.hdr !== inputs.hdr || b.mask !== inputs.mask || b.depth !== inputs.depth || b.ao !== inputs.ao) {
      this.#group = this.#device.createBindGroup({
        layout: this.#layout,
        entries: [
          { binding: 0, resource: inputs.hdr.createView() },
          { binding: 1, resource: inputs.mask.createView() },
          { binding: 2, resource: inputs.depth.createView() },
          { binding: 3, resource: inputs.ao.createView() },
          { binding: 4, resource: { buffer: this.#params } },
        ],
      });
      this.#bound = { ...inputs };
    }
    pass.setPipeline(this.#pipeline);
    pass.setBindGroup(0, this.#group);
    pass.draw(3);
  }
}
