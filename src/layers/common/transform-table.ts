import * as d from 'typegpu/data';

// One storage array of clip-from-local matrices, one per draw, refilled each frame from a
// reused scratch array: the f64 fold happens on the CPU, the GPU reads small f32 numbers,
// and a draw picks its matrix through firstInstance (so N draws share one bind group).

export const TransformArray = (n: number) => d.arrayOf(d.mat4x4f, n);

export class TransformTable {
  readonly scratch: Float32Array;
  constructor(readonly capacity: number) {
    this.scratch = new Float32Array(Math.max(capacity, 1) * 16);
  }

  /** Uploads the first `count` matrices of the scratch array. */
  upload(device: GPUDevice, buffer: GPUBuffer, count: number): void {
    if (count > 0) device.queue.writeBuffer(buffer, 0, this.scratch.buffer, this.scratch.byteOffset, count * 64);
  }
}
