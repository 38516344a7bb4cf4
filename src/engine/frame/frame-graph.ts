import type { FrameInfo } from './frame-info';

// The fixed order of a frame. Layers hook into named passes; the engine owns the passes and
// the order, so no layer owns the frame.
//   prepare   CPU work before any encoding (matrices, uploads)
//   compute   compute passes (LUTs, simulations, GPU bounds); the hook gets the encoder
//   shadow    shadow-map passes; the hook gets the encoder
//   scene     draws into the one HDR scene pass (MSAA colour + mask + reversed-Z depth)
//   screen    screen-space passes over the resolved scene (SSAO, EDL); gets the encoder
//   composite full-screen composites over the resolved scene (aerial perspective, clouds)
//   overlay   draws into the present pass after the tonemap (labels, HUD), in display space
//   probe     depth-only draws of the ground into the camera's height probe (its own camera)
export const PASS_NAMES = ['prepare', 'compute', 'shadow', 'scene', 'screen', 'composite', 'overlay', 'probe'] as const;
export type PassName = (typeof PASS_NAMES)[number];

export interface PassHookArgs {
  prepare: [frame: FrameInfo];
  compute: [encoder: GPUCommandEncoder, frame: FrameInfo];
  shadow: [encoder: GPUCommandEncoder, frame: FrameInfo];
  scene: [pass: GPURenderPassEncoder, frame: FrameInfo];
  screen: [encoder: GPUCommandEncoder, frame: FrameInfo];
  composite: [encoder: GPUCommandEncoder, frame: FrameInfo];
  overlay: [pass: GPURenderPassEncoder, frame: FrameInfo];
  probe: [pass: GPURenderPassEncoder, frame: FrameInfo];
}

export type PassHook<P extends PassName> = (...args: PassHookArgs[P]) => void;

interface Entry {
  order: number;
  seq: number;
  owner: string;
  fn: (...args: unknown[]) => void;
}

export class FrameGraph {
  #hooks = new Map<PassName, Entry[]>();
  #seq = 0;

  /** Adds a hook; lower `order` runs first, ties keep insertion order. Returns its removal. */
  hook<P extends PassName>(pass: P, owner: string, fn: PassHook<P>, order = 0): () => void {
    const entry: Entry = { order, seq: this.#seq++, owner, fn: fn as unknown as Entry['fn'] };
    // Lists are replaced, never mutated, so a hook that adds or removes hooks while its pass
    // runs cannot shift the ones still to run (and run() stays allocation-free).
    const list = [...(this.#hooks.get(pass) ?? []), entry];
    list.sort((a, b) => a.order - b.order || a.seq - b.seq);
    this.#hooks.set(pass, list);
    return () => {
      const l = this.#hooks.get(pass);
      if (l?.includes(entry)) this.#hooks.set(pass, l.filter((e) => e !== entry));
    };
  }

  has(pass: PassName): boolean {
    return (this.#hooks.get(pass)?.length ?? 0) > 0;
  }

  /** Runs a pass's hooks; a hook that throws is reported with its owner and skipped. */
  run<P extends PassName>(pass: P, onError: (owner: string, err: unknown) => void, ...args: PassHookArgs[P]): void {
    for (const e of this.#hooks.get(pass) ?? []) {
      try {
        e.fn(...args);
      } catch (err) {
        onError(e.owner, err);
      }
    }
  }

  owners(pass: PassName): string[] {
    return (this.#hooks.get(pass) ?? []).map((e) => e.owner);
  }

  removeOwner(owner: string): void {
    for (const [pass, list] of this.#hooks) this.#hooks.set(pass, list.filter((e) => e.owner !== owner));
  }

  clear(): void {
    this.#hooks.clear();
  }
}
