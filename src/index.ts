// The library's public entry: the engine, the layers that exist so far, and the GPU-free core.

export { Renderer, create } from './engine/renderer';
export type { CameraSpec, RenderTarget, RendererEvents, RendererOptions, RendererStats } from './engine/renderer';
export type { Layer, LayerContext } from './engine/layer';
export type { FrameInfo } from './engine/frame/frame-info';
export type { PassName } from './engine/frame/frame-graph';
export type { FrameStats } from './engine/frame/frame-stats';
export { TONEMAPS, type Tonemap } from './engine/present/tonemap';
export { WebGPUUnavailableError } from './engine/gpu/device';
export { liveResourceCounts } from './engine/gpu/resources';
export { GlobeLayer, type GlobeOptions } from './layers/globe/globe-layer';
export { TilesLayer, type TilesLayerOptions } from './layers/tiles/tiles-layer';
export { TilesetSource, type TilesetSourceOptions } from './sources/tiles/tileset-source';
export type { TileStream, TileRecord } from './core/tiles/tile-stream';
export { LineLayer } from './layers/grid/line-layer';
export { gridLines, type GridOptions, type LineSet } from './layers/grid/grid-geometry';
export { SolidMeshLayer, type PlacedMesh } from './layers/mesh/solid-mesh-layer';
export { axisTriad, box, quad, merge, type ColoredMesh } from './layers/mesh/shapes';
export * as core from './core/index';
export type { GlobeView, LookAtView, CameraMatrices } from './core/camera';
export type { OrbitState } from './core/globe-camera/index';
