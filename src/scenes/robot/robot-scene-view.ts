// What a robot session draws on the globe, whichever source feeds it (a recording or a live
// stream): TF frames, the fixed-frame grid and the point clouds, all in the fixed frame and
// placed by the world anchor, so tiles and robot share one world and one depth buffer.

import type { WorldAnchorResult } from '../../core/player/world-anchor';
import type { TfBuffer, TfLookupTime } from '../../core/tf/buffer';
import { createTransform } from '../../core/tf/transform';
import type { Renderer } from '../../engine/renderer';
import { gridLines, type LineSet } from '../../layers/grid/grid-geometry';
import { LineLayer } from '../../layers/grid/line-layer';
import { tfFrameLines } from '../../layers/tf/tf-frame-lines';
import type { RobotSceneSettings } from './scene-settings';
import type { LaserScan, PointCloud } from '../../core/messages/index';
import { multiply, transformPoint } from '../../core/mat4';
import { transformToMat4 } from '../../core/tf/transform';
import { cloudWords, type CloudWords } from '../../layers/points/cloud-words';
import { chooseDefaultColor, type PointColorSettings } from '../../layers/points/color-modes';
import { PointCloudLayer, type PlacedCloud } from '../../layers/points/point-cloud-layer';
import type { CameraCalibration, CompressedImage, RawImage } from '../../core/messages/index';
import { decodeDepthImage } from '../../layers/depth/depth-image';
import { joinCamera } from '../../layers/depth/camera-join';
import { depthWords } from '../../layers/points/depth-words';

const IDENTITY = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const EMPTY: LineSet = { positions: new Float32Array(0), colors: new Float32Array(0) };

export class RobotSceneView {
  readonly frames = new LineLayer('tf-frames', EMPTY, IDENTITY);
  readonly grid = new LineLayer('fixed-grid', EMPTY, IDENTITY);
  #world: WorldAnchorResult | undefined;
  #gridKey = '';
  #last: { tf: TfBuffer; t: TfLookupTime } | undefined;
  readonly #tr = createTransform();
  readonly #clouds = new Map<string, { layer: PointCloudLayer; last?: { tf: TfBuffer; msgs: readonly (PointCloud | LaserScan)[] } }>();
  /** Decoded words per message and colour field: re-visited messages reuse their GPU buffer. */
  readonly #words = new WeakMap<object, { field: string | undefined; words: CloudWords }>();
  readonly #fixedFromFrame = new Float64Array(16);

  constructor(readonly renderer: Renderer, readonly settings: RobotSceneSettings, private readonly onStatus: (m: string) => void = () => undefined) {
    renderer.addLayer(this.grid);
    renderer.addLayer(this.frames);
  }

  get world(): WorldAnchorResult | undefined { return this.#world; }
  set world(w: WorldAnchorResult | undefined) {
    this.#world = w;
    this.#gridKey = '';
    if (!w) { this.frames.setLines(EMPTY); this.grid.setLines(EMPTY); }
  }

  /** Redraws the frames as TF has them at t (the playhead, or 'latest' for live data). */
  updateFrames(tf: TfBuffer, t: TfLookupTime): void {
    this.#last = { tf, t };
    const w = this.#world;
    if (!w) return;
    const f = this.settings.frames;
    const lines = f.visible ? tfFrameLines(tf, w.fixedFrame, t, { axisLength: f.axisLength, links: f.links }).lines : EMPTY;
    this.frames.setLines(lines, w.anchor.ecefFromMap);
    this.#updateGrid();
  }

  #updateGrid(): void {
    const w = this.#world, g = this.settings.grid;
    const key = w ? `${g.visible}:${g.halfSize}:${g.spacing}` : '';
    if (!w || key === this.#gridKey) return;
    this.#gridKey = key;
    this.grid.setLines(g.visible ? gridLines({ halfSize: g.halfSize, spacing: g.spacing, majorEvery: 10 }) : EMPTY, w.anchor.ecefFromMap);
  }

  /** Redraws with the current settings (the panel changed something). */
  redraw(): void {
    if (this.#last) this.updateFrames(this.#last.tf, this.#last.t);
    else this.#updateGrid();
    for (const [topic, e] of this.#clouds) if (e.last) this.updateClouds(topic, e.last.msgs, e.last.tf);
  }

  /** The point layer of a topic (created on first use with defaults from its first message). */
  cloudLayer(topic: string, first?: PointCloud | LaserScan): PointCloudLayer {
    let e = this.#clouds.get(topic);
    if (!e) {
      const defaults: Partial<PointColorSettings> = first ? chooseDefaultColor(first) : {};
      e = { layer: new PointCloudLayer(`points:${topic}`, defaults) };
      this.#clouds.set(topic, e);
      this.renderer.addLayer(e.layer);
    }
    return e.layer;
  }

  get cloudTopics(): string[] { return [...this.#clouds.keys()]; }

  /**
   * Shows these messages of a cloud topic (the latest, or the last N seconds with decay), each
   * placed by TF at its own header stamp, so a decayed sweep stays where it was measured.
   */
  updateClouds(topic: string, msgs: readonly (PointCloud | LaserScan)[], tf: TfBuffer): void {
    const w = this.#world;
    const layer = this.cloudLayer(topic, msgs[0]);
    const entry = this.#clouds.get(topic)!;
    entry.last = { tf, msgs };
    if (!w) return;
    const placed: PlacedCloud[] = [];
    const field = layer.style.mode === 'field' ? layer.style.field : layer.style.mode;
    for (const m of msgs) {
      if (tf.lookupInto(this.#tr, w.fixedFrame, m.frameId, m.stamp) !== 'ok') {
        this.onStatus(`${topic}: ${tf.lastFailure().message}`);
        continue;
      }
      let cw = this.#words.get(m);
      if (!cw || cw.field !== field) {
        try {
          cw = { field, words: cloudWords(m, layer.style) };
        } catch (err) {
          this.onStatus(`${topic}: ${err instanceof Error ? err.message : String(err)}`);
          continue;
        }
        this.#words.set(m, cw);
      }
      // The layer keeps these per cloud, so each placement gets its own matrices.
      const fixedFromCloud = multiply(new Float64Array(16), transformToMat4(this.#fixedFromFrame, this.#tr), cw.words.frameFromPoints);
      placed.push({ words: cw.words, ecefFromCloud: multiply(new Float64Array(16), w.anchor.ecefFromMap, fixedFromCloud), fixedFromCloud });
    }
    layer.setClouds(placed);
  }

  /**
   * A depth image as a cloud: decoded to metres, joined to its calibration by frame_id, placed
   * by TF at its stamp and back-projected on the GPU, coloured by depth.
   */
  updateDepth(topic: string, msg: RawImage | CompressedImage | undefined, calibrations: readonly CameraCalibration[], tf: TfBuffer): void {
    const w = this.#world;
    const layer = this.cloudLayer(topic);
    if (!msg || !w) { layer.setClouds([]); return; }
    let cw = this.#words.get(msg)?.words;
    if (!cw) {
      const decoded = decodeDepthImage(msg);
      if (!decoded.ok) { this.onStatus(`${topic}: ${decoded.reason}`); return; }
      const joined = joinCamera(decoded.image, calibrations);
      if (!joined.ok) { this.onStatus(`${topic}: ${joined.reason}`); return; }
      cw = depthWords(decoded.image, joined.intrinsics);
      this.#words.set(msg, { field: 'depth', words: cw });
    }
    if (tf.lookupInto(this.#tr, w.fixedFrame, msg.frameId, msg.stamp) !== 'ok') {
      this.onStatus(`${topic}: ${tf.lastFailure().message}`);
      return;
    }
    const fixedFromCloud = transformToMat4(new Float64Array(16), this.#tr);
    layer.setClouds([{ words: cw, ecefFromCloud: multiply(new Float64Array(16), w.anchor.ecefFromMap, fixedFromCloud), fixedFromCloud }]);
  }

  /** ECEF position (f64, metres) of a frame's origin at t; undefined when it cannot be placed. */
  frameEcef(tf: TfBuffer, frame: string, t: TfLookupTime): [number, number, number] | undefined {
    const w = this.#world;
    if (!w || tf.lookupInto(this.#tr, w.fixedFrame, frame, t) !== 'ok') return undefined;
    return transformPoint([0, 0, 0], w.anchor.ecefFromMap, this.#tr.translation) as [number, number, number];
  }

  dispose(): void {
    this.renderer.removeLayer(this.frames);
    this.renderer.removeLayer(this.grid);
    for (const e of this.#clouds.values()) this.renderer.removeLayer(e.layer);
    this.#clouds.clear();
  }
}
