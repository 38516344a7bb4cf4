// The look of a frame after the scene pass: ambient occlusion and eye-dome lighting multiply
// the HDR colour, then exposure → tonemap → saturation → sRGB. Annotations and the background
// (alpha 0 in the scene target) bypass all of it. One object, so a panel edits it in one place.

import { TONEMAPS, type Tonemap } from '../present/tonemap';

export interface EdlSettings {
  enabled: boolean;
  /** Darkening per unit of log2 depth step (Potree's 300× scale folded in at 1). */
  strength: number;
  /** Neighbour distance in pixels. */
  radius: number;
  /** Also shade point clouds (by default only meshes: the is-mesh mask). */
  onPoints: boolean;
}

export interface SsaoSettings {
  enabled: boolean;
  /** Hemisphere radius in metres (view space). */
  radius: number;
  /** 0..1: how dark full occlusion gets. */
  intensity: number;
}

export interface Look {
  tonemap: Tonemap;
  exposure: number;
  /** 1 = unchanged; applied after the tonemap, in linear light around Rec.709 luma. */
  saturation: number;
  edl: EdlSettings;
  ssao: SsaoSettings;
}

/** The globe's look: graded photo textures, no AO or EDL. */
export const GLOBE_LOOK: Look = {
  tonemap: 'aces', exposure: 1, saturation: 1,
  edl: { enabled: false, strength: 1, radius: 1.4, onPoints: false },
  ssao: { enabled: false, radius: 0.5, intensity: 0.6 },
};

/** The robotics scene's defaults (the seed's): ACES, exposure 1.3, saturation 1.3, SSAO and EDL on. */
export const ROBOT_LOOK: Look = {
  tonemap: 'aces', exposure: 1.3, saturation: 1.3,
  edl: { enabled: true, strength: 1, radius: 1.4, onPoints: false },
  ssao: { enabled: true, radius: 0.5, intensity: 0.6 },
};

const finite = (v: unknown, lo: number, hi: number, fallback: number) =>
  typeof v === 'number' && Number.isFinite(v) ? Math.min(hi, Math.max(lo, v)) : fallback;

/** Merges a partial look into a full one, clamping every number into its working range. */
export function mergeLook(base: Look, patch: Partial<Omit<Look, 'edl' | 'ssao'>> & { edl?: Partial<EdlSettings>; ssao?: Partial<SsaoSettings> }): Look {
  if (patch.tonemap !== undefined && !TONEMAPS.includes(patch.tonemap)) {
    throw new Error(`unknown tonemap '${patch.tonemap}' (one of ${TONEMAPS.join(', ')})`);
  }
  const edl = { ...base.edl, ...patch.edl };
  const ssao = { ...base.ssao, ...patch.ssao };
  return {
    tonemap: patch.tonemap ?? base.tonemap,
    exposure: finite(patch.exposure, 0, 1000, base.exposure),
    saturation: finite(patch.saturation, 0, 4, base.saturation),
    edl: { enabled: !!edl.enabled, strength: finite(edl.strength, 0, 100, base.edl.strength), radius: finite(edl.radius, 0.5, 8, base.edl.radius), onPoints: !!edl.onPoints },
    ssao: { enabled: !!ssao.enabled, radius: finite(ssao.radius, 0.01, 100, base.ssao.radius), intensity: finite(ssao.intensity, 0, 1, base.ssao.intensity) },
  };
}

export type LookPatch = Parameters<typeof mergeLook>[1];
