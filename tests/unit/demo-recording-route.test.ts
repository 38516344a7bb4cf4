// The demo drive follows real streets: every pose of the recorded TF, and of the full 40 s
// drive, lies within a few metres of an OSM highway way (segments built here from the raw
// ways), the heading and speed change smoothly, and the drive starts and ends at rest.

import { afterAll, beforeAll, expect, test } from 'vitest';
import { rm } from 'node:fs/promises';
import { DEFAULT_DURATION_S, DEFAULT_SEED } from '../../src/cli/demo-recording/generate';
import { loadWorld } from '../../src/cli/demo-recording/world';
import { planDrive } from '../../src/cli/demo-recording/simulate';
import { Prng } from '../../src/cli/demo-recording/prng';
import { cityAt, decodeAll, shortRecording, TfHistory, yawOf, type ShortRecording } from '../support/demo-recording';

const TOLERANCE_M = 3;

let rec: ShortRecording;
let streets: [number, number, number, number][];

beforeAll(async () => {
  rec = await shortRecording(3);
  const { osm, frame } = await cityAt(60.1699, 24.9469, 25.7);
  streets = [];
  for (const w of osm.ways.values()) {
    if (!w.tags.highway) continue;
    const pts = w.refs.map((r) => osm.nodes.get(r)).filter((n) => n !== undefined).map((n) => frame.toEnu(n.lat, n.lon));
    for (let i = 1; i < pts.length; i++) streets.push([pts[i - 1][0], pts[i - 1][1], pts[i][0], pts[i][1]]);
  }
}, 60_000);

afterAll(async () => { if (rec) await rm(rec.dir, { recursive: true, force: true }); });

function streetDistance(x: number, y: number): number {
  let best = Infinity;
  for (const [ax, ay, bx, by] of streets) {
    const ex = bx - ax, ey = by - ay, l2 = ex * ex + ey * ey;
    const s = l2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * ex + (y - ay) * ey) / l2)) : 0;
    best = Math.min(best, Math.hypot(x - ax - s * ex, y - ay - s * ey));
  }
  return best;
}

test('every recorded pose (map -> base_link through TF, 10 Hz) is on an OSM street', async () => {
  const tf = new TfHistory((await decodeAll(rec.cdr)).messages);
  const start = rec.report.content.options.startNs;
  for (let k = 0; k < 30; k++) {
    const p = tf.mapFromBase(start + BigInt(k) * 100_000_000n).t;
    expect(streetDistance(p[0], p[1]), `pose at ${k / 10} s`).toBeLessThan(TOLERANCE_M);
    expect(p[2]).toBe(0);
  }
});

test('the full drive: on streets within 300 m of the centre, smooth, at rest at both ends', async () => {
  const world = await loadWorld('assets/osm/helsinki.osm.pbf');
  const { motion } = planDrive(world, DEFAULT_DURATION_S, new Prng(DEFAULT_SEED));
  expect(motion.driveLength).toBeGreaterThan(70);
  expect(motion.driveLength).toBeLessThan(125);
  expect(motion.driveTime).toBeLessThanOrEqual(DEFAULT_DURATION_S);
  expect(motion.driveTime).toBeGreaterThan(DEFAULT_DURATION_S - 1);
  const dt = 0.02;
  let prev = motion.at(0), turned = 0, maxSpeed = 0;
  expect(prev.speed).toBe(0);
  for (let t = dt; t <= DEFAULT_DURATION_S + 1e-9; t += dt) {
    const s = motion.at(t);
    expect(streetDistance(s.x, s.y), `at ${t.toFixed(2)} s`).toBeLessThan(TOLERANCE_M);
    expect(Math.hypot(s.x, s.y)).toBeLessThan(300);
    let dh = s.heading - prev.heading;
    dh = Math.atan2(Math.sin(dh), Math.cos(dh));
    expect(Math.abs(dh), `heading step at ${t.toFixed(2)} s`).toBeLessThan(0.02); // < 1 rad/s
    expect(Math.abs(s.speed - prev.speed)).toBeLessThan(0.8 * dt * 1.01); // 0.8 m/s² at most
    // Moving as fast as the speed says: displacement over the step matches the mean speed.
    expect(Math.abs(Math.hypot(s.x - prev.x, s.y - prev.y) - ((s.speed + prev.speed) / 2) * dt)).toBeLessThan(1e-3);
    turned += Math.abs(dh);
    maxSpeed = Math.max(maxSpeed, s.speed);
    prev = s;
  }
  expect(prev.speed).toBe(0);
  expect(maxSpeed).toBeGreaterThan(2);
  expect(maxSpeed).toBeLessThanOrEqual(3);
  expect(turned).toBeGreaterThan(Math.PI / 4); // it goes round at least one corner
});

test('odometry is the odom -> base_link of TF (where their 20 Hz and 50 Hz grids meet)', async () => {
  const decoded = (await decodeAll(rec.cdr)).messages;
  const tf = new TfHistory(decoded);
  let compared = 0;
  for (const m of decoded) {
    if (m.message.kind !== 'odometry' || m.message.stamp % 100_000_000n !== 0n) continue;
    const { position: p, orientation: q } = m.message.pose, fromTf = tf.get('odom', 'base_link', m.message.stamp);
    expect(Math.abs(yawOf([q.x, q.y, q.z, q.w]) - yawOf(fromTf.q))).toBeLessThan(1e-12);
    expect(Math.hypot(p.x - fromTf.t[0], p.y - fromTf.t[1], p.z - fromTf.t[2])).toBeLessThan(1e-12);
    compared++;
  }
  expect(compared).toBe(30);
});
