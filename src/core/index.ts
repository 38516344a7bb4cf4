// GPU-free math core: no DOM, no WebGPU. f64 throughout; convert at upload.
export * from './wgs84.js';
export * from './enu.js';
export * as mat4 from './mat4.js';
export { relativeToCentre, viewMatrixRelativeToEye, relativeToEye, eyeFromView, toFloat32 } from './mat4.js';
export type { Mat4 } from './mat4.js';
export * from './projection.js';
export * from './frustum.js';
export * from './tf/index.js';
export * as player from './player/index.js';
export * as sun from './sun/index.js';
export * as robotCamera from './robot-camera/index.js';
