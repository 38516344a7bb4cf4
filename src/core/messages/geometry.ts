// Small value types shared by all canonical messages. Plain objects (not typed arrays) so
// they compare, log and serialise naturally; bulk data lives in the typed arrays of the
// messages that carry it.

export interface Vector2 { x: number; y: number }
export interface Vector3 { x: number; y: number; z: number }
/** Unit quaternion, (x, y, z) vector part and w scalar part, as in ROS and Foxglove. */
export interface Quaternion { x: number; y: number; z: number; w: number }
export interface Pose { position: Vector3; orientation: Quaternion }
/** RGBA, each component 0..1. */
export interface Color { r: number; g: number; b: number; a: number }
export interface KeyValuePair { key: string; value: string }

export function identityPose(): Pose {
  return { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } };
}
