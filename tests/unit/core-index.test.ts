import { describe, expect, test } from 'vitest';
import * as core from '../../src/core';

describe('src/core barrel', () => {
  test('re-exports every module', () => {
    for (const name of [
      'WGS84', 'geodeticToEcef', 'ecefToGeodetic', 'geocentricUp', 'geodeticUp', 'sinCosDeg',
      'enuToEcefMatrix', 'ecefToEnuMatrix', 'enuFrameAtEcef',
      'relativeToCentre', 'viewMatrixRelativeToEye', 'relativeToEye', 'eyeFromView', 'toFloat32',
      'perspectiveReversedZ', 'perspectiveReversedZInfinite', 'orthographicReversedZ', 'adaptiveNearFar',
      'frustumPlanes', 'sphereInFrustum', 'boxInFrustum', 'obbInFrustum',
    ]) expect(typeof (core as Record<string, unknown>)[name], name).not.toBe('undefined');
    for (const name of ['create', 'identity', 'multiply', 'invert', 'rigidInvert', 'translation', 'lookAt', 'transformPoint', 'transformDirection', 'transformVec4']) {
      expect(typeof (core.mat4 as Record<string, unknown>)[name], name).toBe('function');
    }
    for (const [ns, names] of [
      ['player', ['Player', 'PlaybackClock', 'LiveState', 'resolveWorldAnchor', 'densityBins']],
      ['sun', ['sunDirectionEcef', 'localApparentSolarTime', 'skyAmbient']],
      ['robotCamera', ['robotCameraMatrices', 'applyZoom', 'parseCameraState', 'serializeCameraState']],
    ] as const) {
      for (const name of names) expect(typeof (core[ns] as Record<string, unknown>)[name], `${ns}.${name}`).toBe('function');
    }
    for (const name of ['anchorFromOrigin', 'anchorFromGnss']) expect(typeof (core as Record<string, unknown>)[name], name).toBe('function');
  });
});
