// The whole recording as plain data, before any encoding: the route and motion, every transform,
// every sensor frame and every marker, stamped in nanoseconds. Both files are written from this
// one simulation, so they carry the same numbers. Sensor rays are cast once here.

import { ecefToGeodetic } from '../../core/wgs84.js';
import { Prng } from './prng.js';
import type { World } from './world.js';
import { buildStreetGraph } from './street-graph.js';
import { findRoute, type Route } from './route.js';
import { SmoothPath } from './smooth-path.js';
import { CRUISE_SPEED, Motion, type MotionState } from './motion.js';
import { RayCaster, type Bounds } from './raycast.js';
import { LIDAR_MAX_RANGE, lidarSweep, planarScan, type LidarSweep, type PlanarScan } from './lidar.js';
import { depthFrame, depthIntrinsics, type Intrinsics } from './depth-camera.js';
import { occupancyGrid, type Occupancy } from './occupancy.js';
import { markersAt, waypoints, type MarkerItem } from './waypoints.js';
import { CAMERA, CAMERA_OPTICAL, GNSS, LIDAR, STATIC_MOUNTS, urdf } from './robot.js';
import { compose, inverse, mountTransform, planar, poseMsg, transformMsg, type PoseMsg, type TransformMsg, type XYZ } from './frames.js';

export interface Stamped<T> { ns: bigint; value: T }
export interface OdomSample { pose: PoseMsg; linear: XYZ; angular: XYZ }
export interface GnssSample { latitude: number; longitude: number; altitude: number }

export interface SimulateOptions {
  durationS: number;
  seed: number;
  /** Recording start, nanoseconds since the Unix epoch. */
  startNs: bigint;
}

export interface Drift { speed: number; direction: number; yawRate: number }

export interface Content {
  options: SimulateOptions;
  route: Route;
  motion: Motion;
  drift: Drift;
  urdf: string;
  staticTransforms: TransformMsg[];
  tf: Stamped<TransformMsg[]>[];
  odom: Stamped<OdomSample>[];
  lidar: Stamped<LidarSweep>[];
  scan: Stamped<PlanarScan>[];
  depth: Stamped<Uint16Array>[];
  intrinsics: Intrinsics;
  occupancy: Occupancy;
  path: Stamped<Stamped<PoseMsg>[]>[];
  markers: Stamped<MarkerItem[]>[];
  gnss: Stamped<GnssSample>[];
}

/** Stream rates as periods in milliseconds. */
export const PERIOD_MS = { tf: 20, mapToOdom: 100, odom: 50, lidar: 100, depth: 200, gnss: 200, path: 1000, markers: 1000, pathPose: 200 };

/** The routes stay this close to the scene centre (the part of the tileset a viewer opens on). */
const ROUTE_RADIUS_M = 300;

/** Offsets in ms of a stream with `periodMs` over [0, duration). */
function ticks(periodMs: number, durationS: number): number[] {
  const n = Math.ceil((durationS * 1000) / periodMs);
  return Array.from({ length: n }, (_, k) => k * periodMs);
}

function padded(b: Bounds, m: number): Bounds {
  return { minX: b.minX - m, minY: b.minY - m, maxX: b.maxX + m, maxY: b.maxY + m };
}

/** The route, its smoothed path and the motion along it: the first draws of the seeded PRNG. */
export function planDrive(world: World, durationS: number, rng: Prng): { route: Route; path: SmoothPath; motion: Motion } {
  // Turns count within the stretch the drive is likely to cover (it slows down for them).
  const route = findRoute(buildStreetGraph(world.osm, world.frame), rng, {
    minLength: CRUISE_SPEED * durationS + 15, drivenLength: 0.8 * CRUISE_SPEED * durationS, radius: ROUTE_RADIUS_M,
  });
  const path = new SmoothPath(route);
  return { route, path, motion: new Motion(path, durationS) };
}

export function simulate(world: World, options: SimulateOptions): Content {
  const { durationS, startNs } = options;
  const rng = new Prng(options.seed);
  const stamp = (ms: number) => startNs + BigInt(ms) * 1_000_000n;

  const { route, path, motion } = planDrive(world, durationS, rng);
  const at = (ms: number): MotionState => motion.at(ms / 1000);
  const mapFromBase = (s: MotionState) => planar(s.x, s.y, 0, s.heading);

  // Odometry drifts away from the map at a seeded, constant rate (linear in time, so a TF
  // buffer interpolating map -> odom between its 10 Hz samples reproduces it exactly).
  const drift: Drift = { speed: rng.range(0.005, 0.015), direction: rng.range(0, 2 * Math.PI), yawRate: (rng.range(-0.03, 0.03) * Math.PI) / 180 };
  const mapFromOdom = (ms: number) => {
    const t = ms / 1000;
    return planar(drift.speed * t * Math.cos(drift.direction), drift.speed * t * Math.sin(drift.direction), 0, drift.yawRate * t);
  };

  // The driven area: sensors see up to their range from it, the map covers 30 m around it.
  const area: Bounds = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (let s = 0; s <= motion.driveLength; s += 0.5) {
    const p = path.at(s);
    area.minX = Math.min(area.minX, p.x); area.maxX = Math.max(area.maxX, p.x);
    area.minY = Math.min(area.minY, p.y); area.maxY = Math.max(area.maxY, p.y);
  }
  const caster = new RayCaster(world.solids, padded(area, LIDAR_MAX_RANGE + 5));

  const tf = ticks(PERIOD_MS.tf, durationS).map((ms) => {
    const base = mapFromBase(at(ms)), odom = mapFromOdom(ms);
    const transforms = [transformMsg('odom', 'base_link', compose(inverse(odom), base))];
    if (ms % PERIOD_MS.mapToOdom === 0) transforms.unshift(transformMsg('map', 'odom', odom));
    return { ns: stamp(ms), value: transforms };
  });

  const odom = ticks(PERIOD_MS.odom, durationS).map((ms) => {
    const s = at(ms);
    const pose = poseMsg(compose(inverse(mapFromOdom(ms)), mapFromBase(s)));
    return { ns: stamp(ms), value: { pose, linear: { x: s.speed, y: 0, z: 0 }, angular: { x: 0, y: 0, z: s.yawRate } } };
  });

  const lidarMount = mountTransform(LIDAR);
  const lidar: Stamped<LidarSweep>[] = [], scan: Stamped<PlanarScan>[] = [];
  for (const ms of ticks(PERIOD_MS.lidar, durationS)) {
    const mapFromLidar = compose(mapFromBase(at(ms)), lidarMount);
    lidar.push({ ns: stamp(ms), value: lidarSweep(caster, mapFromLidar, rng) });
    scan.push({ ns: stamp(ms), value: planarScan(caster, mapFromLidar, rng) });
  }

  const intrinsics = depthIntrinsics();
  const baseFromOptical = compose(mountTransform(CAMERA), mountTransform(CAMERA_OPTICAL));
  const depth = ticks(PERIOD_MS.depth, durationS).map((ms) => (
    { ns: stamp(ms), value: depthFrame(caster, compose(mapFromBase(at(ms)), baseFromOptical), intrinsics) }
  ));

  const gnssMount = mountTransform(GNSS);
  const gnss = ticks(PERIOD_MS.gnss, durationS).map((ms) => {
    const p = compose(mapFromBase(at(ms)), gnssMount).translation;
    const g = ecefToGeodetic(...world.frame.toEcef(p[0], p[1], p[2]));
    return { ns: stamp(ms), value: { latitude: g.lat, longitude: g.lon, altitude: g.height } };
  });

  const pathPoses = ticks(PERIOD_MS.pathPose, durationS).map((ms) => ({ ns: stamp(ms), value: poseMsg(mapFromBase(at(ms))) }));
  const pathMsgs = ticks(PERIOD_MS.path, durationS).map((ms) => ({ ns: stamp(ms), value: pathPoses.slice(0, ms / PERIOD_MS.pathPose + 1) }));

  const stops = waypoints(route, path, motion.driveLength);
  const markers = ticks(PERIOD_MS.markers, durationS).map((ms) => ({ ns: stamp(ms), value: markersAt(ms / 1000, at(ms), stops) }));

  return {
    options, route, motion, drift, urdf: urdf(),
    staticTransforms: STATIC_MOUNTS.map((m) => transformMsg(m.parent, m.child, mountTransform(m))),
    tf, odom, lidar, scan, depth, intrinsics,
    occupancy: occupancyGrid(caster.solids, padded(area, 30)),
    path: pathMsgs, markers, gnss,
  };
}
