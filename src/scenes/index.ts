import { drawCallsScene } from './draw-calls';
import { globeScene } from './globe';
import { googleScene } from './google';
import { helsinkiScene } from './helsinki';
import { helsinkiDriveScene } from './helsinki-drive';
import { pointcloudFileScene } from './pointcloud-file';
import { precisionQuadScene } from './precision-quad';
import type { SceneDefinition } from './scene-types';
import { streetScene } from './street';
import { syntheticPointsScene } from './synthetic-points';
import { tilesSampleScene } from './tiles-samples';
import { tonemapSwatchesScene } from './tonemap-swatches';

export type { SceneDefinition, SceneParams } from './scene-types';

/** The named scenes shared by the viewer, the render CLI, the render tests and the benchmarks. */
export const SCENES: Record<string, SceneDefinition> = Object.fromEntries(
  [globeScene, streetScene, precisionQuadScene, tonemapSwatchesScene, drawCallsScene, tilesSampleScene, googleScene, helsinkiScene, helsinkiDriveScene, pointcloudFileScene, syntheticPointsScene].map((s) => [s.name, s]),
);

export function sceneByName(name: string): SceneDefinition {
  const s = SCENES[name];
  if (!s) throw new Error(`unknown scene '${name}' (known: ${Object.keys(SCENES).join(', ')})`);
  return s;
}
