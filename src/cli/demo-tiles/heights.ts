// Building heights from OSM tags (Simple 3D Buildings conventions): `height` / `min_height`
// in metres with optional units, else `building:levels` / `building:min_level` storeys.

import type { Tags } from './osm-read.js';
import { LEVEL_HEIGHT_M } from './site.js';

const FEET = 0.3048;
const INCH = 0.0254;

/**
 * A length tag in metres: "12", "12.5", "12,5", "12 m", "12m", "40 ft", "40'", "12'6\"".
 * Returns undefined for anything else (ranges, words, negatives) so the caller falls back.
 */
export function parseLength(value: string | undefined): number | undefined {
  if (value === undefined) return undefined;
  const s = value.trim().toLowerCase().replace(/(\d),(\d)/g, '$1.$2');
  const feetInches = /^(\d+(?:\.\d+)?)\s*'\s*(?:(\d+(?:\.\d+)?)\s*")?$/.exec(s);
  if (feetInches) return Number(feetInches[1]) * FEET + Number(feetInches[2] ?? 0) * INCH;
  const m = /^(\d+(?:\.\d+)?|\.\d+)\s*(m|metres?|meters?|ft|feet|foot)?$/.exec(s);
  if (!m) return undefined;
  const v = Number(m[1]);
  if (!Number.isFinite(v)) return undefined;
  return m[2] && m[2].startsWith('f') ? v * FEET : v;
}

/** A storey count (fractions allowed, as OSM mappers use them for mezzanines). */
export function parseLevels(value: string | undefined): number | undefined {
  if (value === undefined) return undefined;
  const s = value.trim().replace(/(\d),(\d)/g, '$1.$2');
  if (!/^\d+(\.\d+)?$/.test(s)) return undefined;
  return Number(s);
}

/** Storeys assumed when a building has neither height nor levels, by `building=*` value. */
const DEFAULT_LEVELS: Readonly<Record<string, number>> = {
  shed: 1, kiosk: 1, hut: 1, garage: 1, garages: 1, carport: 1, toilets: 1, service: 1,
  utility: 1, entrance: 1, underpass_entrance: 1, bunker: 1, pavilion: 1, glasshouse: 1,
  house: 2, detached: 2, semidetached_house: 2, bungalow: 2, ship: 2,
};
/** Churches have tall naves and no usable level count. */
const DEFAULT_HEIGHT_M: Readonly<Record<string, number>> = { church: 20, cathedral: 25, chapel: 10 };
/** Central Helsinki is mostly 5-7 storey stone blocks; 5 storeys is the conservative guess. */
const FALLBACK_LEVELS = 5;

export interface Vertical {
  /** Wall bottom above the ground, metres. */
  minHeight: number;
  /** Roof (wall top) above the ground, metres. */
  height: number;
  /** Storey height for the facade's window grid, metres. */
  floorHeight: number;
  /** How the height was found, for the report. */
  source: 'height' | 'levels' | 'default';
}

/**
 * Vertical extent of a building or part. `inherited` are the tags of the outline a part sits
 * in, used only when the part itself says nothing about its height.
 */
export function buildingVertical(tags: Tags, inherited?: Tags): Vertical {
  const own = hasHeightInfo(tags);
  const t = own || !inherited ? tags : { ...inherited, ...tags };
  const levels = parseLevels(t['building:levels']);
  const roofLevels = parseLevels(t['roof:levels']) ?? 0;
  const roofHeight = parseLength(t['roof:height']) ?? roofLevels * LEVEL_HEIGHT_M;
  const tagged = parseLength(t.height);
  const kind = t.building ?? 'yes';

  let height: number;
  let source: Vertical['source'];
  if (tagged !== undefined && tagged > 0) {
    height = tagged; source = 'height';
  } else if (levels !== undefined) {
    height = levels * LEVEL_HEIGHT_M + roofHeight; source = 'levels';
  } else {
    height = DEFAULT_HEIGHT_M[kind] ?? (DEFAULT_LEVELS[kind] ?? FALLBACK_LEVELS) * LEVEL_HEIGHT_M;
    source = 'default';
  }

  let minHeight = parseLength(tags.min_height);
  if (minHeight === undefined) {
    const minLevel = parseLevels(tags['building:min_level']);
    if (minLevel !== undefined) minHeight = minLevel * LEVEL_HEIGHT_M;
  }
  // A bare roof (canopy) with no lower bound: a 1 m slab under the roof line, not a solid box.
  if (minHeight === undefined && kind === 'roof') minHeight = Math.max(0, height - 1);
  minHeight ??= 0;
  if (!(minHeight < height)) minHeight = Math.max(0, height - 1);

  // Window rows: the tagged storeys spread over the walls below the roof, within sane bounds.
  const wallLevels = levels !== undefined ? levels - (parseLevels(tags['building:min_level']) ?? 0) : undefined;
  const wall = height - minHeight - roofHeight;
  let floorHeight = LEVEL_HEIGHT_M;
  if (wallLevels !== undefined && wallLevels >= 1 && wall > 0) floorHeight = wall / Math.round(wallLevels);
  // (Storeys below min_level are not part of these walls, so they do not count.)
  floorHeight = Math.min(6, Math.max(2.5, floorHeight));
  return { minHeight, height, floorHeight, source };
}

function hasHeightInfo(tags: Tags): boolean {
  return tags.height !== undefined || tags['building:levels'] !== undefined;
}
