// TF: the robotics transform tree (GPU-free, DOM-free).
export * from './transform.js';
export { TfTimeline, type TimelineRead, type TimelineInsert } from './timeline.js';
export { normalizeFrameName } from './frames.js';
export type { FixedJointBridge, TfBridgeInfo, TfBridgeState } from './bridges.js';
export type { TfStatus, TfStatusCode, TfSetResult, TfStatusSeverity } from './status.js';
export * from './buffer.js';
export * from './ecef.js';
export * from './ingest.js';
export * from './anchor.js';
