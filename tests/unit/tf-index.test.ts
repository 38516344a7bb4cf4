import { describe, expect, test } from 'vitest';
import * as tf from '../../src/core/tf';
import * as core from '../../src/core';

describe('src/core/tf barrel', () => {
  const names = [
    'TfBuffer', 'DEFAULT_TF_WINDOW_NS', 'ecefFromFrame', 'TfTimeline', 'normalizeFrameName',
    'createTransform', 'copyTransform', 'setIdentityTransform', 'composeTransforms', 'invertTransform',
    'interpolateTransforms', 'applyTransform', 'transformToMat4', 'quatMultiply', 'quatConjugate',
    'quatNormalize', 'quatFromAxisAngle', 'quatRotateVec3', 'quatSlerp',
    'ingestFrameTransforms',
  ];

  test('exports the TF API', () => {
    for (const name of names) expect(typeof (tf as Record<string, unknown>)[name], name).not.toBe('undefined');
  });

  test('and src/core re-exports it', () => {
    for (const name of names) expect((core as Record<string, unknown>)[name], name).toBe((tf as Record<string, unknown>)[name]);
  });
});
