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

const IDENTITY = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const EMPTY: LineSet = { positions: new Float32Array(0), colors: new Float32Array(0) };

export class RobotSceneView {
  readonly frames = new LineLayer('tf-frames', EMPTY, IDENTITY);
  readonly grid = new LineLayer('fixed-grid', EMPTY, IDENTITY);
  #world: WorldAnchorResult | undefined;
  #gridKey = '';
  #last: { tf: TfBuffer; t: TfLookupTime } | undefined;
  readonly #tr = createTransform();

  constructor(readonly renderer: Renderer, readonly settings: RobotSceneSettings) {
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
  }

  /** ECEF position (f64, metres) of a frame's origin at t; undefined when it cannot be placed. */
  frameEcef(tf: TfBuffer, frame: string, t: TfLookupTime): [number, number, number] | undefined {
    const w = this.#world;
    if (!w || tf.lookupInto(this.#tr, w.fixedFrame, frame, t) !== 'ok') return undefined;
    const m = w.anchor.ecefFromMap, p = this.#tr.translation;
    return [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]) as [number, number, number];
  }

  dispose(): void {
    this.renderer.removeLayer(this.frames);
    this.renderer.removeLayer(this.grid);
  }
}
