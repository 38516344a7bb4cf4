import tgpu from 'typegpu';
import * as d from 'typegpu/data';

// The tile shader, in WGSL through TypeGPU: the structs are TypeGPU schemas (one definition
// for the shader and the buffers), the body is WGSL because tiles bind per-draw textures in a
// second group, which the raw pass binds directly.

export const TileMaterial = d.struct({
  /** Linear baseColorFactor. */
  baseColor: d.vec4f,
  /** x: has texture, y: unlit (points, lines), z, w: unused. */
  flags: d.vec4f,
});

export const TileLight = d.struct({
  /** Unit direction to the sun, ECEF. */
  sunDir: d.vec3f,
  sunIntensity: d.f32,
  ambient: d.f32,
});

const template = /* wgsl */ `
@group(0) @binding(0) var<storage, read> xforms: array<mat4x4f>;
@group(0) @binding(1) var<uniform> light: TileLight;
@group(1) @binding(0) var baseColorTexture: texture_2d<f32>;
@group(1) @binding(1) var baseColorSampler: sampler;
@group(1) @binding(2) var<uniform> material: TileMaterial;

struct VertexOut {
  @builtin(position) pos: vec4f,
  @location(0) normal: vec3f,
  @location(1) uv: vec2f,
  @location(2) color: vec4f,
}

@vertex fn tileVertex(
  @location(0) position: vec3f,
  @location(1) normal: vec3f,
  @location(2) uv: vec2f,
  @location(3) color: vec4f,
  @builtin(instance_index) slot: u32,
) -> VertexOut {
  var out: VertexOut;
  out.pos = xforms[slot] * vec4f(position, 1.0);
  out.normal = normal;
  out.uv = uv;
  out.color = color;
  return out;
}

struct FragmentOut {
  @location(0) color: vec4f,
  @location(1) mask: vec4f,
}

@fragment fn tileFragment(in: VertexOut, @builtin(front_facing) front: bool) -> FragmentOut {
  var albedo = material.baseColor * in.color;
  if (material.flags.x > 0.5) {
    albedo = albedo * textureSample(baseColorTexture, baseColorSampler, in.uv);
  }
  var lit = albedo.rgb;
  let len = length(in.normal);
  if (material.flags.y < 0.5 && len > 0.0) {
    var n = in.normal / len;
    if (!front) { n = -n; }
    lit = albedo.rgb * (light.ambient + light.sunIntensity * max(dot(n, light.sunDir), 0.0));
  }
  var out: FragmentOut;
  out.color = vec4f(lit, 1.0);
  out.mask = vec4f(1.0, 0.0, 0.0, 0.0);
  return out;
}
`;

export const tileShaderCode = (): string => tgpu.resolve({ template, externals: { TileMaterial, TileLight } });
