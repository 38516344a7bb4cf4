import type { ResourceRegistry } from './resources';

// The readback belt: copies a texture into a mappable buffer and returns tight RGBA8 rows.
// Buffers are reused per size, so repeated reads (render tests, benchmarks) allocate nothing new.

export interface Pixels {
  width: number;
  height: number;
  /** RGBA8, rows top to bottom, no padding. */
  data: Uint8Array;
}

export class ReadbackBelt {
  #free: GPUBuffer[] = [];
  constructor(private readonly device: GPUDevice, private readonly reg: ResourceRegistry) {}

  #take(size: number): GPUBuffer {
    const i = this.#free.findIndex((b) => b.size === size);
    if (i >= 0) return this.#free.splice(i, 1)[0];
    return this.reg.buffer(this.device, { label: 'readback', size, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
  }

  /** Reads an rgba8unorm or bgra8unorm texture (level 0) as RGBA8. */
  async readRgba8(texture: GPUTexture): Promise<Pixels> {
    const { width, height, format } = texture;
    if (format !== 'rgba8unorm' && format !== 'bgra8unorm') throw new Error(`readRgba8: unsupported format ${format}`);
    const bytesPerRow = Math.ceil((width * 4) / 256) * 256;
    const buffer = this.#take(bytesPerRow * height);
    const enc = this.device.createCommandEncoder({ label: 'readback' });
    enc.copyTextureToBuffer({ texture }, { buffer, bytesPerRow }, { width, height });
    this.device.queue.submit([enc.finish()]);
    await buffer.mapAsync(GPUMapMode.READ);
    const src = new Uint8Array(buffer.getMappedRange());
    const data = new Uint8Array(width * height * 4);
    for (let y = 0; y < height; y++) data.set(src.subarray(y * bytesPerRow, y * bytesPerRow + width * 4), y * width * 4);
    buffer.unmap();
    this.#free.push(buffer);
    if (format === 'bgra8unorm') {
      for (let i = 0; i < data.length; i += 4) {
        const b = data[i];
        data[i] = data[i + 2];
        data[i + 2] = b;
      }
    }
    return { width, height, data };
  }
}
