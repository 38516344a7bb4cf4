// Canonical robotics messages: the one shape each kind of data takes after decoding, GPU-free
// and DOM-free so layers, sources and core/ (TF) share them.

export * from './time.js';
export * from './geometry.js';
export * from './transform.js';
export * from './point-cloud.js';
export * from './laser-scan.js';
export * from './image.js';
export * from './pose.js';
export * from './scene.js';
export * from './grid.js';
export * from './robot.js';
export * from './navigation.js';
export * from './canonical.js';
