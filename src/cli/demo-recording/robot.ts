// The demo rover: a four-wheeled skid-steer robot with a 16-beam lidar on a mast, a forward depth
// camera and a GNSS antenna. Mounts are defined once here; the URDF, the static transforms and
// the sensor simulation all read them, so they cannot disagree.

import { quatFromAxisAngle, quatMultiply } from '../../core/tf/transform.js';
import { CHASSIS } from './chassis-stl.js';

export interface Mount {
  parent: string;
  child: string;
  xyz: [number, number, number];
  /** Quaternion x, y, z, w. */
  rotation: [number, number, number, number];
}

export const PACKAGE = 'worldframe_demo';
export const CHASSIS_MESH = 'meshes/chassis.stl';
export const ROBOT_NAME = 'worldframe_demo_rover';

export const WHEEL_RADIUS = 0.14;
export const WHEEL_WIDTH = 0.08;
const WHEEL_X = 0.27, WHEEL_Y = 0.33;
/** Forward pitch of the camera, radians (positive = looking down, ROS convention). */
export const CAMERA_PITCH = (8 * Math.PI) / 180;

const IDENTITY: [number, number, number, number] = [0, 0, 0, 1];

function pitched(angle: number): [number, number, number, number] {
  const q = quatFromAxisAngle([0, 0, 0, 0], [0, 1, 0], angle);
  return [q[0], q[1], q[2], q[3]];
}

/** camera_link (x forward, z up) -> optical frame (z forward, x right, y down): rpy (-90°, 0, -90°). */
export const OPTICAL_ROTATION: [number, number, number, number] = [-0.5, 0.5, -0.5, 0.5];

export const WHEELS = ['front_left', 'front_right', 'rear_left', 'rear_right'].map((name, i): Mount => ({
  parent: 'base_link', child: `${name}_wheel`,
  xyz: [i < 2 ? WHEEL_X : -WHEEL_X, i % 2 === 0 ? WHEEL_Y : -WHEEL_Y, WHEEL_RADIUS], rotation: IDENTITY,
}));

export const LIDAR: Mount = { parent: 'base_link', child: 'lidar_link', xyz: [0.1, 0, 0.82], rotation: IDENTITY };
export const CAMERA: Mount = { parent: 'base_link', child: 'camera_link', xyz: [0.43, 0, 0.33], rotation: pitched(CAMERA_PITCH) };
export const CAMERA_OPTICAL: Mount = { parent: 'camera_link', child: 'camera_optical', xyz: [0, 0, 0], rotation: OPTICAL_ROTATION };
export const GNSS: Mount = { parent: 'base_link', child: 'gnss_link', xyz: [-0.25, 0, 0.62], rotation: IDENTITY };

/** Every fixed transform of the robot, for /tf_static (parents before children). */
export const STATIC_MOUNTS: Mount[] = [LIDAR, CAMERA, CAMERA_OPTICAL, GNSS, ...WHEELS];

/** base_link -> camera_optical in one rotation (for the depth camera's rays). */
export function opticalInBase(): { xyz: [number, number, number]; rotation: number[] } {
  const q = quatMultiply([0, 0, 0, 0], CAMERA.rotation, OPTICAL_ROTATION);
  return { xyz: CAMERA.xyz, rotation: [q[0], q[1], q[2], q[3]] };
}

function rpyOf(q: readonly number[]): string {
  const [x, y, z, w] = q;
  const roll = Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const pitch = Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x))));
  const yaw = Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return [roll, pitch, yaw].map((a) => +a.toFixed(9)).join(' ');
}

const origin = (m: Mount) => `<origin xyz="${m.xyz.join(' ')}" rpy="${rpyOf(m.rotation)}"/>`;

function fixedJoint(m: Mount): string {
  return `  <joint name="${m.child}_joint" type="fixed">\n    <parent link="${m.parent}"/>\n    <child link="${m.child}"/>\n    ${origin(m)}\n  </joint>`;
}

interface LinkOptions { origin?: string; collision?: boolean }

function link(name: string, geometry: string, material: string, opts: LinkOptions = {}): string {
  const o = opts.origin ? `${opts.origin}\n      ` : '';
  const body = `${o}<geometry>${geometry}</geometry>`;
  return `  <link name="${name}">\n    <visual>\n      ${body}\n      <material name="${material}"/>\n    </visual>\n` +
    (opts.collision === false ? '' : `    <collision>\n      ${body}\n    </collision>\n`) + '  </link>';
}

/** The URDF text (also the /robot_description message and a metadata record). */
export function urdf(): string {
  const wheelGeometry = `<cylinder radius="${WHEEL_RADIUS}" length="${WHEEL_WIDTH}"/>`;
  const [sx, sy, sz] = CHASSIS.size;
  const mastLength = LIDAR.xyz[2] - 0.035 - CHASSIS.top;
  const parts = [
    '<?xml version="1.0"?>',
    '<!-- Worldframe demo rover (npm run build:demo-recording). base_link: centre of the wheelbase on the ground, x forward, z up. -->',
    `<robot name="${ROBOT_NAME}">`,
    '  <material name="body"><color rgba="0.93 0.55 0.12 1"/></material>',
    '  <material name="rubber"><color rgba="0.08 0.08 0.08 1"/></material>',
    '  <material name="sensor"><color rgba="0.2 0.22 0.25 1"/></material>',
    '  <link name="base_link">',
    '    <visual>',
    `      <geometry><mesh filename="package://${PACKAGE}/${CHASSIS_MESH}"/></geometry>`,
    '      <material name="body"/>',
    '    </visual>',
    // The lidar mast: a second visual of the body, so it needs no frame of its own.
    '    <visual>',
    `      <origin xyz="${LIDAR.xyz[0]} 0 ${(CHASSIS.top + mastLength / 2).toFixed(4)}" rpy="0 0 0"/>`,
    `      <geometry><cylinder radius="0.015" length="${mastLength.toFixed(4)}"/></geometry>`,
    '      <material name="sensor"/>',
    '    </visual>',
    '    <collision>',
    `      <origin xyz="${CHASSIS.centre.join(' ')}" rpy="0 0 0"/>`,
    `      <geometry><box size="${sx} ${sy} ${sz}"/></geometry>`,
    '    </collision>',
    '  </link>',
    // Wheels: cylinders turned so their axis is the link's y (the axle).
    ...WHEELS.map((w) => link(w.child, wheelGeometry, 'rubber', { origin: '<origin xyz="0 0 0" rpy="1.570796327 0 0"/>' })),
    link(LIDAR.child, '<cylinder radius="0.05" length="0.07"/>', 'sensor'),
    link(CAMERA.child, '<box size="0.03 0.12 0.03"/>', 'sensor'),
    '  <link name="camera_optical"/>',
    link(GNSS.child, '<cylinder radius="0.04" length="0.015"/>', 'sensor', { collision: false }),
    ...STATIC_MOUNTS.map(fixedJoint),
    '</robot>',
    '',
  ];
  return parts.join('\n');
}
