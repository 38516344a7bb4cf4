import type { CameraMatrices } from '../camera';
import type { TileGeometry } from './tile-geometry';

// What the tiles layer needs from a tile source (a streamed 3D Tiles tileset, or anything
// else that selects tiles for a camera): selection per frame, decoded geometry handed over
// once, and word of unloads and failures.

export interface TileRecord {
  id: string;
  /** Canonical geometry while it waits for upload; null once the layer has taken it. */
  geometry: TileGeometry | null;
  centre: [number, number, number];
  radius: number;
  /** Data attribution the tile's content carries (glTF asset.copyright), if any. */
  attribution: string | null;
}

export interface TileStreamListener {
  loaded?(tile: TileRecord): void;
  unloaded?(id: string): void;
  error?(url: string, message: string): void;
}

export interface TileStream {
  /** Runs selection for this camera; `selected` then lists the tiles to draw. */
  update(camera: CameraMatrices): void;
  readonly selected: readonly TileRecord[];
  /** The layer has the tile on the GPU (`gpuBytes`); the decoded copy can be dropped. */
  releaseCpu(id: string, gpuBytes: number): void;
  /** The tile reached the screen (lets the source release tiles it held back). */
  markDrawn(id: string): void;
  /** Requests still in flight. */
  readonly loading: number;
  /** Bytes counted against the source's memory budget. */
  readonly memoryBytes: number;
  /** The budget itself (bytes). */
  readonly memoryBudgetBytes: number;
  listen(l: TileStreamListener): () => void;
  /** Drops every tile and fetches them again (the layer lost its GPU copies). */
  reload?(): void;
  /** Attributions of the tiles selected now, most frequent first (what the screen must credit). */
  attributions(): string[];
}
