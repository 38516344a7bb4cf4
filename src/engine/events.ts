// A small typed event emitter; handlers that throw are reported, never break the emitter.

export type Handler<T> = (payload: T) => void;

export class Emitter<Events extends Record<string, unknown>> {
  #handlers = new Map<keyof Events, Set<Handler<never>>>();

  on<K extends keyof Events>(type: K, fn: Handler<Events[K]>): () => void {
    let set = this.#handlers.get(type);
    if (!set) this.#handlers.set(type, (set = new Set()));
    set.add(fn as Handler<never>);
    return () => this.off(type, fn);
  }

  off<K extends keyof Events>(type: K, fn: Handler<Events[K]>): void {
    this.#handlers.get(type)?.delete(fn as Handler<never>);
  }

  emit<K extends keyof Events>(type: K, payload: Events[K]): void {
    for (const fn of [...(this.#handlers.get(type) ?? [])]) {
      try {
        (fn as Handler<Events[K]>)(payload);
      } catch (err) {
        console.error(`worldframe: a '${String(type)}' handler threw`, err);
      }
    }
  }

  clear(): void {
    this.#handlers.clear();
  }
}
