import { describe, expect, test } from 'vitest';
import {
  DEFAULT_CAMERA_STATE, MAX_CAMERA_TEXT, ROBOT_CAMERA_MODELS, type RobotCameraState, applyOrbitDrag, applyZoom, cameraStateFromText,
  parseCameraState, serializeCameraState, switchModel,
} from '../../src/core/robot-camera/index';

const VP = { width: 640, height: 480 };

describe('camera state in the URL', () => {
  test('a hand-written example reads as expected', () => {
    expect(parseCameraState('orbit;f=12.5,-3,0;d=10;az=180;el=30;oh=8;fov=45')).toEqual({
      model: 'orbit', focal: [12.5, -3, 0], distance: 10, azimuth: 180, elevation: 30, orthoHeight: 8, fov: 45,
    });
    expect(serializeCameraState({ ...DEFAULT_CAMERA_STATE, orthoHeight: 8 })).toBe('orbit;f=0,0,0;d=10;az=180;el=30;oh=8;fov=45');
  });

  test.each(ROBOT_CAMERA_MODELS)('%s: round trip is bit-exact, also for awkward numbers at 5e6 m', (model) => {
    let s: RobotCameraState = switchModel({ ...DEFAULT_CAMERA_STATE, focal: [5e6 + 1 / 3, -4.1e6 - Math.PI, 12.000000001] }, model);
    s = applyZoom(applyOrbitDrag(s, 17.3, -4.1, VP), -123, { x: 211, y: 97 }, VP);
    const text = serializeCameraState(s);
    const back = parseCameraState(text);
    expect(back).toEqual(s);
    const r = back as RobotCameraState;
    for (const k of ['distance', 'azimuth', 'elevation', 'orthoHeight', 'fov'] as const) expect(Object.is(r[k], s[k])).toBe(true);
    expect(r.focal.every((c, i) => Object.is(c, s.focal[i]))).toBe(true);
    expect(text).toMatch(/^[\w.;=,+-]+$/); // no characters a hash needs escaped
  });

  test('a leading # or ? is accepted, missing keys take the defaults, unknown keys are ignored', () => {
    expect(parseCameraState('#fly;d=3')).toEqual({ ...DEFAULT_CAMERA_STATE, model: 'fly', distance: 3 });
    expect(parseCameraState('?top-down;zz=1')).toEqual({ ...DEFAULT_CAMERA_STATE, model: 'top-down' });
  });

  test.each([
    ['NaN', 'orbit;d=NaN'],
    ['Infinity', 'orbit;d=Infinity'],
    ['an overflowing number', 'orbit;d=1e999'],
    ['a negative distance', 'orbit;d=-5'],
    ['a zero distance', 'orbit;d=0'],
    ['a zero fov', 'orbit;fov=0'],
    ['a 180° fov', 'orbit;fov=180'],
    ['an unknown model', 'spin;d=3'],
    ['an empty string', ''],
    ['elevation out of range', 'orbit;el=91'],
    ['XY-orbit below the ground', 'xy-orbit;el=-5'],
    ['XY-orbit pivot off the ground', 'xy-orbit;f=1,2,3'],
    ['a focal with two coordinates', 'orbit;f=1,2'],
    ['a focal with an empty coordinate', 'orbit;f=1,,2'],
    ['a focal beyond 1e9 m', 'orbit;f=2e9,0,0'],
    ['hex', 'orbit;d=0x10'],
    ['trailing junk', 'orbit;d=10m'],
    ['a field without a value', 'orbit;d'],
    ['a duplicated field', 'orbit;d=1;d=2'],
    ['a zero ortho height', 'top-down;oh=0'],
    ['a huge azimuth', 'orbit;az=1e6'],
    ['a huge string', `orbit;f=1,2,3;${'x=1;'.repeat(200)}`],
  ])('rejects %s, never throws; the fallback is the default', (_why, text) => {
    const r = parseCameraState(text);
    expect('error' in r && typeof r.error === 'string' && r.error.length > 0).toBe(true);
    expect(cameraStateFromText(text)).toBe(DEFAULT_CAMERA_STATE);
  });

  test('non-text input and oversized text are rejected before any parsing', () => {
    for (const v of [undefined, null, 42, {}, ['orbit']]) expect('error' in (parseCameraState(v) as object)).toBe(true);
    expect(parseCameraState('o'.repeat(MAX_CAMERA_TEXT + 1))).toEqual({ error: `camera state longer than ${MAX_CAMERA_TEXT} characters` });
    const mine = { ...DEFAULT_CAMERA_STATE, distance: 2 };
    expect(cameraStateFromText('garbage', mine)).toBe(mine);
  });
});
