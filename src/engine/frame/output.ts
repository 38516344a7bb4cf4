import type { ResourceRegistry } from '../gpu/resources';

// Where the present pass writes: a canvas's swap chain, or an offscreen texture for headless
// use (render tests, the CLI, benchmarks in Deno). Only the canvas output touches the DOM.

export interface Output {
  readonly format: GPUTextureFormat;
  readonly width: number;
  readonly height: number;
  /** The texture to present into this frame. */
  current(): GPUTexture;
  /** The last presented texture, for readback. */
  last(): GPUTexture | undefined;
  /** Binds to a (new) device; called at start and after a device loss. */
  attach(device: GPUDevice, reg: ResourceRegistry): void;
  setSize(width: number, height: number): void;
}

export class TextureOutput implements Output {
  readonly format: GPUTextureFormat = 'rgba8unorm';
  #texture: GPUTexture | undefined;
  #device: GPUDevice | undefined;
  #reg: ResourceRegistry | undefined;
  constructor(public width: number, public height: number) {}

  attach(device: GPUDevice, reg: ResourceRegistry): void {
    this.#device = device;
    this.#reg = reg;
    this.#texture = undefined;
  }

  setSize(width: number, height: number): void {
    if (width === this.width && height === this.height) return;
    this.width = width;
    this.height = height;
    this.#reg?.release(this.#texture);
    this.#texture = undefined;
  }

  current(): GPUTexture {
    if (!this.#texture) {
      if (!this.#device || !this.#reg) throw new Error('output not attached to a device');
      this.#texture = this.#reg.texture(this.#device, {
        label: 'output',
        size: { width: this.width, height: this.height },
        format: this.format,
        usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC | GPUTextureUsage.TEXTURE_BINDING,
      });
    }
    return this.#texture;
  }

  last(): GPUTexture | undefined {
    return this.#texture;
  }
}

export class CanvasOutput implements Output {
  readonly format: GPUTextureFormat;
  #context: GPUCanvasContext;
  #last: GPUTexture | undefined;

  constructor(readonly canvas: HTMLCanvasElement | OffscreenCanvas) {
    const ctx = canvas.getContext('webgpu');
    if (!ctx) throw new Error('the canvas has no WebGPU context (was it already given a 2D or WebGL context?)');
    this.#context = ctx as GPUCanvasContext;
    this.format = navigator.gpu.getPreferredCanvasFormat();
  }

  get width(): number {
    return this.canvas.width;
  }
  get height(): number {
    return this.canvas.height;
  }

  attach(device: GPUDevice): void {
    this.#context.configure({
      device,
      format: this.format,
      alphaMode: 'opaque',
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
    });
    this.#last = undefined;
  }

  setSize(width: number, height: number): void {
    if (this.canvas.width !== width) this.canvas.width = width;
    if (this.canvas.height !== height) this.canvas.height = height;
  }

  current(): GPUTexture {
    this.#last = this.#context.getCurrentTexture();
    return this.#last;
  }

  last(): GPUTexture | undefined {
    return this.#last;
  }

  unconfigure(): void {
    this.#context.unconfigure();
  }
}
