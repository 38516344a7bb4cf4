// A point-cloud file as a layer on the globe: opened through the file readers, placed by the
// CRS it states (or the origin given, which wins when set), coloured from its own fields.

import { multiply } from '../../core/mat4';
import type { MapOrigin } from '../../core/tf/anchor';
import { cloudWords } from '../../layers/points/cloud-words';
import { chooseDefaultColor, type PointColorSettings } from '../../layers/points/color-modes';
import { PointCloudLayer } from '../../layers/points/point-cloud-layer';
import { openPointCloudFile, placeOnGlobe, type PlacedCloud, type PointCloudFile, type PointCloudInput } from '../../sources/pointcloud-files/index';

export interface FileCloud { layer: PointCloudLayer; file: PointCloudFile; placement: PlacedCloud }

export async function openFileCloud(
  input: PointCloudInput,
  opts: { name?: string; origin?: MapOrigin; fallbackOrigin?: MapOrigin; style?: Partial<PointColorSettings> } = {},
): Promise<FileCloud> {
  const file = await openPointCloudFile(input, opts.name);
  // An origin given wins; else the file's CRS; else the fallback (e.g. where the camera looks).
  const placement = placeOnGlobe(file, opts.origin ?? (file.crs ? undefined : opts.fallbackOrigin));
  if (!placement.ecefFromCloud) {
    throw new Error(`${file.name}: ${placement.reason}; set an origin (?origin=lat,lng,alt,heading)`);
  }
  const style = { ...chooseDefaultColor(file.cloud), ...opts.style };
  const layer = new PointCloudLayer(`file:${file.name}`, style);
  const words = cloudWords(file.cloud, style);
  layer.setClouds([{ words, ecefFromCloud: multiply(new Float64Array(16), placement.ecefFromCloud, words.frameFromPoints) }]);
  return { layer, file, placement: placement as PlacedCloud };
}

export const isPointCloudFileName = (name: string) => /\.(pcd|ply|las|laz)([?#].*)?$/i.test(name);
