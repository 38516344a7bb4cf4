// Every GPU object and DOM listener an engine instance makes is registered here, so that
// dispose() can release all of them and tests can check that nothing is left behind.

export type ResourceKind = 'buffer' | 'texture' | 'querySet' | 'listener';

interface Destroyable {
  destroy(): void;
}

const live: Record<ResourceKind, number> = { buffer: 0, texture: 0, querySet: 0, listener: 0 };

/** Engine-wide count of live resources (all instances together), for leak checks. */
export function liveResourceCounts(): Readonly<Record<ResourceKind, number>> {
  return { ...live };
}

export class ResourceRegistry {
  #items = new Map<Destroyable, ResourceKind>();

  /** Registers a GPU object (or anything with destroy()) and returns it. */
  track<T extends Destroyable>(item: T, kind: ResourceKind): T {
    if (!this.#items.has(item)) {
      this.#items.set(item, kind);
      live[kind]++;
    }
    return item;
  }

  /** Destroys one tracked item now (e.g. a render target replaced on resize). */
  release(item: Destroyable | undefined): void {
    if (!item) return;
    const kind = this.#items.get(item);
    if (kind === undefined) return;
    this.#items.delete(item);
    live[kind]--;
    item.destroy();
  }

  buffer(device: GPUDevice, desc: GPUBufferDescriptor): GPUBuffer {
    return this.track(device.createBuffer(desc), 'buffer');
  }

  texture(device: GPUDevice, desc: GPUTextureDescriptor): GPUTexture {
    return this.track(device.createTexture(desc), 'texture');
  }

  querySet(device: GPUDevice, desc: GPUQuerySetDescriptor): GPUQuerySet {
    return this.track(device.createQuerySet(desc), 'querySet');
  }

  /** Adds a DOM-style listener whose removal is owned by this registry. */
  listen<E extends Event>(
    target: { addEventListener(t: string, f: (e: E) => void, o?: AddEventListenerOptions): void; removeEventListener(t: string, f: (e: E) => void): void },
    type: string,
    fn: (e: E) => void,
    options?: AddEventListenerOptions,
  ): void {
    target.addEventListener(type, fn, options);
    this.track({ destroy: () => target.removeEventListener(type, fn) }, 'listener');
  }

  /** Releases everything of the given kinds (all by default). */
  releaseAll(kinds?: ResourceKind[]): void {
    for (const [item, kind] of [...this.#items]) {
      if (kinds && !kinds.includes(kind)) continue;
      this.release(item);
    }
  }

  count(kind: ResourceKind): number {
    let n = 0;
    for (const k of this.#items.values()) if (k === kind) n++;
    return n;
  }
}
