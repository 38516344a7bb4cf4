import { describe, expect, test } from 'vitest';
import type { CameraCalibration } from '../../src/core/messages/index';
import { intrinsicsOf, joinCamera, type CameraJoin } from '../../src/layers/depth/camera-join';

/** A distortion-free calibration; P repeats K unless given. */
function calibration(frameId: string, width: number, height: number, k = { fx: 500, fy: 510, cx: 319.5, cy: 239.5 }, P?: number[]): CameraCalibration {
  return {
    kind: 'camera-calibration', stamp: 0n, frameId, width, height, distortionModel: 'plumb_bob', D: [0, 0, 0, 0, 0],
    K: [k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1], R: [1, 0, 0, 0, 1, 0, 0, 0, 1],
    P: P ?? [k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0],
  };
}

const image = (frameId: string, width = 640, height = 480) => ({ frameId, width, height });
const reason = (j: CameraJoin) => (j.ok ? `joined ${j.calibration.frameId}` : j.reason);

describe('by frame_id', () => {
  const a = calibration('cam_a_optical', 640, 480);
  const b = calibration('cam_b_optical', 640, 480, { fx: 600, fy: 600, cx: 320, cy: 240 });

  test('exact match wins, whatever else is known', () => {
    const j = joinCamera(image('cam_b_optical'), [a, b]);
    expect(j).toEqual({ ok: true, calibration: b, intrinsics: { fx: 600, fy: 600, cx: 320, cy: 240 }, match: 'exact', scale: [1, 1] });
  });

  test('a leading slash (ROS 1 tf_prefix style) does not matter', () => {
    expect(joinCamera(image('/cam_a_optical'), [a, b])).toMatchObject({ ok: true, match: 'exact', calibration: a });
    expect(joinCamera(image('cam_a_optical'), [{ ...a, frameId: '/cam_a_optical' }, b])).toMatchObject({ ok: true, match: 'exact' });
  });

  test('with none in its frame, the lone calibration is used, and said so', () => {
    const j = joinCamera(image('depth_optical'), [a]);
    expect(j).toMatchObject({ ok: true, calibration: a, match: 'lone', intrinsics: { fx: 500, fy: 510, cx: 319.5, cy: 239.5 } });
    expect(j.ok && j.note).toBe("image frame 'depth_optical' has no calibration; using the only one, calibration in 'cam_a_optical'");
  });

  test('the same frame seen twice is one calibration, the later one', () => {
    const a2 = calibration('cam_a_optical', 640, 480, { fx: 505, fy: 505, cx: 320, cy: 240 });
    const j = joinCamera(image('other'), [a, a2]);
    expect(j).toMatchObject({ ok: true, calibration: a2, match: 'lone' });
  });

  test('ambiguous: two or more, none in its frame → refused, naming them', () => {
    expect(reason(joinCamera(image('depth_optical'), [a, b]))).toBe(
      "no camera calibration in frame 'depth_optical', and 2 in other frames ('cam_a_optical', 'cam_b_optical'): ambiguous",
    );
  });

  test('none known → refused', () => {
    expect(reason(joinCamera(image('depth_optical'), []))).toBe("no camera calibration known for frame 'depth_optical'");
  });
});

describe('size', () => {
  test('a different size is refused', () => {
    const j = joinCamera(image('cam', 320, 200), [calibration('cam', 640, 480)]);
    expect(reason(j)).toBe("calibration in 'cam' is for 640×480, the image is 320×200");
    expect(reason(joinCamera(image('cam', 1280, 960), [calibration('cam', 640, 480)]))).toMatch(/is for 640×480, the image is 1280×960/);
    expect(reason(joinCamera(image('x', 320, 200), [calibration('cam', 640, 480)]))).toMatch(/is for 640×480/); // lone too
  });

  test('an exact integer downscale scales the intrinsics: fx/s, cx/s (ROS binning)', () => {
    // 640×480 → 320×240 is s = 2: fx 500 → 250, fy 510 → 255, cx 319.5 → 159.75, cy 239.5 → 119.75.
    const j = joinCamera(image('cam', 320, 240), [calibration('cam', 640, 480)]);
    expect(j).toMatchObject({ ok: true, scale: [2, 2], intrinsics: { fx: 250, fy: 255, cx: 159.75, cy: 119.75 } });
    expect(j.ok && j.note).toBe("calibration in 'cam' is for 640×480; scaled by 1/2 to the 320×240 image");
    // Binning may differ per axis: 640×480 → 160×240 is 4 and 2.
    expect(joinCamera(image('cam', 160, 240), [calibration('cam', 640, 480)])).toMatchObject({
      ok: true, scale: [4, 2], intrinsics: { fx: 125, fy: 255, cx: 79.875, cy: 119.75 }, note: expect.stringContaining('1/4, 1/2'),
    });
  });

  test('a calibration that states no size is used as it is, with a note', () => {
    const j = joinCamera(image('cam', 320, 240), [calibration('cam', 0, 0)]);
    expect(j).toMatchObject({ ok: true, scale: [1, 1], intrinsics: { fx: 500 } });
    expect(j.ok && j.note).toMatch(/states no image size/);
  });
});

describe('intrinsics', () => {
  test('from P (the rectified projection), not K, when both are set', () => {
    const c = calibration('cam', 640, 480, { fx: 500, fy: 500, cx: 300, cy: 200 }, [480, 0, 310, 0, 0, 481, 210, 0, 0, 0, 1, 0]);
    expect(intrinsicsOf(c)).toEqual({ fx: 480, fy: 481, cx: 310, cy: 210 });
  });
  test('from K when P is all zeros', () => {
    const c = calibration('cam', 640, 480, { fx: 500, fy: 501, cx: 300, cy: 200 }, new Array(12).fill(0));
    expect(intrinsicsOf(c)).toEqual({ fx: 500, fy: 501, cx: 300, cy: 200 });
  });
  test('no usable focal length → the join is refused', () => {
    const c = calibration('cam', 640, 480, { fx: 0, fy: 0, cx: 0, cy: 0 }, new Array(12).fill(0));
    expect(reason(joinCamera(image('cam'), [c]))).toBe("calibration in 'cam': K has no usable focal length (fx=0, fy=0)");
    expect(intrinsicsOf({ ...c, K: [], P: [] })).toMatch(/neither P \(0 values\) nor K \(0 values\)/);
  });
});
