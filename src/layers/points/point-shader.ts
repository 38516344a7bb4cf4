import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import { floatKeyGpu } from './float-key';
import { backProjectPixel, DepthCloudParams, isFloatDepthReturn, slotPixel } from '../depth/back-project';

// The point shader, in WGSL through TypeGPU. A cloud is bound as the message's own bytes
// (array<u32>): each point is `strideWords` words, x/y/z/colour read at their word offsets and
// bitcast, so a little-endian float32 cloud reaches the GPU with no CPU pass over its points.
// The CPU fallback packs other layouts into the same shape (x, y, z, colour word). Each point
// is a screen-aligned quad (6 vertices, instanced), sized in pixels or metres.

export const COLOR_KIND = { solid: 0, scalarF32: 1, rgb: 2, rgba: 3, axis: 4, scalarU8: 5, scalarI8: 6, scalarU16: 7, scalarI16: 8, scalarU32: 9, scalarI32: 10 } as const;

export const CloudParams = d.struct({
  clipFromCloud: d.mat4x4f,
  /** Fixed-frame axis row for colour-by-axis: value = dot(axisRow.xyz, p) + axisRow.w. */
  axisRow: d.vec4f,
  solid: d.vec4f,
  /** x: range min, y: range max (colormap domain), z: point size, w: 1 = size in metres. */
  style: d.vec4f,
  /** x, y: viewport px; z: px per metre at unit depth (proj[1][1] * height / 2); w: 1 = round. */
  view: d.vec4f,
  strideWords: d.u32,
  xWord: d.u32,
  yWord: d.u32,
  zWord: d.u32,
  colorWord: d.u32,
  colorKind: d.u32,
  /** Byte of the colour word a sub-word scalar starts at (little-endian). */
  colorByte: d.u32,
  count: d.u32,
  /** A depth image back-projected here (stride > 0), else stride 0: a packed cloud. */
  depth: DepthCloudParams,
});

const template = /* wgsl */ `
@group(0) @binding(0) var<storage, read> colormap: array<vec4f, 256>;
@group(1) @binding(0) var<storage, read> words: array<u32>;
@group(1) @binding(1) var<uniform> cloud: CloudParams;

struct VertexOut {
  @builtin(position) pos: vec4f,
  @location(0) color: vec4f,
  @location(1) corner: vec2f,
}

const CORNERS = array<vec2f, 6>(vec2f(-1, -1), vec2f(1, -1), vec2f(1, 1), vec2f(-1, -1), vec2f(1, 1), vec2f(-1, 1));

fn isFinite(v: f32) -> bool {
  // Exponent all ones is Inf or NaN.
  return (bitcast<u32>(v) & 0x7f800000u) != 0x7f800000u;
}

fn subword(w: u32, byteIndex: u32, bits: u32, signed: bool) -> f32 {
  let shift = byteIndex * 8u;
  let raw = (w >> shift) & ((1u << bits) - 1u);
  if (signed) {
    let m = 1u << (bits - 1u);
    return f32(i32(raw ^ m) - i32(m));
  }
  return f32(raw);
}

fn srgbToLinear(c: vec3f) -> vec3f {
  return select(pow((c + 0.055) / 1.055, vec3f(2.4)), c / 12.92, c <= vec3f(0.04045));
}

fn mapScalar(v: f32) -> vec4f {
  let span = max(cloud.style.y - cloud.style.x, 1e-20);
  let t = clamp((v - cloud.style.x) / span, 0.0, 1.0) * 255.0;
  let i = u32(floor(t));
  return mix(colormap[i], colormap[min(i + 1u, 255u)], fract(t));
}

/** The scalar a colormap shows: a field (any word type) or a fixed-frame axis. */
fn pointScalar(base: u32, p: vec3f) -> f32 {
  let k = cloud.colorKind;
  if (k == 4u) { return dot(cloud.axisRow.xyz, p) + cloud.axisRow.w; }
  let w = words[base + cloud.colorWord];
  switch k {
    case 1u: { return bitcast<f32>(w); }
    case 5u: { return subword(w, cloud.colorByte, 8u, false); }
    case 6u: { return subword(w, cloud.colorByte, 8u, true); }
    case 7u: { return subword(w, cloud.colorByte, 16u, false); }
    case 8u: { return subword(w, cloud.colorByte, 16u, true); }
    case 9u: { return f32(w); }
    default: { return f32(bitcast<i32>(w)); }
  }
}

fn pointColor(base: u32, p: vec3f) -> vec4f {
  let k = cloud.colorKind;
  if (k == 0u) { return cloud.solid; }
  if (k == 2u || k == 3u) {
    // Packed 0xAARRGGBB (PointCloud2 rgb/rgba), sRGB-encoded bytes.
    let w = words[base + cloud.colorWord];
    let c = vec3f(f32((w >> 16u) & 255u), f32((w >> 8u) & 255u), f32(w & 255u)) / 255.0;
    let a = select(1.0, f32((w >> 24u) & 255u) / 255.0, k == 3u);
    return vec4f(srgbToLinear(c), a);
  }
  return mapScalar(pointScalar(base, p));
}

/** Where point ii's record starts: its slot, or for a depth image its pixel. */
fn pointBase(ii: u32) -> u32 {
  if (cloud.depth.stride == 0u) { return ii * cloud.strideWords; }
  let px = slotPixel(cloud.depth, ii);
  return px.y * cloud.depth.width + px.x;
}

/** The point, or NaN where it is no point (no depth return). */
fn pointAt(ii: u32, base: u32) -> vec3f {
  if (cloud.depth.stride == 0u) {
    return vec3f(bitcast<f32>(words[base + cloud.xWord]), bitcast<f32>(words[base + cloud.yWord]), bitcast<f32>(words[base + cloud.zWord]));
  }
  let bits = words[base];
  // A NaN made at run time (a constant NaN is a compile error): the callers cull it.
  if (!isFloatDepthReturn(bits)) { return vec3f(bitcast<f32>(bits | 0x7fc00000u)); }
  return backProjectPixel(cloud.depth, slotPixel(cloud.depth, ii), bitcast<f32>(bits));
}

@vertex fn pointVertex(@builtin(vertex_index) vi: u32, @builtin(instance_index) ii: u32) -> VertexOut {
  var out: VertexOut;
  let base = pointBase(ii);
  let p = pointAt(ii, base);
  let corner = CORNERS[vi];
  out.corner = corner;
  if (!isFinite(p.x) || !isFinite(p.y) || !isFinite(p.z)) {
    out.pos = vec4f(0.0, 0.0, -2.0, 1.0); // outside the clip volume: culled
    return out;
  }
  if (cloud.colorKind == 1u && !isFinite(bitcast<f32>(words[base + cloud.colorWord]))) {
    out.pos = vec4f(0.0, 0.0, -2.0, 1.0); // an invalid point (non-dense clouds mark them so)
    return out;
  }
  let clip = cloud.clipFromCloud * vec4f(p, 1.0);
  var sizePx = cloud.style.z;
  if (cloud.style.w > 0.5) { sizePx = cloud.style.z * cloud.view.z / max(clip.w, 1e-6); }
  sizePx = max(sizePx, 1.0);
  out.pos = vec4f(clip.xy + corner * sizePx / cloud.view.xy * clip.w, clip.zw);
  out.color = pointColor(base, p);
  return out;
}

/** One-pixel points as a point list: one vertex per point instead of a two-triangle quad. */
@vertex fn pointVertexList(@builtin(vertex_index) vi: u32) -> VertexOut {
  var out: VertexOut;
  let base = pointBase(vi);
  let p = pointAt(vi, base);
  out.corner = vec2f(0.0);
  let invalidScalar = cloud.colorKind == 1u && !isFinite(bitcast<f32>(words[base + cloud.colorWord]));
  if (!isFinite(p.x) || !isFinite(p.y) || !isFinite(p.z) || invalidScalar) {
    out.pos = vec4f(0.0, 0.0, -2.0, 1.0);
    return out;
  }
  out.pos = cloud.clipFromCloud * vec4f(p, 1.0);
  out.color = pointColor(base, p);
  return out;
}

struct FragmentOut {
  @location(0) color: vec4f,
  @location(1) mask: vec4f,
}

@fragment fn pointFragment(in: VertexOut) -> FragmentOut {
  if (cloud.view.w > 0.5 && dot(in.corner, in.corner) > 1.0) { discard; }
  var out: FragmentOut;
  // Data, not annotation: alpha 1 so exposure and the tonemap apply.
  out.color = vec4f(in.color.rgb, 1.0);
  out.mask = vec4f(0.0);
  return out;
}
`;

const boundsTemplate = /* wgsl */ `
@group(2) @binding(0) var<storage, read_write> bounds: array<atomic<u32>, 2>;

/** Min and max of the colour scalar as order-preserving keys: one atomic pair, no sort. */
@compute @workgroup_size(256) fn boundsMain(@builtin(global_invocation_id) id: vec3u) {
  if (id.x >= cloud.count) { return; }
  let base = pointBase(id.x);
  let p = pointAt(id.x, base);
  if (!isFinite(p.x) || !isFinite(p.y) || !isFinite(p.z)) { return; }
  let v = pointScalar(base, p);
  if (!isFinite(v)) { return; }
  let key = floatKeyGpu(v);
  atomicMin(&bounds[0], key);
  atomicMax(&bounds[1], key);
}
`;

export const pointBoundsShaderCode = (): string =>
  tgpu.resolve({ template: template.replace(/@vertex[\s\S]*$/, '') + boundsTemplate, externals: { CloudParams, floatKeyGpu, slotPixel, backProjectPixel, isFloatDepthReturn } });

export const pointShaderCode = (): string => tgpu.resolve({ template, externals: { CloudParams, slotPixel, backProjectPixel, isFloatDepthReturn } });
