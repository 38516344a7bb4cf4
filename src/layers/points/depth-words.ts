// A depth image as point words: one f32 of metres per pixel, back-projected by the point
// shader through the joined camera's pinhole (the CPU never builds the points), coloured by
// depth.

import type { Mat4 } from '../../core/mat4.js';
import type { PinholeIntrinsics } from '../depth/back-project.js';
import { pointSlots } from '../depth/back-project.js';
import type { DepthImage } from '../depth/depth-image.js';
import type { CloudWords } from './cloud-words.js';
import { COLOR_KIND } from './point-shader.js';

const IDENTITY = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

export function depthWords(image: DepthImage, k: PinholeIntrinsics, stride = 1, frameFromPoints: Mat4 = IDENTITY): CloudWords {
  const m = image.metres;
  const { count } = pointSlots(image.width, image.height, stride);
  return {
    source: new Uint8Array(m.buffer, m.byteOffset, m.byteLength), byteLength: m.byteLength,
    strideWords: 1, xWord: 0, yWord: 0, zWord: 0, count,
    color: { kind: COLOR_KIND.scalarF32, word: 0, byte: 0 },
    path: 'fast', frameFromPoints,
    depth: { ...k, width: image.width, height: image.height, stride },
  };
}
