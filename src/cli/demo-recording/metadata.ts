// The MCAP Metadata records: where `map` is on the Earth (so a viewer can anchor map to ECEF
// without GNSS), the robot description, and how the recording was made (seed, noise, licence).

import { OSM_ATTRIBUTION, OSM_LICENSE, OSM_SOURCE } from '../demo-tiles/site.js';
import { MAP_ORIGIN } from './world.js';
import { CHASSIS_MESH, PACKAGE, ROBOT_NAME } from './robot.js';
import { CRUISE_SPEED } from './motion.js';
import { LIDAR_BEAMS, LIDAR_MAX_ELEVATION_DEG, LIDAR_MAX_RANGE, LIDAR_MIN_ELEVATION_DEG, LIDAR_STEPS } from './lidar.js';
import { DEPTH_HFOV_DEG } from './depth-camera.js';
import type { Content } from './simulate.js';

const fixed = (v: number, digits: number) => v.toFixed(digits);

export function metadataRecords(c: Content): Record<string, Record<string, string>> {
  const { drift, route, motion } = c;
  const streets = [...new Set(route.names)].join(', ');
  return {
    'worldframe.map_origin': {
      latitude: String(MAP_ORIGIN.lat),
      longitude: String(MAP_ORIGIN.lng),
      altitude: String(MAP_ORIGIN.alt),
      yaw: String(MAP_ORIGIN.yaw),
      frame_id: 'map',
      convention: 'ENU at (latitude, longitude, altitude): x east, y north, z up, rotated by yaw (degrees counter-clockwise about up; 0: x = east); altitude in metres above the WGS84 ellipsoid',
      note: 'map z = 0 is the flat street-level ground of the Helsinki demo tileset (8 m N2000 + 17.7 m geoid)',
    },
    robot_description: {
      urdf: c.urdf,
      robot: ROBOT_NAME,
      package: PACKAGE,
      meshes: `package://${PACKAGE}/${CHASSIS_MESH} (shipped in assets/generated/demo-recording/robot/)`,
    },
    'worldframe.recording': {
      generator: 'Worldframe npm run build:demo-recording',
      seed: String(c.options.seed),
      start_time: new Date(Number(c.options.startNs / 1_000_000n)).toISOString(),
      duration_s: String(c.options.durationS),
      route: `${fixed(motion.driveLength, 1)} m along ${streets}, cruise ${CRUISE_SPEED} m/s, ends at rest after ${fixed(motion.driveTime, 2)} s`,
      stamps: 'header stamps equal log times; all rays of a lidar sweep or depth frame are cast from the pose at its stamp',
      gnss: 'noise-free: /gnss is the exact WGS84 position of gnss_link (map pose through ENU -> ECEF -> geodetic); the covariance is nominal (1 cm)',
      odometry: `odom drifts from map at ${fixed(drift.speed * 100, 3)} cm/s towards ${fixed((drift.direction * 180) / Math.PI, 2)} deg (from east, counter-clockwise) and ${fixed((drift.yawRate * 180) / Math.PI, 5)} deg/s in yaw (seeded); map -> odom on /tf at 10 Hz corrects it, so map -> base_link is the true pose`,
      lidar: `${LIDAR_BEAMS} beams ${LIDAR_MIN_ELEVATION_DEG}..${LIDAR_MAX_ELEVATION_DEG} deg x ${LIDAR_STEPS} azimuth steps from -180 deg, ${LIDAR_MAX_RANGE} m, misses dropped; intensity 0..255 from surface reflectivity and incidence with seeded ±4 % speckle; /scan is the 0 deg ring`,
      depth_camera: `${c.intrinsics.width}x${c.intrinsics.height} 16UC1 millimetres, ideal pinhole, ${DEPTH_HFOV_DEG} deg horizontal field of view, 0 = no return`,
      world: 'OSM building footprints extruded to their tagged (or default) heights, as in the demo tileset; the ground is the plane z = 0',
      attribution: `Map data ${OSM_ATTRIBUTION}`,
      license: `${OSM_LICENSE}: this recording is derived from OpenStreetMap data (${OSM_SOURCE})`,
    },
  };
}
