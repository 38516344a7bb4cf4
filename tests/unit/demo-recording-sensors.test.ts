// The demo recording's sensors against the city they see, checked with independent references:
// GNSS fixes against the TF pose through math.gl's WGS84, lidar and depth returns against the
// OSM footprints extruded to their heights (point-on-surface and line-of-sight tests written
// here, not the generator's ray caster), and the occupancy grid against the same footprints.

import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { rm } from 'node:fs/promises';
import type { PointCloud, RawImage, CameraCalibration } from '../../src/core/messages/index';
import {
  apply, cityAt, composeRigid, decodeAll, edgeDistance, inside, ofKind, shortRecording, summaryOf, surfaceOf, TfHistory,
  type Decoded, type Footprint, type Rigid, type ShortRecording,
} from '../support/demo-recording';
import { ecefRef, enu, geoRef, type V3 } from '../support/reference-geometry';

let rec: ShortRecording;
let messages: Decoded[];
let tf: TfHistory;
let footprints: Footprint[];
let origin: { lat: number; lng: number; alt: number };

beforeAll(async () => {
  rec = await shortRecording(3);
  messages = (await decodeAll(rec.cdr)).messages;
  tf = new TfHistory(messages);
  const o = (await summaryOf(rec.cdr)).metadata.get('worldframe.map_origin')!;
  origin = { lat: Number(o.get('latitude')), lng: Number(o.get('longitude')), alt: Number(o.get('altitude')) };
  footprints = (await cityAt(origin.lat, origin.lng, origin.alt)).footprints;
}, 60_000);

afterAll(async () => { if (rec) await rm(rec.dir, { recursive: true, force: true }); });

/** Does the segment p -> q pass through a wall or a roof/floor slab (brute force over footprints)? */
function blocked(p: V3, q: V3): boolean {
  for (const f of footprints) {
    const [x0, y0, x1, y1] = f.box;
    if (Math.max(p[0], q[0]) < x0 || Math.min(p[0], q[0]) > x1 || Math.max(p[1], q[1]) < y0 || Math.min(p[1], q[1]) > y1) continue;
    for (const r of f.rings) {
      for (let i = 0; i < r.length; i++) {
        const a = r[i], b = r[(i + 1) % r.length];
        const dx = q[0] - p[0], dy = q[1] - p[1], ex = b[0] - a[0], ey = b[1] - a[1];
        const den = dx * ey - dy * ex;
        if (den === 0) continue;
        const s = ((a[0] - p[0]) * ey - (a[1] - p[1]) * ex) / den, u = ((a[0] - p[0]) * dy - (a[1] - p[1]) * dx) / den;
        const z = p[2] + s * (q[2] - p[2]);
        if (s >= 0 && s <= 1 && u >= 0 && u <= 1 && z >= f.minHeight && z <= f.height) return true;
      }
    }
    for (const z of [f.height, f.minHeight]) {
      if (z <= 0 || (p[2] - z) * (q[2] - z) >= 0) continue;
      const s = (z - p[2]) / (q[2] - p[2]);
      if (inside(f, [p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])])) return true;
    }
  }
  return false;
}

/** map from sensor at a stamp, through the recorded TF only. */
const mapFrom = (frame: string, stamp: bigint): Rigid => {
  const base = tf.mapFromBase(stamp);
  if (frame === 'camera_optical') return composeRigid(composeRigid(base, tf.get('base_link', 'camera_link', stamp)), tf.get('camera_link', 'camera_optical', stamp));
  return composeRigid(base, tf.get('base_link', frame, stamp));
};

test('each GNSS fix is the WGS84 position of gnss_link at its stamp (TF pose through math.gl)', () => {
  const fixes = ofKind(messages, '/gnss', 'gnss-fix');
  expect(fixes).toHaveLength(15);
  const o = ecefRef(origin.lat, origin.lng, origin.alt), { e, n, u } = enu(origin.lat, origin.lng);
  for (const fix of fixes) {
    expect(fix.frameId).toBe('gnss_link');
    const p = mapFrom('gnss_link', fix.stamp).t;
    const ecef = [0, 1, 2].map((i) => o[i] + p[0] * e[i] + p[1] * n[i] + p[2] * u[i]);
    const g = geoRef(ecef);
    // 1e-9 degrees is 0.1 mm of latitude.
    expect(Math.abs(fix.latitude - g.lat)).toBeLessThan(1e-9);
    expect(Math.abs(fix.longitude - g.lng)).toBeLessThan(1e-9);
    expect(Math.abs(fix.altitude - g.h)).toBeLessThan(1e-4);
    expect(fix.status).toBe('fix');
  }
});

describe('lidar', () => {
  const clouds = () => ofKind(messages, '/lidar/points', 'point-cloud') as (PointCloud & { logTime: bigint })[];
  const xyzi = (c: PointCloud, k: number) => {
    const v = new DataView(c.data.buffer, c.data.byteOffset + k * c.pointStride, 16);
    return [v.getFloat32(0, true), v.getFloat32(4, true), v.getFloat32(8, true), v.getFloat32(12, true)];
  };

  test('sweeps: 16 beams of 512 steps, ranges within 60 m, every point on one of the beams', () => {
    const elevations = Array.from({ length: 16 }, (_, i) => ((-15 + 2 * i) * Math.PI) / 180);
    // Worst values over all points, checked once (an expect per point would be slow).
    let minRange = Infinity, maxRange = 0, elevationError = 0, azimuthError = 0, minI = Infinity, maxI = -Infinity;
    for (const c of clouds()) {
      expect(c.frameId).toBe('lidar_link');
      expect(c.fields.map((f) => `${f.name}:${f.type}@${f.offset}`)).toEqual(['x:float32@0', 'y:float32@4', 'z:float32@8', 'intensity:float32@12']);
      expect(c.width).toBeLessThanOrEqual(16 * 512);
      expect(c.width).toBeGreaterThan(0.4 * 16 * 512);
      for (let k = 0; k < c.width; k++) {
        const [x, y, z, i] = xyzi(c, k);
        const r = Math.hypot(x, y, z);
        minRange = Math.min(minRange, r); maxRange = Math.max(maxRange, r);
        const el = Math.asin(z / r);
        elevationError = Math.max(elevationError, Math.min(...elevations.map((b) => Math.abs(b - el))));
        // Azimuths sit on the 512-step grid starting at -180°.
        const step = ((Math.atan2(y, x) + Math.PI) / (2 * Math.PI)) * 512;
        azimuthError = Math.max(azimuthError, Math.abs(step - Math.round(step)));
        minI = Math.min(minI, i); maxI = Math.max(maxI, i);
      }
    }
    expect(minRange).toBeGreaterThan(0.5);
    expect(maxRange).toBeLessThanOrEqual(60.001);
    expect(maxRange).toBeGreaterThan(20);
    expect(elevationError).toBeLessThan(1e-4);
    expect(azimuthError).toBeLessThan(1e-3);
    expect(minI).toBeGreaterThanOrEqual(0);
    expect(maxI).toBeLessThanOrEqual(255);
  });

  test('every point lies within 1 cm of the ground, a wall or a roof of the OSM buildings', () => {
    const seen = new Map<string, number>();
    for (const c of clouds()) {
      const pose = mapFrom('lidar_link', c.stamp);
      for (let k = 0; k < c.width; k++) {
        const p = apply(pose, xyzi(c, k));
        const s = surfaceOf(p, footprints, 0.01);
        if (!s) throw new Error(`point ${k} of the sweep at ${c.stamp} (${p.map((v) => v.toFixed(3)).join(', ')}) is on no surface`);
        seen.set(s, (seen.get(s) ?? 0) + 1);
      }
    }
    expect(seen.get('ground')).toBeGreaterThan(1000);
    expect(seen.get('wall')).toBeGreaterThan(1000);
  });

  test('and it is the first thing along its ray (nothing between the sensor and the point)', () => {
    for (const c of clouds().filter((_, i) => i % 5 === 0)) {
      const pose = mapFrom('lidar_link', c.stamp);
      const o = pose.t;
      for (let k = 0; k < c.width; k += 7) {
        const local = xyzi(c, k).slice(0, 3), r = Math.hypot(...local);
        const near = apply(pose, local.map((v) => v * (1 - 0.02 / r)));
        expect(blocked(o, near), `point ${k} at ${c.stamp}`).toBe(false);
      }
    }
  });

  test('the planar scan is the 0° ring: every finite range ends on a wall, +Inf where nothing is in range', () => {
    for (const s of ofKind(messages, '/scan', 'laser-scan')) {
      const pose = mapFrom('lidar_link', s.stamp);
      expect(s.ranges.length).toBe(512);
      let finite = 0;
      s.ranges.forEach((r, j) => {
        const a = s.startAngle + ((s.endAngle - s.startAngle) * j) / (s.ranges.length - 1);
        if (!Number.isFinite(r)) return;
        finite++;
        expect(surfaceOf(apply(pose, [r * Math.cos(a), r * Math.sin(a), 0]), footprints, 0.01)).toBe('wall');
      });
      expect(finite).toBeGreaterThan(100);
    }
  });
});

test('depth pixels back-project onto the city through the camera calibration', () => {
  const infos = ofKind(messages, '/camera/depth/camera_info', 'camera-calibration') as CameraCalibration[];
  const images = ofKind(messages, '/camera/depth/image_raw', 'raw-image') as (RawImage & { logTime: bigint })[];
  expect(images).toHaveLength(15);
  for (const [i, img] of images.entries()) {
    const k = infos[i].K;
    expect(img.encoding).toBe('16UC1');
    expect(img.frameId).toBe('camera_optical');
    const pose = mapFrom('camera_optical', img.stamp);
    const v = new DataView(img.data.buffer, img.data.byteOffset, img.data.byteLength);
    let valid = 0;
    for (let y = 0; y < img.height; y += 3) {
      for (let x = 0; x < img.width; x += 3) {
        const mm = v.getUint16(y * img.step + 2 * x, true);
        if (mm === 0) continue;
        valid++;
        const d = mm / 1000;
        const p = apply(pose, [((x - k[2]) / k[0]) * d, ((y - k[5]) / k[4]) * d, d]);
        // Millimetre rounding of depth moves a point by up to 0.5 mm × range / depth.
        expect(surfaceOf(p, footprints, 0.01), `pixel ${x},${y} at ${img.stamp}`).toBeDefined();
      }
    }
    expect(valid).toBeGreaterThan(500);
  }
});

test('occupancy: a cell is occupied exactly when its centre is inside a footprint (0.5 m cells)', () => {
  const [grid] = ofKind(messages, '/map', 'occupancy-grid');
  expect(grid.resolution).toBe(0.5);
  let occupied = 0, checked = 0;
  for (let row = 0; row < grid.height; row += 2) {
    for (let col = 0; col < grid.width; col += 2) {
      const c = [grid.origin.position.x + (col + 0.5) * 0.5, grid.origin.position.y + (row + 0.5) * 0.5];
      const near = footprints.filter((f) => c[0] >= f.box[0] - 0.01 && c[0] <= f.box[2] + 0.01 && c[1] >= f.box[1] - 0.01 && c[1] <= f.box[3] + 0.01);
      if (near.some((f) => edgeDistance(f, c) < 1e-6)) continue; // on an edge: either answer is right
      const want = near.some((f) => f.minHeight <= 1.2 && inside(f, c)) ? 100 : 0;
      expect(grid.data[row * grid.width + col], `cell ${col},${row}`).toBe(want);
      if (want) occupied++;
      checked++;
    }
  }
  // Around the start most blocks are OSM parts that begin a few storeys up (passable below).
  expect(occupied).toBeGreaterThan(0.03 * checked);
  expect(occupied).toBeLessThan(0.9 * checked);
});
