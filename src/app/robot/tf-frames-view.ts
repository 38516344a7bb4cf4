// TF frames on the globe for any session (recording or live): a line layer in the fixed
// frame, placed by the world anchor, and the ECEF query the tests and labels use.

import type { WorldAnchorResult } from '../../core/player/world-anchor';
import type { TfBuffer, TfLookupTime } from '../../core/tf/buffer';
import { createTransform } from '../../core/tf/transform';
import type { Renderer } from '../../engine/renderer';
import { LineLayer } from '../../layers/grid/line-layer';
import { tfFrameLines } from '../../layers/tf/tf-frame-lines';

const IDENTITY = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

export class TfFramesView {
  readonly layer = new LineLayer('tf-frames', { positions: new Float32Array(0), colors: new Float32Array(0) }, IDENTITY);
  #world: WorldAnchorResult | undefined;
  readonly #tr = createTransform();

  constructor(private readonly renderer: Renderer) { renderer.addLayer(this.layer); }

  get world(): WorldAnchorResult | undefined { return this.#world; }
  set world(w: WorldAnchorResult | undefined) {
    this.#world = w;
    if (!w) this.layer.setLines({ positions: new Float32Array(0), colors: new Float32Array(0) });
  }

  /** Redraws the frames as TF has them at t. */
  update(tf: TfBuffer, t: TfLookupTime): void {
    const w = this.#world;
    if (w) this.layer.setLines(tfFrameLines(tf, w.fixedFrame, t).lines, w.anchor.ecefFromMap);
  }

  /** ECEF position (f64, metres) of a frame's origin at t; undefined when it cannot be placed. */
  frameEcef(tf: TfBuffer, frame: string, t: TfLookupTime): [number, number, number] | undefined {
    const w = this.#world;
    if (!w || tf.lookupInto(this.#tr, w.fixedFrame, frame, t) !== 'ok') return undefined;
    const m = w.anchor.ecefFromMap, p = this.#tr.translation;
    return [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]) as [number, number, number];
  }

  dispose(): void { this.renderer.removeLayer(this.layer); }
}
