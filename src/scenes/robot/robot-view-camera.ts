// A globe camera looking at a robot frame from behind and above: the frame's yaw in the fixed
// frame turned into a compass heading through the world anchor.

import type { GlobeView } from '../../core/camera';
import type { WorldAnchorResult } from '../../core/player/world-anchor';
import type { TfBuffer } from '../../core/tf/buffer';
import { createTransform } from '../../core/tf/transform';
import { transformPoint } from '../../core/mat4';
import { ecefToGeodetic } from '../../core/wgs84';

/** base_link (or base_footprint), else the first child of the fixed frame. */
export function bodyFrameOf(tf: TfBuffer, fixedFrame: string): string | undefined {
  const frames = tf.frames();
  for (const name of ['base_link', 'base_footprint']) if (frames.some((f) => f.name === name)) return name;
  return frames.find((f) => f.parent === fixedFrame)?.name;
}

export function viewBehindFrame(
  tf: TfBuffer, world: WorldAnchorResult, frame: string, t: bigint, opts: { range?: number; tilt?: number } = {},
): GlobeView | undefined {
  const tr = createTransform();
  if (tf.lookupInto(tr, world.fixedFrame, frame, t) !== 'ok') return undefined;
  const q = tr.rotation;
  const e = transformPoint([0, 0, 0], world.anchor.ecefFromMap, tr.translation);
  const g = ecefToGeodetic(e[0], e[1], e[2]);
  const yawDeg = (Math.atan2(2 * (q[3] * q[2] + q[0] * q[1]), 1 - 2 * (q[1] * q[1] + q[2] * q[2])) * 180) / Math.PI;
  return { lat: g.lat, lng: g.lon, altitude: g.height, range: opts.range ?? 40, heading: world.anchor.origin.headingDeg - yawDeg, tilt: opts.tilt ?? 42 };
}
