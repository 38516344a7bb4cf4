import { flyTo, suggestedFlightMs, type OrbitState } from '../core/globe-camera/index';

// One camera flight at a time: steps a flyTo() path on animation frames and lands exactly on
// the target. Starting another flight, or any direct camera change, interrupts it.

export class CameraFlight {
  #current: { token: object; resolve: (landed: boolean) => void } | undefined;

  constructor(private readonly schedule: (fn: () => void) => void) {}

  start(from: OrbitState, to: OrbitState, apply: (s: OrbitState) => void, durationMs?: number): Promise<boolean> {
    this.cancel();
    const path = flyTo(from, to);
    const duration = Math.max(durationMs ?? suggestedFlightMs(from, to), 1);
    const token = {};
    return new Promise<boolean>((resolve) => {
      const start = performance.now();
      this.#current = { token, resolve };
      const step = () => {
        if (this.#current?.token !== token) return;
        const t = Math.min((performance.now() - start) / duration, 1);
        apply(path(t));
        if (t < 1) this.schedule(step);
        else {
          this.#current = undefined;
          resolve(true);
        }
      };
      step();
    });
  }

  /** Stops a flight in progress (its promise resolves false). */
  cancel(): void {
    this.#current?.resolve(false);
    this.#current = undefined;
  }
}
