import { Renderer, type RenderTarget, type RendererOptions } from '../engine/renderer';
import { sceneByName } from './index';
import type { SceneParams } from './scene-types';

/** Creates a renderer showing a named scene; `overrides` win over the scene's own options. */
export async function createSceneRenderer(
  target: RenderTarget, name: string, params: SceneParams = {}, overrides: Partial<RendererOptions> = {},
): Promise<Renderer> {
  const scene = sceneByName(name);
  const renderer = await Renderer.create(target, { ...scene.options?.(params), camera: scene.camera(params), ...overrides });
  for (const layer of await scene.layers(params, renderer)) renderer.addLayer(layer);
  return renderer;
}
