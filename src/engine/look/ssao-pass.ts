import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import type { CameraMatrices } from '../../core/camera';
import { invert } from '../../core/mat4';
import type { SceneTarget } from '../frame/scene-target';
import type { ResourceRegistry } from '../gpu/resources';

// Screen-space ambient occlusion: view positions rebuilt from the depth buffer through the
// inverse projection (so orthographic views work too), a normal from neighbouring positions,
// 16 hemisphere samples rotated per pixel on a 4x4 pattern; the present pass blurs the result
// over the same 4x4 and multiplies it into the data pixels.

export const SsaoParams = d.struct({
  proj: d.mat4x4f,
  invProj: d.mat4x4f,
  /** x: radius (m), y: depth bias (m), z, w: viewport px. */
  settings: d.vec4f,
});

const template = /* wgsl */ `
@group(0) @binding(0) var depth: texture_depth_multisampled_2d;
@group(0) @binding(1) var<uniform> params: SsaoParams;

@vertex fn ssaoVertex(@builtin(vertex_index) vid: u32) -> @builtin(position) vec4f {
  return vec4f(f32(i32(vid & 1u) * 4 - 1), f32(i32(vid >> 1u) * 4 - 1), 0.0, 1.0);
}

fn ndcDepth(p: vec2i) -> f32 {
  let size = vec2i(textureDimensions(depth));
  return textureLoad(depth, clamp(p, vec2i(0), size - 1), 0);
}

fn viewPos(p: vec2i, z: f32) -> vec3f {
  let uv = (vec2f(p) + 0.5) / params.settings.zw;
  let ndc = vec4f(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, z, 1.0);
  let v = params.invProj * ndc;
  return v.xyz / v.w;
}

fn hash(n: u32) -> f32 {
  var x = n * 747796405u + 2891336453u;
  x = ((x >> ((x >> 28u) + 4u)) ^ x) * 277803737u;
  return f32((x >> 22u) ^ x) / 4294967295.0;
}

@fragment fn ssaoFragment(@builtin(position) pos: vec4f) -> @location(0) vec4f {
  let p = vec2i(pos.xy);
  let z = ndcDepth(p);
  if (z <= 0.0) { return vec4f(1.0); }
  let c = viewPos(p, z);
  // Normal from the nearer of the two neighbours on each axis (keeps silhouettes sharp).
  let px = viewPos(p + vec2i(1, 0), ndcDepth(p + vec2i(1, 0)));
  let nx = viewPos(p - vec2i(1, 0), ndcDepth(p - vec2i(1, 0)));
  let py = viewPos(p + vec2i(0, 1), ndcDepth(p + vec2i(0, 1)));
  let ny = viewPos(p - vec2i(0, 1), ndcDepth(p - vec2i(0, 1)));
  let dx = select(c - nx, px - c, abs(px.z - c.z) < abs(c.z - nx.z));
  let dy = select(c - ny, py - c, abs(py.z - c.z) < abs(c.z - ny.z));
  var n = normalize(cross(dx, dy));
  if (dot(n, c) > 0.0) { n = -n; }
  let cell = u32(p.x & 3) + 4u * u32(p.y & 3);
  let rot = hash(cell) * 6.2831853;
  var t = normalize(cross(n, vec3f(cos(rot), sin(rot), 0.37)));
  let b = cross(n, t);
  let radius = params.settings.x;
  var occluded = 0.0;
  for (var i = 0u; i < 16u; i++) {
    // Points in the hemisphere, denser near the centre.
    let u = hash(i * 3u + 11u);
    let v = hash(i * 3u + 12u);
    let w = hash(i * 3u + 13u);
    let phi = u * 6.2831853;
    let cosT = sqrt(1.0 - v);
    let sinT = sqrt(v);
    let scale = mix(0.1, 1.0, (f32(i) / 16.0) * (f32(i) / 16.0)) * w;
    let s = (t * cos(phi) * sinT + b * sin(phi) * sinT + n * cosT) * radius * scale;
    let q = c + s;
    let clip = params.proj * vec4f(q, 1.0);
    if (clip.w <= 0.0) { continue; }
    let ndc = clip.xy / clip.w;
    let sp = vec2i(vec2f((ndc.x + 1.0) * 0.5, (1.0 - ndc.y) * 0.5) * params.settings.zw);
    let sz = ndcDepth(sp);
    if (sz <= 0.0) { continue; }
    let surface = viewPos(sp, sz);
    // View space looks down -z: a scene surface with larger z than the sample is in front of it.
    let inRange = smoothstep(0.0, 1.0, radius / max(abs(c.z - surface.z), 1e-6));
    occluded += select(0.0, 1.0, surface.z >= q.z + params.settings.y) * inRange;
  }
  return vec4f(1.0 - occluded / 16.0);
}
`;

export const ssaoShaderCode = (): string => tgpu.resolve({ template, externals: { SsaoParams } });

export class SsaoPass {
  readonly #device: GPUDevice;
  readonly #reg: ResourceRegistry;
  readonly #pipeline: GPURenderPipeline;
  readonly #layout: GPUBindGroupLayout;
  readonly #params: GPUBuffer;
  readonly #data = new Float32Array(d.sizeOf(SsaoParams) / 4);
  readonly #inv = new Float64Array(16);
  #ao: GPUTexture | undefined;
  #group: GPUBindGroup | undefined;
  #depth: GPUTexture | undefined;

  constructor(device: GPUDevice, reg: ResourceRegistry) {
    this.#device = device;
    this.#reg = reg;
    const module = device.createShaderModule({ label: 'ssao', code: ssaoShaderCode() });
    this.#layout = device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'depth', multisampled: true } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
      ],
    });
    this.#params = reg.buffer(device, { label: 'ssao-params', size: this.#data.byteLength, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.#pipeline = device.createRenderPipeline({
      label: 'ssao',
      layout: device.createPipelineLayout({ bindGroupLayouts: [this.#layout] }),
      vertex: { module, entryPoint: 'ssaoVertex' },
      fragment: { module, entryPoint: 'ssaoFragment', targets: [{ format: 'r8unorm' }] },
    });
  }

  /** The AO texture of the last record (1 = unoccluded), sized like the scene target. */
  get texture(): GPUTexture | undefined { return this.#ao; }

  record(encoder: GPUCommandEncoder, target: SceneTarget, camera: CameraMatrices, radius: number): GPUTexture {
    if (!this.#ao || this.#ao.width !== target.width || this.#ao.height !== target.height) {
      if (this.#ao) this.#reg.release(this.#ao);
      this.#ao = this.#reg.texture(this.#device, {
        label: 'ssao', size: { width: target.width, height: target.height }, format: 'r8unorm',
        usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.TEXTURE_BINDING,
      });
      this.#group = undefined;
    }
    if (!this.#group || this.#depth !== target.depth) {
      this.#group = this.#device.createBindGroup({
        layout: this.#layout,
        entries: [{ binding: 0, resource: target.depth.createView() }, { binding: 1, resource: { buffer: this.#params } }],
      });
      this.#depth = target.depth;
    }
    this.#data.set(camera.proj, 0);
    this.#data.set(invert(this.#inv, camera.proj) ?? camera.proj, 16);
    this.#data[32] = radius; this.#data[33] = radius * 0.02; this.#data[34] = target.width; this.#data[35] = target.height;
    this.#device.queue.writeBuffer(this.#params, 0, this.#data);
    const pass = encoder.beginRenderPass({
      label: 'ssao',
      colorAttachments: [{ view: this.#ao.createView(), loadOp: 'clear', storeOp: 'store', clearValue: { r: 1, g: 1, b: 1, a: 1 } }],
    });
    pass.setPipeline(this.#pipeline);
    pass.setBindGroup(0, this.#group);
    pass.draw(3);
    pass.end();
    return this.#ao;
  }
}
