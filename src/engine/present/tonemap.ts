import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import * as std from 'typegpu/std';

// Display transforms, written once in TGSL: they run in the present shader and, through
// TypeGPU's CPU implementation, in unit tests against published reference values.

export const TONEMAPS = ['none', 'aces', 'agx', 'neutral'] as const;
export type Tonemap = (typeof TONEMAPS)[number];
export const tonemapIndex = (t: Tonemap): number => TONEMAPS.indexOf(t);

/** IEC 61966-2-1 sRGB transfer function, linear → encoded, per channel. */
export const srgbEncode = tgpu.fn([d.vec3f], d.vec3f)((c) => {
  'use gpu';
  const x = std.clamp(c, d.vec3f(0), d.vec3f(1));
  const lo = std.mul(x, 12.92);
  const hi = std.sub(std.mul(std.pow(x, d.vec3f(1 / 2.4)), 1.055), d.vec3f(0.055));
  return std.select(hi, lo, std.le(x, d.vec3f(0.0031308)));
});

/** Clamp only: what the HDR buffer holds is shown as it is. */
export const tonemapNone = tgpu.fn([d.vec3f], d.vec3f)((c) => {
  'use gpu';
  return std.clamp(c, d.vec3f(0), d.vec3f(1));
});

// Stephen Hill's fit of the ACES RRT+ODT (sRGB 100 nits), input/output matrices in rows.
const acesRrtOdt = tgpu.fn([d.vec3f], d.vec3f)((v) => {
  'use gpu';
  const a = std.sub(std.mul(v, std.add(v, d.vec3f(0.0245786))), d.vec3f(0.000090537));
  const b = std.add(std.mul(v, std.add(std.mul(v, 0.983729), d.vec3f(0.432951))), d.vec3f(0.238081));
  return std.div(a, b);
});

export const tonemapAces = tgpu.fn([d.vec3f], d.vec3f)((c) => {
  'use gpu';
  const i = d.vec3f(
    0.59719 * c.x + 0.35458 * c.y + 0.04823 * c.z,
    0.076 * c.x + 0.90834 * c.y + 0.01566 * c.z,
    0.0284 * c.x + 0.13383 * c.y + 0.83777 * c.z,
  );
  const f = acesRrtOdt(i);
  const o = d.vec3f(
    1.60475 * f.x - 0.53108 * f.y - 0.07367 * f.z,
    -0.10208 * f.x + 1.10813 * f.y - 0.00605 * f.z,
    -0.00327 * f.x - 0.07276 * f.y + 1.07602 * f.z,
  );
  return std.clamp(o, d.vec3f(0), d.vec3f(1));
});

// AgX (Troy Sobotka), in the compact form with a 6th-order contrast polynomial.
// Inset matrix (linear sRGB → AgX log domain) and its inverse, written row by row.
const agxContrast = tgpu.fn([d.vec3f], d.vec3f)((x) => {
  'use gpu';
  const x2 = std.mul(x, x);
  const x4 = std.mul(x2, x2);
  const t6 = std.mul(std.mul(x4, x2), 15.5);
  const t5 = std.mul(std.mul(x4, x), -40.14);
  const t4 = std.mul(x4, 31.96);
  const t3 = std.mul(std.mul(x2, x), -6.868);
  const t2 = std.mul(x2, 0.4298);
  const t1 = std.mul(x, 0.1191);
  return std.add(std.add(std.add(t6, t5), std.add(t4, t3)), std.add(std.add(t2, t1), d.vec3f(-0.00232)));
});

export const tonemapAgx = tgpu.fn([d.vec3f], d.vec3f)((c) => {
  'use gpu';
  const minEv = -12.47393;
  const maxEv = 4.026069;
  const v = d.vec3f(
    0.842479062253094 * c.x + 0.0784335999999992 * c.y + 0.0792237451477643 * c.z,
    0.0423282422610123 * c.x + 0.878468636469772 * c.y + 0.0791661274605434 * c.z,
    0.0423756549057051 * c.x + 0.0784336 * c.y + 0.879142973793104 * c.z,
  );
  const logv = std.clamp(std.log2(std.max(v, d.vec3f(1e-10))), d.vec3f(minEv), d.vec3f(maxEv));
  const n = std.div(std.sub(logv, d.vec3f(minEv)), maxEv - minEv);
  const s = agxContrast(n);
  const o = d.vec3f(
    1.19687900512017 * s.x - 0.0980208811401368 * s.y - 0.0990297440797205 * s.z,
    -0.0528968517574562 * s.x + 1.15190312990417 * s.y - 0.0989611768448433 * s.z,
    -0.0529716355144438 * s.x - 0.0980434501171241 * s.y + 1.15107367264116 * s.z,
  );
  // The AgX base look ends in a display-encoded value; return it to linear for the sRGB encode.
  return std.pow(std.clamp(o, d.vec3f(0), d.vec3f(1)), d.vec3f(2.2));
});

/** Khronos PBR Neutral (2024): hue-preserving, identity below ~0.76 apart from a toe. */
export const tonemapNeutral = tgpu.fn([d.vec3f], d.vec3f)((c) => {
  'use gpu';
  const start = 0.76;
  const desat = 0.15;
  const x = std.min(c.x, std.min(c.y, c.z));
  let offset = d.f32(0.04);
  if (x < 0.08) {
    offset = x - 6.25 * x * x;
  }
  const col = std.sub(c, d.vec3f(offset));
  const peak = std.max(col.x, std.max(col.y, col.z));
  if (peak < start) {
    return col;
  }
  const dd = 1 - start;
  const newPeak = 1 - (dd * dd) / (peak + dd - start);
  const scaled = std.mul(col, newPeak / peak);
  const g = 1 - 1 / (desat * (peak - newPeak) + 1);
  return std.mix(scaled, d.vec3f(newPeak), g);
});

/** The whole display transform of one HDR value; `op` is an index into TONEMAPS. */
export const applyTonemap = tgpu.fn([d.vec3f, d.u32], d.vec3f)((c, op) => {
  'use gpu';
  const x = std.max(c, d.vec3f(0));
  if (op === 1) {
    return tonemapAces(x);
  }
  if (op === 2) {
    return tonemapAgx(x);
  }
  if (op === 3) {
    return tonemapNeutral(x);
  }
  return tonemapNone(x);
});
