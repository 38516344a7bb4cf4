// Feeding decoded TF messages into a TfBuffer.
//
// The decode seam hands out canonical transforms with {x, y, z(, w)} vectors
// (one shape for ROS 1, ROS 2 and Foxglove schemas). The shapes are declared
// here structurally so core/tf does not depend on the message module; a
// canonical FrameTransforms object fits as is.

import type { TfBuffer } from './buffer.js';
import type { TfSetResult } from './status.js';

export interface TfXyz { x: number; y: number; z: number }
export interface TfXyzw extends TfXyz { w: number }

export interface TfMessageTransform {
  /** ns as bigint */
  stamp: bigint;
  parentFrameId: string;
  childFrameId: string;
  translation: TfXyz;
  rotation: TfXyzw;
}

export interface TfMessage {
  /** From a static topic (/tf_static): valid at all times. */
  isStatic: boolean;
  transforms: readonly TfMessageTransform[];
}

export interface TfIngestCounts {
  accepted: number;
  rejected: number;
}

// Reused per transform: setTransform copies the values, never keeps these.
const t3 = [0, 0, 0];
const q4 = [0, 0, 0, 1];
const input = { parent: '', child: '', stampNs: 0n, translation: t3, rotation: q4 };
const staticOpt = { isStatic: true };
const dynamicOpt = { isStatic: false };

/**
 * Add every transform of one message. Rejections are counted here and
 * explained in buffer.statusList(); one bad transform never stops the rest.
 */
export function ingestFrameTransforms(buffer: TfBuffer, message: TfMessage, counts?: TfIngestCounts): TfIngestCounts {
  const c = counts ?? { accepted: 0, rejected: 0 };
  const opt = message.isStatic ? staticOpt : dynamicOpt;
  for (const tr of message.transforms) {
    const t = tr.translation, q = tr.rotation;
    t3[0] = t?.x; t3[1] = t?.y; t3[2] = t?.z;
    q4[0] = q?.x; q4[1] = q?.y; q4[2] = q?.z; q4[3] = q?.w;
    input.parent = tr.parentFrameId;
    input.child = tr.childFrameId;
    input.stampNs = tr.stamp;
    const r: TfSetResult = buffer.setTransform(input, opt);
    if (r === 'ok') c.accepted++; else c.rejected++;
  }
  return c;
}
