// A reusable list of indexed draws that share one pipeline state (pipeline, bind group, vertex
// and index buffers). TypeGPU records the first draw, which sets that state on the pass; the
// rest are bare drawIndexed calls on the same pass, each picking its per-draw data through
// firstInstance. No allocation per frame.

export interface BoundIndexedPipeline {
  drawIndexed(indexCount: number, instanceCount?: number, firstIndex?: number, baseVertex?: number, firstInstance?: number): void;
}

/** 'raw' (default) or 'typegpu': every draw through TypeGPU, kept to measure the difference. */
export type DrawPath = 'raw' | 'typegpu';

export class DrawList {
  #draws: Uint32Array;
  #count = 0;

  constructor(capacity: number) {
    this.#draws = new Uint32Array(Math.max(capacity, 1) * 4);
  }

  get length(): number {
    return this.#count;
  }

  clear(): void {
    this.#count = 0;
  }

  push(indexCount: number, firstIndex: number, baseVertex: number, firstInstance: number): void {
    if (this.#count * 4 >= this.#draws.length) {
      const grown = new Uint32Array(this.#draws.length * 2);
      grown.set(this.#draws);
      this.#draws = grown;
    }
    const o = this.#count++ * 4;
    this.#draws[o] = indexCount;
    this.#draws[o + 1] = firstIndex;
    this.#draws[o + 2] = baseVertex;
    this.#draws[o + 3] = firstInstance;
  }

  record(bound: BoundIndexedPipeline, pass: GPURenderPassEncoder, path: DrawPath = 'raw'): void {
    const d = this.#draws;
    for (let k = 0; k < this.#count; k++) {
      const o = k * 4;
      if (k === 0 || path === 'typegpu') bound.drawIndexed(d[o], 1, d[o + 1], d[o + 2], d[o + 3]);
      else pass.drawIndexed(d[o], 1, d[o + 1], d[o + 2], d[o + 3]);
    }
  }
}
