import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import * as std from 'typegpu/std';

// Pinhole back-projection of a depth image into its camera's optical frame (ROS REP 103
// camera convention: x right, y down, z forward along the optical axis).
//
// Pixel convention (ROS/OpenCV): pixel (u, v) is column u, row v, and its centre sits at the
// integer coordinate (u, v) — the same coordinates the calibration's cx, cy are stated in. So
// there is no +0.5: X = (u − cx)·Z/fx, Y = (v − cy)·Z/fy, Z = depth. A calibration made with
// pixel centres at half-integers would shift every point by half a pixel; ROS drivers, image_geometry
// and depth_image_proc all use integer centres.
//
// With a stride s the cloud takes every s-th column of every s-th row, starting at (0, 0):
// point slot i is pixel ((i mod cols)·s, ⌊i / cols⌋·s) with cols = ⌈width / s⌉. The CPU
// reference and the shader read the same slots, so they make the same points.

/** Pinhole intrinsics in pixels, in the convention above. */
export interface PinholeIntrinsics {
  fx: number;
  fy: number;
  cx: number;
  cy: number;
}

/** Columns and rows of point slots a stride leaves, and their count (the GPU draws them all). */
export function pointSlots(width: number, height: number, stride = 1): { cols: number; rows: number; count: number } {
  if (!Number.isInteger(stride) || stride < 1) throw new RangeError(`stride must be a whole number ≥ 1, got ${stride}`);
  const cols = Math.ceil(width / stride);
  const rows = Math.ceil(height / stride);
  return { cols, rows, count: cols * rows };
}

/**
 * CPU reference: the points of every valid (finite) depth pixel on the stride's grid, as packed
 * x, y, z triples in metres (length = 3 × valid pixels). `depth` is row-major metres,
 * `width × height`, NaN for no return (as decodeDepthImage makes it). The z of each point is
 * its depth, so colour by depth reads every third value.
 */
export function backProject(depth: Float32Array, width: number, height: number, k: PinholeIntrinsics, stride = 1): Float32Array {
  if (depth.length < width * height) throw new RangeError(`depth has ${depth.length} pixels, ${width}×${height} needs ${width * height}`);
  const { count } = pointSlots(width, height, stride);
  const out = new Float32Array(3 * count);
  let n = 0;
  for (let v = 0; v < height; v += stride) {
    const y = (v - k.cy) / k.fy;
    for (let u = 0; u < width; u += stride) {
      const z = depth[v * width + u];
      if (!Number.isFinite(z)) continue;
      out[n++] = ((u - k.cx) / k.fx) * z;
      out[n++] = y * z;
      out[n++] = z;
    }
  }
  return n === out.length ? out : out.slice(0, n);
}

/**
 * What the depth-cloud shader reads, one uniform per image: the intrinsics, the image size,
 * the stride, and `depthScale`, metres per stored unit (1 for metres or 32FC1, 0.001 for
 * 16UC1 millimetres uploaded as they are).
 */
export const DepthCloudParams = d.struct({
  fx: d.f32,
  fy: d.f32,
  cx: d.f32,
  cy: d.f32,
  width: d.u32,
  height: d.u32,
  stride: d.u32,
  depthScale: d.f32,
});
export type DepthCloudParams = d.Infer<typeof DepthCloudParams>;

/** The uniform's values for an image, its intrinsics, a stride and a depth scale. */
export function depthCloudParams(k: PinholeIntrinsics, width: number, height: number, depthScale = 1, stride = 1): DepthCloudParams {
  pointSlots(width, height, stride);
  return DepthCloudParams({ fx: k.fx, fy: k.fy, cx: k.cx, cy: k.cy, width, height, stride, depthScale });
}

/** The pixel of point slot `index` (see the stride rule above). */
export const slotPixel = tgpu.fn([DepthCloudParams, d.u32], d.vec2u)((p, index) => {
  'use gpu';
  const cols = std.intdiv(p.width + p.stride - 1, p.stride);
  return d.vec2u((index % cols) * p.stride, std.intdiv(index, cols) * p.stride);
});

/**
 * Whether the bits of a 32-bit float depth are a return: a finite depth in front of the camera
 * (0 < bits < +Inf's). WGSL assumes finite maths, so the shader must tell no-return apart by
 * its bits before any arithmetic; 16-bit millimetres have 0 for no return instead.
 */
export const isFloatDepthReturn = tgpu.fn([d.u32], d.bool)((bits) => {
  'use gpu';
  return bits > 0 && bits < 0x7f800000;
});

/** The optical-frame point of a pixel holding `stored` depth units (a return: see above). */
export const backProjectPixel = tgpu.fn([DepthCloudParams, d.vec2u, d.f32], d.vec3f)((p, pixel, stored) => {
  'use gpu';
  const z = stored * p.depthScale;
  return d.vec3f(((d.f32(pixel.x) - p.cx) / p.fx) * z, ((d.f32(pixel.y) - p.cy) / p.fy) * z, z);
});
