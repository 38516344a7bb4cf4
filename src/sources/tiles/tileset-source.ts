import { load } from '@loaders.gl/core';
import { Tiles3DLoader } from '@loaders.gl/3d-tiles';
import { Tileset3D, type Tile3D } from '@loaders.gl/tiles';
import { Matrix4 } from '@math.gl/core';
import type { CameraMatrices } from '../../core/camera';
import { horizonFactor } from '../../core/lod/horizon-sse';
import { maxScale, screenSpaceError, type SseView } from '../../core/lod/screen-space-error';
import { geometryBytes } from '../../core/tiles/tile-geometry';
import type { TileRecord, TileStream, TileStreamListener } from '../../core/tiles/tile-stream';
import { redactSecrets } from '../../core/redact';
import { ecefToGeodetic } from '../../core/wgs84';
import { geometryFromContent, type DecodedTileContent } from './gltf-geometry';
import { setTileHooks } from './tile-hooks';
import { SelectionViewport } from './selection-viewport';

// A 3D Tiles tileset streamed by loaders.gl: it traverses, requests, caches and decodes;
// this turns our camera into its selection viewport, steers its screen-space error (field of
// view, the horizon term, the memory budget), orders requests, and hands decoded tiles over
// as canonical geometry. Drawing is the tiles layer's.

export interface TilesetSourceOptions {
  /** Requests in flight at most (default 16). */
  maxRequests?: number;
  /** Byte budget for tile memory (default 256 MiB); the SSE rises when it is exceeded. */
  memoryBudgetBytes?: number;
  /** Target screen-space error in pixels (default 16). */
  maximumScreenSpaceError?: number;
  /** ECEF from the tileset's own frame, for tilesets in local coordinates. */
  modelMatrix?: ArrayLike<number>;
  /** Horizon term: base density (1/m) and strength (pixels). */
  horizonDensity?: number;
  horizonFactor?: number;
  /** Where draco_wasm_wrapper.js and draco_decoder.wasm are served (default: /draco/ of the page). */
  dracoBaseUrl?: string;
  /** Extra loaders.gl load options (fetch headers, query parameters for keys). */
  loadOptions?: Record<string, unknown>;
}


type LoadersTile = Omit<Tile3D, 'header' | 'content'> & {
  id: string;
  header: { contents?: Array<{ uri: string }> };
  content: (DecodedTileContent & Record<string, unknown>) | null;
  boundingVolume: { center: ArrayLike<number> };
  tileDrawn?: boolean;
  _getPriority(): number;
  url: string;
};

export class TilesetSource implements TileStream {
  #tileset!: Tileset3D;
  readonly #init: { json: unknown; url: string; opts: TilesetSourceOptions; loadOptions: Record<string, unknown> };
  readonly #viewport = new SelectionViewport();
  readonly #records = new Map<string, TileRecord>();
  readonly #opts: Required<Pick<TilesetSourceOptions, 'horizonDensity' | 'horizonFactor'>>;
  readonly #listeners = new Set<TileStreamListener>();
  readonly #failed = new Set<string>();
  /** Problems found in the tileset itself, told to every listener when it joins. */
  readonly #openIssues: Array<[string, string]> = [];
  readonly #viewDir = [0, 0, -1];
  readonly #eye = new Float64Array(3);
  readonly #sseView: SseView = { heightPx: 1, fovY: 1, horizonDensity: 0, horizonStrength: 0 };
  /** Every request ends as exactly one of completed, cancelled or failed; `inFlight` are the rest. */
  #counts = { requested: 0, completed: 0, cancelled: 0, failed: 0, inFlight: 0, unloaded: 0 };
  #peakMemoryBytes = 0;
  /** Divides every tile's SSE: above 1 the whole view is coarser, to stay inside the budget. */
  #sseCoarsening = 1;
  readonly #cooldown = new Map<string, number>();
  readonly #multi = new Map<string, 'loading' | 'failed' | TileRecord>();
  #multiBytes = 0;
  get #budget(): number {
    return this.#init.opts.memoryBudgetBytes ?? 256 * 2 ** 20;
  }
  selected: TileRecord[] = [];

  private constructor(json: unknown, url: string, opts: TilesetSourceOptions, loadOptions: Record<string, unknown>) {
    this.#opts = { horizonDensity: opts.horizonDensity ?? 2.0e-4, horizonFactor: opts.horizonFactor ?? 24 };
    this.#init = { json, url, opts, loadOptions };
    this.#create();
  }

  /** Builds loaders.gl's tileset (again after reload()). */
  #create(): void {
    const { json, url, opts, loadOptions } = this.#init;
    this.#tileset = new Tileset3D(json as never, {
      maxRequests: opts.maxRequests ?? 16,
      maximumMemoryUsage: this.#budget / 2 ** 20,
      memoryCacheOverflow: 0,
      // Our own budget control (below) replaces loaders.gl's gradual SSE adjustment.
      memoryAdjustedScreenSpaceError: false,
      maximumScreenSpaceError: opts.maximumScreenSpaceError ?? 16,
      ...(opts.modelMatrix ? { modelMatrix: new Matrix4(Array.from(opts.modelMatrix)) } : {}),
      loadOptions,
      onTileLoad: (t: Tile3D) => this.#onLoad(t as LoadersTile),
      onTileUnload: (t: Tile3D) => this.#onUnload(t as LoadersTile),
      onTileError: (t: Tile3D, message: string) => this.#fail(tileUrl(t as LoadersTile) ?? url, message),
    } as never);
    // The cache trims against this field, not the option of the same name.
    (this.#tileset as unknown as { maximumMemoryUsage: number }).maximumMemoryUsage = this.#budget / 2 ** 20;
    // loaders.gl logs failed tiles with their full URL (keys included) to the console; report
    // them through our error path only, redacted.
    const ts = this.#tileset as unknown as { _onTileLoadError(t: Tile3D, e: Error): void; stats: { get(n: string): { incrementCount(): void } } };
    ts._onTileLoadError = (t: Tile3D, e: Error) => {
      ts.stats.get('Failed Tile Loads').incrementCount();
      this.#failed.add(t.id);
      this.#fail(tileUrl(t as LoadersTile) ?? url, e?.message ?? String(e));
    };
    // Account for every request: loaders.gl resolves a cancelled one with no content and no error.
    const tsl = this.#tileset as unknown as { _loadTile(t: Tile3D): Promise<void> };
    const load = tsl._loadTile.bind(tsl);
    tsl._loadTile = async (t: Tile3D) => {
      this.#counts.requested++;
      this.#counts.inFlight++;
      try {
        await load(t);
      } finally {
        this.#counts.inFlight--;
        const lt = t as LoadersTile;
        if (this.#failed.delete(t.id)) this.#counts.failed++;
        else if (lt.content) this.#counts.completed++;
        else this.#counts.cancelled++;
        if (lt.content) this.#enforceBudget(lt);
      }
    };
    setTileHooks(this.#tileset, {
      priority: (t, base) => this.#priority(t as LoadersTile, base),
      screenSpaceError: (t, useParent) => this.#sse(t as LoadersTile, useParent),
    });
  }

  static async open(url: string, opts: TilesetSourceOptions = {}): Promise<TilesetSource> {
    const loadOptions = {
      worker: false, // workers would be fetched from a CDN; decoding stays in this thread
      '3d-tiles': { loadGLTF: true },
      gltf: { loadImages: true, decompressMeshes: true },
      ...dracoLibraries(opts.dracoBaseUrl),
      ...opts.loadOptions,
    };
    let json: unknown;
    try {
      json = await load(url, Tiles3DLoader, loadOptions as never);
    } catch (err) {
      throw new Error(redactSecrets(`tileset ${url} could not be loaded: ${(err as Error).message}`));
    }
    const source = new TilesetSource(json, url, opts, loadOptions);
    await (source.#tileset as unknown as { tilesetInitializationPromise: Promise<void> }).tilesetInitializationPromise;
    return source;
  }

  listen(l: TileStreamListener): () => void {
    this.#listeners.add(l);
    for (const [url, message] of this.#openIssues) l.error?.(url, message);
    return () => this.#listeners.delete(l);
  }

  attributions(): string[] {
    const count = new Map<string, number>();
    for (const r of this.selected) {
      // Google's tiles list several providers separated by ';'.
      for (const a of (r.attribution ?? '').split(';').map((x) => x.trim()).filter(Boolean)) count.set(a, (count.get(a) ?? 0) + 1);
    }
    return [...count.entries()].sort((a, b) => b[1] - a[1]).map(([a]) => a);
  }

  /**
   * Starts over with every tile unloaded, so that all of them are fetched and handed over again
   * (after a device loss: the GPU copies are gone and the decoded ones were freed on upload).
   */
  reload(): void {
    for (const id of [...this.#records.keys(), ...this.#multi.keys()]) for (const l of this.#listeners) l.unloaded?.(id);
    this.#records.clear();
    this.#multi.clear();
    this.#multiBytes = 0;
    this.selected.length = 0;
    (this.#tileset as unknown as { destroy(): void }).destroy();
    this.#create();
  }

  get tileset(): Tileset3D {
    return this.#tileset;
  }

  get counts(): Readonly<{ requested: number; completed: number; cancelled: number; failed: number; inFlight: number; unloaded: number }> {
    return this.#counts;
  }

  get memoryBudgetBytes(): number {
    return this.#budget;
  }

  /** Highest memoryBytes seen after any update. */
  get peakMemoryBytes(): number {
    return this.#peakMemoryBytes;
  }

  /** Bytes loaders.gl counts against the budget (our GPU bytes once uploaded). */
  get memoryBytes(): number {
    return (this.#tileset as unknown as { gpuMemoryUsageInBytes: number }).gpuMemoryUsageInBytes + this.#multiBytes;
  }

  get loading(): number {
    let multi = 0;
    for (const v of this.#multi.values()) if (v === 'loading') multi++;
    return (this.#tileset as unknown as { _pendingCount: number })._pendingCount + multi;
  }

  /** Runs one traversal for this camera; `selected` then lists the tiles to draw. */
  update(camera: CameraMatrices): void {
    const ts = this.#tileset as unknown as { doUpdate(v: unknown): void; selectedTiles: LoadersTile[]; _emptyTiles: LoadersTile[] };
    const v = camera.view;
    this.#viewDir[0] = -v[2];
    this.#viewDir[1] = -v[6];
    this.#viewDir[2] = -v[10];
    const alt = ecefToGeodetic(camera.eye[0], camera.eye[1], camera.eye[2]).height;
    this.#sseView.heightPx = camera.height;
    this.#sseView.fovY = camera.fovY;
    this.#sseView.horizonDensity = this.#opts.horizonDensity * horizonFactor(this.#viewDir, camera.eye, alt);
    this.#sseView.horizonStrength = this.#opts.horizonFactor;
    this.#eye.set(camera.eye);
    ts.doUpdate(this.#viewport.update(camera));
    this.#peakMemoryBytes = Math.max(this.#peakMemoryBytes, this.memoryBytes);
    // Relax the coarsening while there is room again.
    if (this.#sseCoarsening > 1 && this.memoryBytes < 0.6 * this.#budget) this.#sseCoarsening = Math.max(1, this.#sseCoarsening / 1.1);
    this.selected.length = 0;
    for (const t of ts.selectedTiles) {
      const r = this.#records.get(t.id);
      if (r) this.selected.push(r);
    }
    // loaders.gl sees a tile with several contents as empty: it lands among the empty tiles.
    for (const t of ts._emptyTiles ?? []) if (t.header?.contents?.length) this.#selectMultiple(t);
  }

  /** Tells loaders.gl a tile reached the screen, so it can let go of the tiles it held back. */
  markDrawn(id: string): void {
    const t = (this.#tileset as unknown as { _tiles: Record<string, LoadersTile> })._tiles[id];
    if (t) t.tileDrawn = true;
  }

  /** The layer calls this once the tile is on the GPU: the decoded arrays can go. */
  releaseCpu(id: string, gpuBytes: number): void {
    const r = this.#records.get(id);
    if (r) r.geometry = null;
    const t = (this.#tileset as unknown as { _tiles: Record<string, LoadersTile> })._tiles[id];
    if (t?.content) {
      // Keep the content object (loaders.gl would fetch the tile again without it), drop its arrays.
      for (const k of ['gltf', 'attributes', 'featureTableBinary', 'batchTableBinary', 'batchTableJson']) delete t.content[k];
      this.#setTileBytes(t, gpuBytes);
    }
  }

  #setTileBytes(t: LoadersTile, bytes: number): void {
    const tt = t as unknown as { gpuMemoryUsageInBytes: number };
    const ts = this.#tileset as unknown as { gpuMemoryUsageInBytes: number };
    ts.gpuMemoryUsageInBytes += bytes - (tt.gpuMemoryUsageInBytes ?? 0);
    tt.gpuMemoryUsageInBytes = bytes;
  }

  /**
   * 3D Tiles 1.1 tiles with several contents: loaders.gl treats them as empty, so their
   * contents are loaded here (each through loaders.gl's tile loader), merged into one record.
   */
  #selectMultiple(t: LoadersTile): void {
    const state = this.#multi.get(t.id);
    if (state && state !== 'loading' && state !== 'failed') {
      this.selected.push(state);
      return;
    }
    if (state) return;
    this.#multi.set(t.id, 'loading');
    this.#counts.requested++;
    this.#counts.inFlight++;
    const ts = this.#tileset as unknown as { basePath: string; getTileUrl(u: string): string };
    const urls = t.header.contents!.map((c) => ts.getTileUrl(new URL(c.uri, `${ts.basePath}/`).href));
    const c = t.boundingVolume.center;
    const centre: [number, number, number] = [c[0], c[1], c[2]];
    const transform = (t as unknown as { computedTransform: ArrayLike<number> }).computedTransform;
    Promise.all(urls.map((u) => load(u, Tiles3DLoader, this.#init.loadOptions as never).then((content) => ({ u, content }))))
      .then((parts) => {
        const primitives = [];
        let radius = 0;
        for (const { content } of parts) {
          const decoded = content as DecodedTileContent & { rtcCenter?: number[]; gltfUpAxis?: string };
          const m = new Matrix4(Array.from(transform));
          if (decoded.rtcCenter) m.translate(decoded.rtcCenter);
          if ((decoded.gltfUpAxis ?? 'Y') === 'Y') m.rotateX(Math.PI / 2);
          const g = geometryFromContent({ ...decoded, cartesianModelMatrix: m }, centre);
          primitives.push(...g.primitives);
          radius = Math.max(radius, g.radius);
        }
        const record: TileRecord = { id: t.id, geometry: { centre, radius, primitives }, centre, radius, attribution: null };
        this.#multiBytes += geometryBytes(record.geometry!);
        this.#multi.set(t.id, record);
        this.#counts.completed++;
        for (const l of this.#listeners) l.loaded?.(record);
      })
      .catch((err: Error) => {
        this.#multi.set(t.id, 'failed');
        this.#counts.failed++;
        this.#fail(urls.join(', '), err.message);
      })
      .finally(() => this.#counts.inFlight--);
  }

  /** Our SSE: the geometric error scaled by the tile's transform, the horizon term ours. */
  #sse(t: LoadersTile, useParent: boolean): number {
    const tt = t as unknown as { lodMetricValue: number; parent?: { lodMetricValue: number }; computedTransform: ArrayLike<number>; _distanceToCamera: number };
    const error = useParent ? (tt.parent?.lodMetricValue ?? tt.lodMetricValue) : tt.lodMetricValue;
    return screenSpaceError(error * maxScale(tt.computedTransform), tt._distanceToCamera, this.#sseView) / this.#sseCoarsening;
  }

  /**
   * The budget is a hard limit: after a load, evict tiles not in view; if that is not enough,
   * drop the tile that just arrived and make the whole view coarser, so the cached bytes never
   * exceed the budget (the SSE relaxes again in update() once there is room).
   */
  #enforceBudget(tile: LoadersTile): void {
    const ts = this.#tileset as unknown as {
      _unloadTiles(): void;
      _cache: { unloadTile(ts: unknown, t: unknown, cb: (ts: { _unloadTile(t: unknown): void }, t: unknown) => void): void };
    };
    const note = () => (this.#peakMemoryBytes = Math.max(this.#peakMemoryBytes, this.memoryBytes));
    if (this.memoryBytes <= this.#budget) return void note();
    ts._unloadTiles();
    if (this.memoryBytes <= this.#budget) return void note();
    ts._cache.unloadTile(ts, tile, (tileset, t) => tileset._unloadTile(t));
    this.#sseCoarsening = Math.min(this.#sseCoarsening * 1.5, 1e6);
    this.#cooldown.set(tile.id, performance.now() + 2000);
    note();
  }

  /** Lower loads first: loaders.gl's SSE order, then tiles nearer the screen centre. */
  #priority(t: LoadersTile, base: number): number {
    const eye = this.#eye;
    const dir = this.#viewDir;
    const c = t.boundingVolume.center;
    const dx = c[0] - eye[0], dy = c[1] - eye[1], dz = c[2] - eye[2];
    const cos = (dx * dir[0] + dy * dir[1] + dz * dir[2]) / (Math.hypot(dx, dy, dz) || 1);
    // A tile just dropped for the budget waits before it is asked for again (cancelled meanwhile).
    const until = this.#cooldown.get(t.id);
    if (until !== undefined) {
      if (performance.now() < until) return -1;
      this.#cooldown.delete(t.id);
    }
    return base + Math.max(1 - cos, 0) * 8;
  }

  #onLoad(t: LoadersTile): void {
    if (!t.content) return;
    const c = t.boundingVolume.center;
    const centre: [number, number, number] = [c[0], c[1], c[2]];
    try {
      const geometry = geometryFromContent(t.content, centre);
      // Count what the tile will take on the GPU (textures decoded, mips) from the start.
      this.#setTileBytes(t, geometryBytes(geometry));
      const copyright = (t.content.gltf as { asset?: { copyright?: string } } | undefined)?.asset?.copyright;
      const record: TileRecord = { id: t.id, geometry, centre, radius: geometry.radius, attribution: copyright?.trim() || null };
      this.#records.set(t.id, record);
      for (const l of this.#listeners) l.loaded?.(record);
    } catch (err) {
      this.#failed.add(t.id);
      this.#fail(tileUrl(t) ?? 'tile', (err as Error).message);
    }
  }

  #onUnload(t: LoadersTile): void {
    this.#records.delete(t.id);
    this.#counts.unloaded++;
    for (const l of this.#listeners) l.unloaded?.(t.id);
  }

  #fail(url: string, message: string): void {
    const u = redactSecrets(url);
    const m = redactSecrets(message);
    for (const l of this.#listeners) l.error?.(u, m);
  }

  destroy(): void {
    (this.#tileset as unknown as { destroy(): void }).destroy();
    this.#records.clear();
  }
}

function tileUrl(t: LoadersTile): string | undefined {
  const ts = (t as unknown as { tileset?: { getTileUrl?(u: string): string } }).tileset;
  const content = (t as unknown as { contentUrl?: string }).contentUrl;
  return content ? (ts?.getTileUrl?.(content) ?? content) : undefined;
}


/**
 * The Draco decoder served with the app (public/draco/), so loaders.gl never reaches for its
 * CDN. Outside a page (Node tests) there is no origin to serve it from, and nothing is set.
 */
function dracoLibraries(base?: string): { modules?: Record<string, string> } {
  const origin = typeof location !== 'undefined' ? location.href : undefined;
  if (!base && !origin) return {};
  const root = new URL(base ?? '/draco/', origin).href.replace(/\/?$/, '/');
  return { modules: { 'draco_wasm_wrapper.js': `${root}draco_wasm_wrapper.js`, 'draco_decoder.wasm': `${root}draco_decoder.wasm` } };
}
