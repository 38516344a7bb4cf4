import { scanAngle, type LaserScan } from '../../core/messages/laser-scan.js';
import { quatRotateVec3 } from '../../core/tf/transform.js';
import type { DecodedCloud } from './cloud-decode.js';

// A planar scan as points, so the point-cloud layer draws scans and clouds the same way.
// Return i lies at range·(cos θi, sin θi, 0) in the scan's own plane; `scan.pose` places that
// plane in `frameId` (applied here in f64, unlike clouds, because the points are computed
// anyway). Ranges outside [rangeMin, rangeMax] are "no return" by definition and are dropped,
// as are NaN/±Inf ranges. A NaN limit is read as no limit on that side.
// `scalars` holds the intensities when the scan has one per range (they may be empty).

export function laserScanPoints(scan: LaserScan): DecodedCloud {
  const n = scan.ranges.length;
  const lo = Number.isNaN(scan.rangeMin) ? -Infinity : scan.rangeMin;
  const hi = Number.isNaN(scan.rangeMax) ? Infinity : scan.rangeMax;
  const withIntensity = scan.intensities.length === n && n > 0;
  const p = scan.pose.position, o = scan.pose.orientation;
  const q = [o.x, o.y, o.z, o.w];
  const v = [0, 0, 0];
  const out = [0, 0, 0];

  const positions = new Float32Array(n * 3);
  const scalars = withIntensity ? new Float32Array(n) : undefined;
  let k = 0;
  for (let i = 0; i < n; i++) {
    const r = scan.ranges[i];
    if (!Number.isFinite(r) || r < lo || r > hi) continue;
    const a = scanAngle(scan, i);
    v[0] = r * Math.cos(a); v[1] = r * Math.sin(a);
    quatRotateVec3(out, q, v);
    positions[k * 3] = out[0] + p.x;
    positions[k * 3 + 1] = out[1] + p.y;
    positions[k * 3 + 2] = out[2] + p.z;
    if (scalars) scalars[k] = scan.intensities[i];
    k++;
  }
  const result: DecodedCloud = { positions: k === n ? positions : positions.slice(0, k * 3), count: k };
  if (scalars) result.scalars = k === n ? scalars : scalars.slice(0, k);
  return result;
}
