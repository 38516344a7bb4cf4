// Scene entities follow foxglove.SceneUpdate, the richest of the marker models; ROS
// visualization_msgs markers are mapped onto them by the decode seam.

import type { Color, KeyValuePair, Pose, Vector3 } from './geometry.js';
import type { Duration, Time } from './time.js';

export interface ArrowPrimitive {
  /** Tail at the pose origin, pointing along the pose's +X. */
  pose: Pose;
  shaftLength: number;
  shaftDiameter: number;
  headLength: number;
  headDiameter: number;
  color: Color;
}

export interface CubePrimitive { pose: Pose; size: Vector3; color: Color }
export interface SpherePrimitive { pose: Pose; size: Vector3; color: Color }

export interface CylinderPrimitive {
  /** Axis along the pose's +Z, centred on the pose origin. */
  pose: Pose;
  size: Vector3;
  /** Scale of the bottom and top diameters (0 = a cone point). */
  bottomScale: number;
  topScale: number;
  color: Color;
}

export type LineType = 'strip' | 'loop' | 'list';

export interface LinePrimitive {
  type: LineType;
  pose: Pose;
  thickness: number;
  /** Thickness in pixels rather than metres. */
  scaleInvariant: boolean;
  points: Vector3[];
  color: Color;
  /** Per-point colours; empty = use `color`. */
  colors: Color[];
  /** Indices into `points`; empty = all points in order. */
  indices: number[];
}

export interface TriangleListPrimitive {
  pose: Pose;
  points: Vector3[];
  color: Color;
  colors: Color[];
  indices: number[];
}

export interface TextPrimitive {
  pose: Pose;
  /** Always faces the camera. */
  billboard: boolean;
  fontSize: number;
  scaleInvariant: boolean;
  color: Color;
  text: string;
}

export interface ModelPrimitive {
  pose: Pose;
  scale: Vector3;
  color: Color;
  /** Replace the model's own materials with `color`. */
  overrideColor: boolean;
  /** Where to fetch the model (package://, http(s)://, ...) when `data` is empty. */
  url: string;
  mediaType: string;
  /** Embedded model bytes (e.g. GLB); empty when `url` is used. */
  data: Uint8Array;
}

export interface SceneEntity {
  stamp: Time;
  frameId: string;
  id: string;
  /** How long the entity lives after it is received; 0n = until replaced or deleted. */
  lifetime: Duration;
  /** Move with its frame after it was received (otherwise fixed where it was first placed). */
  frameLocked: boolean;
  metadata: KeyValuePair[];
  arrows: ArrowPrimitive[];
  cubes: CubePrimitive[];
  spheres: SpherePrimitive[];
  cylinders: CylinderPrimitive[];
  lines: LinePrimitive[];
  triangles: TriangleListPrimitive[];
  texts: TextPrimitive[];
  models: ModelPrimitive[];
}

export interface SceneEntityDeletion {
  stamp: Time;
  /** 'matching-id' removes the entity `id`; 'all' removes every entity of the topic. */
  type: 'matching-id' | 'all';
  id: string;
}

/** Deletions apply before the entities of the same update. */
export interface SceneUpdate {
  kind: 'scene-update';
  deletions: SceneEntityDeletion[];
  entities: SceneEntity[];
}

/** An entity with every primitive list empty, to fill in. */
export function emptyEntity(stamp: Time, frameId: string, id: string): SceneEntity {
  return {
    stamp, frameId, id, lifetime: 0n, frameLocked: false, metadata: [],
    arrows: [], cubes: [], spheres: [], cylinders: [], lines: [], triangles: [], texts: [], models: [],
  };
}
