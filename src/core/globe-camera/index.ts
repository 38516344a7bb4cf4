// The globe camera: one geographic orbit (movable centre, range, world-vector orientation),
// its motions, picking rays and the ground-collision clamp. GPU-free and DOM-free.
export * as v3 from './vec3.js';
export type { Vec3 } from './vec3.js';
export * from './orbit-state.js';
export * from './orbit-camera.js';
export * from './ray.js';
export * from './carry.js';
export * from './pan.js';
export * from './orbit.js';
export * from './zoom.js';
export * from './fly.js';
export * from './collision.js';
