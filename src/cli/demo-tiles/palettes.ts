// Colour palettes for facades and roofs. Tagged `building:colour` / `roof:colour` pick the
// nearest palette entry (a bounded set keeps the textures per tile few); untagged buildings
// get a stable pseudo-random choice among the colours typical of central Helsinki.

export type Rgb = readonly [number, number, number];

export const FACADE_COLOURS: readonly Rgb[] = [
  [216, 180, 112], // ochre
  [232, 214, 160], // pale yellow
  [201, 198, 190], // light grey render
  [236, 233, 226], // white
  [214, 168, 152], // faded pink
  [168, 96, 66], // brick
  [132, 104, 82], // brown stone
  [118, 122, 126], // dark granite / concrete
];
/** How many of the facade colours are used for untagged buildings (the rest only when tagged). */
export const FACADE_UNTAGGED = 6;

export const ROOF_COLOURS: readonly Rgb[] = [
  [74, 77, 82], // dark grey tin
  [122, 62, 48], // red-brown tin
  [52, 53, 56], // black felt
  [150, 150, 146], // gravel flat roof
  [120, 166, 150], // copper green
  [201, 168, 60], // gilded
];
export const ROOF_UNTAGGED = 4;

const NAMED: Readonly<Record<string, Rgb>> = {
  white: [240, 240, 240], black: [30, 30, 30], grey: [128, 128, 128], gray: [128, 128, 128],
  red: [180, 40, 40], brown: [130, 90, 60], yellow: [230, 210, 90], green: [90, 150, 90],
  blue: [70, 100, 170], beige: [220, 200, 160], orange: [220, 140, 60], pink: [230, 170, 170],
  silver: [190, 190, 190], gold: [210, 175, 55], cream: [240, 230, 200], maroon: [120, 30, 40],
};

/** "#rgb", "#rrggbb" or a common colour name; undefined otherwise. */
export function parseColour(value: string | undefined): Rgb | undefined {
  if (!value) return undefined;
  const s = value.trim().toLowerCase();
  if (NAMED[s]) return NAMED[s];
  const m = /^#?([0-9a-f]{3}|[0-9a-f]{6})$/.exec(s);
  if (!m) return undefined;
  const h = m[1].length === 3 ? [...m[1]].map((c) => c + c).join('') : m[1];
  return [parseInt(h.slice(0, 2), 16), parseInt(h.slice(2, 4), 16), parseInt(h.slice(4, 6), 16)];
}

export function nearestColour(c: Rgb, palette: readonly Rgb[]): number {
  let best = 0, bestD = Infinity;
  palette.forEach((p, i) => {
    const d = (p[0] - c[0]) ** 2 + (p[1] - c[1]) ** 2 + (p[2] - c[2]) ** 2;
    if (d < bestD) { bestD = d; best = i; }
  });
  return best;
}

/** Integer hash (Thomas Wang style) so neighbouring OSM ids get unrelated colours. */
export function hashId(id: number): number {
  let h = (id ^ 61) ^ (id >>> 16);
  h = Math.imul(h, 9);
  h ^= h >>> 4;
  h = Math.imul(h, 0x27d4eb2d);
  h ^= h >>> 15;
  return h >>> 0;
}

export function facadeColourIndex(tag: string | undefined, osmId: number): number {
  const c = parseColour(tag);
  return c ? nearestColour(c, FACADE_COLOURS) : hashId(osmId) % FACADE_UNTAGGED;
}

export function roofColourIndex(tag: string | undefined, osmId: number): number {
  const c = parseColour(tag);
  return c ? nearestColour(c, ROOF_COLOURS) : (hashId(osmId) >>> 8) % ROOF_UNTAGGED;
}
