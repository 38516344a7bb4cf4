import type { FrameTransform, FrameTransforms } from '../../../core/messages/index.js';
import { frameId, list, obj, quat, stampOf, time, vec3, type Obj } from './values.js';

export function fromTransformStamped(m: Obj): FrameTransform {
  const t = obj(m.transform);
  return {
    stamp: stampOf(m),
    parentFrameId: frameId(obj(m.header).frame_id),
    childFrameId: frameId(m.child_frame_id),
    translation: vec3(t.translation),
    rotation: quat(t.rotation),
  };
}

export function fromFoxgloveTransform(m: Obj): FrameTransform {
  return {
    stamp: time(m.timestamp),
    parentFrameId: frameId(m.parent_frame_id),
    childFrameId: frameId(m.child_frame_id),
    translation: vec3(m.translation),
    rotation: quat(m.rotation),
  };
}

const isStaticTopic = (topic: string) => topic.endsWith('tf_static');

export const transformMappers = {
  'tf2_msgs/TFMessage': (m: Obj, topic: string): FrameTransforms => ({
    kind: 'frame-transforms', isStatic: isStaticTopic(topic), transforms: list(m.transforms).map((t) => fromTransformStamped(obj(t))),
  }),
  'geometry_msgs/TransformStamped': (m: Obj, topic: string): FrameTransforms => ({
    kind: 'frame-transforms', isStatic: isStaticTopic(topic), transforms: [fromTransformStamped(m)],
  }),
  'foxglove.FrameTransform': (m: Obj, topic: string): FrameTransforms => ({
    kind: 'frame-transforms', isStatic: isStaticTopic(topic), transforms: [fromFoxgloveTransform(m)],
  }),
  'foxglove.FrameTransforms': (m: Obj, topic: string): FrameTransforms => ({
    kind: 'frame-transforms', isStatic: isStaticTopic(topic), transforms: list(m.transforms).map((t) => fromFoxgloveTransform(obj(t))),
  }),
};
