// The sun: apparent ephemeris in ECEF, local solar time, the interim sky-light model, and the
// panel's date/time controls. GPU-free; nothing here depends on a reference ephemeris library.
export * from './sun-position.js';
export * from './solar-time.js';
export * from './sky-light.js';
export * from './time-of-day.js';
