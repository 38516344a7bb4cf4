// The player: a pure clock, a decoded-batch cache, state rebuild for backward seeks and
// render keys that gate repaints. GPU-free, DOM-free, independent of any source format.

export * from './source.js';
export * from './clock.js';
export * from './estimate-bytes.js';
export * from './batch-cache.js';
export * from './time-search.js';
export * from './latest-state.js';
export * from './scene-entity-store.js';
export * from './render-keys.js';
export * from './stream-loader.js';
export * from './player.js';
export * from './world-anchor.js';
export * from './density.js';
export * from './live-state.js';
