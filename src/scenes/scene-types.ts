import type { CameraSpec, Renderer, RendererOptions } from '../engine/renderer';
import type { Layer } from '../engine/layer';

/** Scene parameters as they come from a URL, a CLI flag or a test. */
export type SceneParams = Record<string, string | number | boolean | undefined>;

export interface SceneDefinition {
  name: string;
  description: string;
  /** Renderer options the scene wants (look, projection); callers may override. */
  options?(params: SceneParams): Partial<RendererOptions>;
  camera(params: SceneParams): CameraSpec;
  layers(params: SceneParams, renderer: Renderer): Layer[] | Promise<Layer[]>;
}

export const num = (p: SceneParams, key: string, fallback: number): number => {
  const v = p[key];
  const n = typeof v === 'number' ? v : typeof v === 'string' && v.trim() !== '' ? Number(v) : NaN;
  return Number.isFinite(n) ? n : fallback;
};
