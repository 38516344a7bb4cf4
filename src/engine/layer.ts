import type { TgpuRoot } from 'typegpu';
import type { PassHook, PassName } from './frame/frame-graph';
import type { MipmapGenerator } from './gpu/mipmaps';
import type { ResourceRegistry } from './gpu/resources';

/** What a layer gets when it is attached to a renderer (again after every device loss). */
export interface LayerContext {
  readonly root: TgpuRoot;
  readonly device: GPUDevice;
  /** Owns this layer's GPU objects for this device: released on detach and on device loss. */
  readonly resources: ResourceRegistry;
  readonly outputFormat: GPUTextureFormat;
  /** Fills a texture's mip chain on the GPU (shared by all layers of this renderer). */
  readonly mipmaps: MipmapGenerator;
  /** Adds a hook to a named pass; removed automatically when the layer detaches. */
  hook<P extends PassName>(pass: P, fn: PassHook<P>, order?: number): void;
  /** Asks for a new frame (coalesced; an idle view draws nothing). */
  requestRender(): void;
  /** A visible, named status for bad input; the rest keeps rendering. */
  reportError(message: string): void;
}

/**
 * Something that draws. It keeps its CPU data itself and builds its GPU state in attach(),
 * which runs again with a fresh context after a device loss, so a layer never has to know
 * whether its device is new.
 */
export interface Layer {
  readonly id: string;
  attach(ctx: LayerContext): void;
  /** Optional extra clean-up; GPU objects in ctx.resources and hooks are released for it. */
  detach?(): void;
  /** Credits the screen must show for what this layer draws now (data attributions). */
  credits?(): string[];
  /** True while the layer still has work in flight (data loading, uploads) that will change the picture. */
  busy?(): boolean;
}
