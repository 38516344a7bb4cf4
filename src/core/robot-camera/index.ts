// The robotics camera: four models (orbit, XY-orbit, fly, top-down orthographic) over one shared,
// serialisable state in the robot's fixed frame, as pure functions. GPU-free and DOM-free.
export * from './state.js';
export * from './matrices.js';
export * from './near-far.js';
export * from './camera-relative.js';
export * from './ray.js';
export * from './zoom.js';
export * from './ground-lock.js';
export * from './orbit-pan.js';
export * from './fly.js';
export * from './switch-model.js';
export * from './follow.js';
export * from './url-state.js';
