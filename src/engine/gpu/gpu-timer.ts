import type { ResourceRegistry } from './resources';

// GPU frame time from timestamp queries: written at the start of the frame's first pass and
// the end of its last, resolved into a small ring of mappable buffers, read asynchronously.

export class GpuTimer {
  readonly #querySet: GPUQuerySet;
  readonly #resolve: GPUBuffer;
  #free: GPUBuffer[] = [];
  #lastMs: number | null = null;

  constructor(private readonly device: GPUDevice, private readonly reg: ResourceRegistry) {
    this.#querySet = reg.querySet(device, { type: 'timestamp', count: 2, label: 'frame-timer' });
    this.#resolve = reg.buffer(device, { size: 16, usage: GPUBufferUsage.QUERY_RESOLVE | GPUBufferUsage.COPY_SRC, label: 'frame-timer-resolve' });
  }

  get lastMs(): number | null {
    return this.#lastMs;
  }

  beginWrites(): GPUComputePassTimestampWrites {
    return { querySet: this.#querySet, beginningOfPassWriteIndex: 0 };
  }

  endWrites(): GPURenderPassTimestampWrites {
    return { querySet: this.#querySet, endOfPassWriteIndex: 1 };
  }

  /** Records the resolve; returns a function to call after submit that reads the result. */
  resolve(encoder: GPUCommandEncoder): () => Promise<number | null> {
    const read =
      this.#free.pop() ??
      this.reg.buffer(this.device, { size: 16, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ, label: 'frame-timer-read' });
    encoder.resolveQuerySet(this.#querySet, 0, 2, this.#resolve, 0);
    encoder.copyBufferToBuffer(this.#resolve, 0, read, 0, 16);
    return async () => {
      try {
        await read.mapAsync(GPUMapMode.READ);
      } catch {
        return null; // device lost or destroyed mid-read
      }
      const t = new BigInt64Array(read.getMappedRange());
      const ns = Number(t[1] - t[0]);
      read.unmap();
      this.#free.push(read);
      // Some implementations quantise or reorder timestamps; a negative span means "unknown".
      this.#lastMs = ns >= 0 ? ns / 1e6 : null;
      return this.#lastMs;
    };
  }
}
