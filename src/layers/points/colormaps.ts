// Colormaps for scalar point colouring. Every map is defined in sRGB-encoded values, as the
// published tables are (they are meant to be displayed as they are), and sampleColormap
// converts to linear light, because the scene is shaded and tonemapped in linear light and
// the present pass encodes to sRGB again: a colormap pixel over a neutral tonemap comes out
// at its published colour.
//
// - turbo: Google's Turbo (Mikhailov 2019). Its 256-entry sRGB table sampled every 8th entry
//   (plus the last), 8-bit, linearly interpolated: within 2/255 of the full table. (The
//   published 6th-order polynomial strays up to 0.12 near the ends, so it is not used.)
// - viridis, plasma: matplotlib's maps as Matt Zucker's degree-6 polynomial fits (CC0),
//   within about one 8-bit step of the reference data.
// - grayscale: black to white, even steps in sRGB (so they look even).
// - rainbow: hue from magenta (t = 0) through blue, cyan, green, yellow to red (t = 1) at full
//   saturation, the ordering robotics viewers use for intensity.

export const colormapNames = ['turbo', 'viridis', 'plasma', 'grayscale', 'rainbow'] as const;
export type ColormapName = (typeof colormapNames)[number];

export function isColormapName(name: string): name is ColormapName {
  return (colormapNames as readonly string[]).includes(name);
}

type Rgb = [number, number, number];

const TURBO_STOPS =
  '30123b392a734040a24456c7466be34680f64294ff37a8fa28bceb1ccdd818ddc21fe9af32f2984ef97d6dfe628bff4b' +
  'a4fc3cb9f635cdec34dfdf37eecf3af8be39fdac34fe962bfb7e21f46617eb500edf3f08d02f05be2102a91601920b017a0403';
/** Stop k is entry min(8k, 255) of the 256-entry table. */
const turboTable = Array.from({ length: TURBO_STOPS.length / 6 }, (_, k) =>
  [0, 1, 2].map((c) => parseInt(TURBO_STOPS.slice(k * 6 + c * 2, k * 6 + c * 2 + 2), 16) / 255) as Rgb);

function turbo(t: number): Rgb {
  const x = t * 255;
  const k = Math.min(Math.floor(x / 8), turboTable.length - 2);
  const lo = k * 8, hi = Math.min(lo + 8, 255);
  const u = (x - lo) / (hi - lo);
  const a = turboTable[k], b = turboTable[k + 1];
  return [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u];
}

// Coefficients c0..c6 per channel; value = c0 + t(c1 + t(c2 + ... t c6)).
const VIRIDIS: Rgb[] = [
  [0.2777273272234177, 0.005407344544966578, 0.3340998053353061],
  [0.1050930431085774, 1.404613529898575, 1.384590162594685],
  [-0.3308618287255563, 0.214847559468213, 0.09509516302823659],
  [-4.634230498983486, -5.799100973351585, -19.33244095627987],
  [6.228269936347081, 14.17993336680509, 56.69055260068105],
  [4.776384997670288, -13.74514537774601, -65.35303263337234],
  [-5.435455855934631, 4.645852612178535, 26.3124352495832],
];
const PLASMA: Rgb[] = [
  [0.05873234392399702, 0.02333670892565664, 0.5433401826748754],
  [2.176514634195958, 0.2383834171260182, 0.7539604599784036],
  [-2.689460476458034, -7.455851135738909, 3.110799939717086],
  [6.130348345893603, 42.3461881477227, -28.51885465332158],
  [-11.10743619062271, -82.66631109428045, 60.13984767418263],
  [10.02306557647065, 71.41361770095349, -54.07218655560067],
  [-3.658713842777788, -22.93153465461149, 18.19190778539828],
];

function horner(coeffs: Rgb[], t: number): Rgb {
  const out: Rgb = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    let v = 0;
    for (let i = coeffs.length - 1; i >= 0; i--) v = v * t + coeffs[i][c];
    out[c] = v;
  }
  return out;
}

function rainbow(t: number): Rgb {
  // HSV with s = v = 1, hue (1 - t)·300°.
  const h = ((1 - t) * 300) / 60;
  const f = (n: number) => {
    const k = (n + h) % 6;
    return 1 - Math.max(0, Math.min(k, 4 - k, 1));
  };
  return [f(5), f(3), f(1)];
}

const SRGB: Record<ColormapName, (t: number) => Rgb> = {
  turbo,
  viridis: (t) => horner(VIRIDIS, t),
  plasma: (t) => horner(PLASMA, t),
  grayscale: (t) => [t, t, t],
  rainbow,
};

const clamp01 = (v: number) => (v > 1 ? 1 : v > 0 ? v : 0); // NaN → 0

/** IEC 61966-2-1 decode, sRGB-encoded → linear, per channel. */
export function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

/** The map's sRGB-encoded colour at t (clamped to [0, 1]; NaN reads as 0), for UI swatches. */
export function sampleColormapSrgb(name: ColormapName, t: number): Rgb {
  const c = SRGB[name](clamp01(t));
  return [clamp01(c[0]), clamp01(c[1]), clamp01(c[2])];
}

/** The map's colour at t in linear light. */
export function sampleColormap(name: ColormapName, t: number): Rgb {
  const c = sampleColormapSrgb(name, t);
  return [srgbToLinear(c[0]), srgbToLinear(c[1]), srgbToLinear(c[2])];
}

/** n evenly spaced samples, t = i / (n - 1), as linear rgba (a = 1), for a 1-D texture. */
export function colormapTable(name: ColormapName, n = 256): Float32Array<ArrayBuffer> {
  const out = new Float32Array(n * 4);
  for (let i = 0; i < n; i++) {
    const c = sampleColormap(name, n > 1 ? i / (n - 1) : 0);
    out.set([c[0], c[1], c[2], 1], i * 4);
  }
  return out;
}
