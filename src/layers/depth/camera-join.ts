// Which calibration a depth image is back-projected with.
//
// The frame_id is authoritative, never the topic name: an image takes the calibration stated
// in its own frame. When none is, it takes the only calibration there is — there is then
// nothing to confuse it with — and with two or more and none in its frame it takes none,
// rather than pair it with the wrong camera.
//
// Size. A calibration of the image's own size is used as it is. One made for an exact integer
// multiple of the image's size (binning, decimation: 1280×720 → 640×360) is scaled down by that
// factor per axis, the way ROS image_geometry scales for binning: fx/s, cx/s (pixel centres
// on integer coordinates before and after — decimation keeping every s-th pixel — rather than
// block averaging, whose centre would move by (s − 1)/2s of a pixel). Any other mismatch is
// refused. A calibration that states no size (0×0) is used as it is, with a note.
//
// Intrinsics come from P (the projection of the rectified image, which is what a depth image
// registered to a camera is, and what ROS's depth_image_proc and RViz read) and from K when P
// is all zeros, as some publishers leave it.

import type { CameraCalibration } from '../../core/messages/index.js';
import { normalizeFrameName } from '../../core/tf/index.js';
import type { PinholeIntrinsics } from './back-project.js';

export type CameraJoin =
  | {
    ok: true;
    calibration: CameraCalibration;
    /** Intrinsics for the image's own pixel grid (scaled when the calibration is a multiple). */
    intrinsics: PinholeIntrinsics;
    /** 'exact': same frame_id; 'lone': the only calibration known, from another frame. */
    match: 'exact' | 'lone';
    /** Calibration pixels per image pixel, per axis (1, 1 at the calibration's own size). */
    scale: [number, number];
    /** Something a status line should say (lone match, scaling, no stated size). */
    note?: string;
  }
  | { ok: false; reason: string };

/** The shape of the image being joined: its frame and pixel size. */
export interface ImageGrid {
  frameId: string;
  width: number;
  height: number;
}

/**
 * Joins an image to one of `calibrations`, the latest known per frame (when a frame appears
 * twice the later one counts). See the rules above.
 */
export function joinCamera(image: ImageGrid, calibrations: Iterable<CameraCalibration>): CameraJoin {
  const byFrame = new Map<string, CameraCalibration>();
  for (const c of calibrations) byFrame.set(normalizeFrameName(c.frameId), c);
  const frame = normalizeFrameName(image.frameId);
  const exact = byFrame.get(frame);
  if (exact) return fit(image, exact, 'exact');
  if (byFrame.size === 0) return { ok: false, reason: `no camera calibration known for frame '${frame}'` };
  if (byFrame.size > 1) {
    const known = [...byFrame.keys()].map((f) => `'${f}'`).join(', ');
    return { ok: false, reason: `no camera calibration in frame '${frame}', and ${byFrame.size} in other frames (${known}): ambiguous` };
  }
  const [lone] = byFrame.values();
  return fit(image, lone, 'lone');
}

function fit(image: ImageGrid, calibration: CameraCalibration, match: 'exact' | 'lone'): CameraJoin {
  const from = `calibration in '${normalizeFrameName(calibration.frameId)}'`;
  const k = intrinsicsOf(calibration);
  if (typeof k === 'string') return { ok: false, reason: `${from}: ${k}` };
  const notes: string[] = [];
  if (match === 'lone') notes.push(`image frame '${normalizeFrameName(image.frameId)}' has no calibration; using the only one, ${from}`);
  const { width: cw, height: ch } = calibration;
  if (cw === 0 && ch === 0) {
    notes.push(`${from} states no image size; used as it is for ${image.width}×${image.height}`);
    return joined(calibration, k, match, [1, 1], notes);
  }
  const sx = cw / image.width;
  const sy = ch / image.height;
  if (!Number.isInteger(sx) || !Number.isInteger(sy) || sx < 1 || sy < 1) {
    return { ok: false, reason: `${from} is for ${cw}×${ch}, the image is ${image.width}×${image.height}` };
  }
  if (sx === 1 && sy === 1) return joined(calibration, k, match, [1, 1], notes);
  notes.push(`${from} is for ${cw}×${ch}; scaled by 1/${sx}${sy === sx ? '' : `, 1/${sy}`} to the ${image.width}×${image.height} image`);
  const scaled = { fx: k.fx / sx, fy: k.fy / sy, cx: k.cx / sx, cy: k.cy / sy };
  return joined(calibration, scaled, match, [sx, sy], notes);
}

function joined(
  calibration: CameraCalibration, intrinsics: PinholeIntrinsics, match: 'exact' | 'lone', scale: [number, number], notes: string[],
): CameraJoin {
  return notes.length
    ? { ok: true, calibration, intrinsics, match, scale, note: notes.join('; ') }
    : { ok: true, calibration, intrinsics, match, scale };
}

/** fx, fy, cx, cy from P, else from K; or why neither gives a usable pinhole. */
export function intrinsicsOf(c: CameraCalibration): PinholeIntrinsics | string {
  const { P, K } = c;
  const fromP = P.length === 12 && P.some((x) => x !== 0);
  if (!fromP && K.length !== 9) return `neither P (${P.length} values) nor K (${K.length} values) is a full matrix`;
  const k = fromP ? { fx: P[0], fy: P[5], cx: P[2], cy: P[6] } : { fx: K[0], fy: K[4], cx: K[2], cy: K[5] };
  const all = [k.fx, k.fy, k.cx, k.cy];
  if (!all.every(Number.isFinite) || k.fx <= 0 || k.fy <= 0) {
    return `${fromP ? 'P' : 'K'} has no usable focal length (fx=${k.fx}, fy=${k.fy})`;
  }
  return k;
}
