// Procedural textures, drawn pixel by pixel from a seeded generator so every run gives the same
// bytes. Each image is one repeat of a REPEAT-wrapped pattern; the UVs (see materials.ts) map it
// to a real size in metres, so windows, paving joints and roof seams have their true scale.
// Per-pixel grain is what makes PNGs big, so patterned textures (walls, roofs, paving) vary per
// element (slab, seam) instead, and only the grain-only surfaces get grain, at 32 px.

import type { Rgb } from './palettes.js';

export interface Image { width: number; height: number; /** RGBA8, row 0 at the top. */ data: Uint8Array }

/** mulberry32: tiny, fast, deterministic. */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function image(size: number, paint: (x: number, y: number, rnd: () => number) => Rgb, seed: number): Image {
  const data = new Uint8Array(size * size * 4);
  const rnd = seededRandom(seed);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const c = paint(x, y, rnd);
      const i = (y * size + x) * 4;
      data[i] = clamp(c[0]); data[i + 1] = clamp(c[1]); data[i + 2] = clamp(c[2]); data[i + 3] = 255;
    }
  }
  return { width: size, height: size, data };
}

const clamp = (v: number) => Math.max(0, Math.min(255, Math.round(v)));
const shade = (c: Rgb, d: number): Rgb => [c[0] + d, c[1] + d, c[2] + d];
/** Noise in steps of 2 levels: enough grain to read as a surface, few enough values to compress. */
const grain = (rnd: () => number, amp: number) => Math.round((rnd() - 0.5) * amp) * 2;

export const FACADE_BAY_M = 3;
/** Patterned textures; grain-only ones use GRAIN_SIZE. */
export const TEXTURE_SIZE = 64;
export const GRAIN_SIZE = 32;

/**
 * One window bay of one storey, 64 px for a 3 m bay. u runs along the wall, v = 0 at the top of
 * the storey and 1 at its floor. The window is 1.3 m wide, from 0.9 m above the floor to 0.8 of
 * the storey height, with a white frame and mullion, a sill below and a floor band at the slab.
 */
export function facadeImage(wall: Rgb, seed: number): Image {
  const s = TEXTURE_SIZE;
  const x0 = Math.round(s * (0.5 - 1.3 / 2 / FACADE_BAY_M)), x1 = s - x0;
  const yTop = Math.round(s * 0.2), yBottom = Math.round(s * 0.7);
  return image(s, (x, y, rnd) => {
    if (y >= s - 2) return shade(wall, -28); // floor band
    const inX = x >= x0 && x < x1, inY = y >= yTop && y < yBottom;
    if (inX && inY) {
      const frame = x < x0 + 2 || x >= x1 - 2 || y < yTop + 2 || y >= yBottom - 2 || Math.abs(x - s / 2) < 1;
      if (frame) return [228, 226, 218];
      const t = (y - yTop) / (yBottom - yTop); // 0 at the top: sky reflection fades downwards
      return [78 - 15 * t, 92 - 15 * t, 106 - 9 * t];
    }
    if (inX && y >= yBottom && y < yBottom + 2) return shade(wall, -40); // sill shadow
    return wall;
  }, seed);
}

/** Sheet-metal or felt roof, 64 px for 8 m: standing seams every 0.5 m. */
export const ROOF_PERIOD_M = 8;
export function roofImage(roof: Rgb, seed: number): Image {
  // Each sheet between seams gets its own slight shade.
  const sheets = sheetShades(TEXTURE_SIZE / 4, seed);
  return image(TEXTURE_SIZE, (x) => shade(roof, x % 4 === 0 ? -14 : sheets[x >> 2]), seed);
}

function sheetShades(n: number, seed: number): number[] {
  const rnd = seededRandom(seed ^ 0x5eed);
  return Array.from({ length: n }, () => grain(rnd, 4));
}

/** Asphalt, 64 px for 4 m. */
export const ASPHALT_PERIOD_M = 4;
export function asphaltImage(seed: number): Image {
  return image(GRAIN_SIZE, (_x, _y, rnd) => shade([78, 78, 80], grain(rnd, 8)), seed);
}

/** Granite slabs of 0.5 m for footways and squares, 64 px for 4 m. */
export const PAVING_PERIOD_M = 4;
export function pavingImage(seed: number): Image {
  const slabs = sheetShades((TEXTURE_SIZE / 8) ** 2, seed);
  const perRow = TEXTURE_SIZE / 8;
  return image(TEXTURE_SIZE, (x, y) => (x % 8 === 0 || y % 8 === 0 ? [120, 116, 110] : shade([170, 165, 156], slabs[(y >> 3) * perRow + (x >> 3)])), seed);
}

/** Open ground between features (yards, verges), 64 px for 8 m. */
export const GROUND_PERIOD_M = 8;
export function groundImage(seed: number): Image {
  return image(GRAIN_SIZE, (_x, _y, rnd) => shade([132, 128, 116], grain(rnd, 8)), seed);
}

export const GREEN_PERIOD_M = 8;
export function greenImage(seed: number): Image {
  return image(GRAIN_SIZE, (_x, _y, rnd) => {
    const g = grain(rnd, 10);
    return [86 + g, 118 + g, 62 + g / 2];
  }, seed);
}

export const WATER_PERIOD_M = 16;
export function waterImage(seed: number): Image {
  return image(GRAIN_SIZE, (_x, y, rnd) => shade([52, 84, 104], (y % 8 < 1 ? 6 : 0) + grain(rnd, 3)), seed);
}
