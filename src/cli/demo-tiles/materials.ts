// The material catalogue: one small REPEAT texture per material, so a tile embeds only what it
// uses. (A shared atlas would not work here: wrapping inside an atlas cell needs shader support
// glTF core lacks, and cutting walls into one quad per window would multiply the vertices.)

import { PNG } from 'pngjs';
import { FACADE_COLOURS, ROOF_COLOURS } from './palettes.js';
import {
  ASPHALT_PERIOD_M, GREEN_PERIOD_M, GROUND_PERIOD_M, PAVING_PERIOD_M, ROOF_PERIOD_M, WATER_PERIOD_M,
  asphaltImage, facadeImage, greenImage, groundImage, pavingImage, roofImage, waterImage, type Image,
} from './textures.js';

export interface Material {
  key: string;
  /** Metres covered by one texture repeat, for planar (top-down) UVs; facades use bays/storeys. */
  periodM: number;
  roughness: number;
  image: () => Image;
}

const catalogue = new Map<string, Material>();
const add = (m: Material) => catalogue.set(m.key, m);

FACADE_COLOURS.forEach((c, i) => add({ key: `facade-${i}`, periodM: 0, roughness: 0.85, image: () => facadeImage(c, 100 + i) }));
ROOF_COLOURS.forEach((c, i) => add({ key: `roof-${i}`, periodM: ROOF_PERIOD_M, roughness: 0.7, image: () => roofImage(c, 200 + i) }));
add({ key: 'asphalt', periodM: ASPHALT_PERIOD_M, roughness: 0.9, image: () => asphaltImage(300) });
add({ key: 'paving', periodM: PAVING_PERIOD_M, roughness: 0.9, image: () => pavingImage(301) });
add({ key: 'ground', periodM: GROUND_PERIOD_M, roughness: 1, image: () => groundImage(302) });
add({ key: 'green', periodM: GREEN_PERIOD_M, roughness: 1, image: () => greenImage(303) });
add({ key: 'water', periodM: WATER_PERIOD_M, roughness: 0.15, image: () => waterImage(304) });

export function material(key: string): Material {
  const m = catalogue.get(key);
  if (!m) throw new Error(`unknown material ${key}`);
  return m;
}

export const materialKeys = (): string[] => [...catalogue.keys()];

const pngCache = new Map<string, Uint8Array>();

/** PNG bytes of a material's texture (RGB, no alpha), encoded once per run. */
export function materialPng(key: string): Uint8Array {
  let bytes = pngCache.get(key);
  if (!bytes) {
    const img = material(key).image();
    const png = new PNG({ width: img.width, height: img.height });
    png.data = Buffer.from(img.data);
    bytes = new Uint8Array(PNG.sync.write(png, { colorType: 2 }));
    pngCache.set(key, bytes);
  }
  return bytes;
}
