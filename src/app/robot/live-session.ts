// A live Foxglove WebSocket connection in the viewer: messages drained once per animation frame
// into the live state, TF frames redrawn when something arrived, buffers reset when the
// server's time goes back. A frame is requested only when data came in.

import { LiveState } from '../../core/player/live-state';
import { resolveWorldAnchor } from '../../core/player/world-anchor';
import type { MapOrigin } from '../../core/tf/anchor';
import type { Renderer } from '../../engine/renderer';
import { LiveClient } from '../../sources/live/index';
import { RobotSceneView } from '../../scenes/robot/robot-scene-view';
import { defaultSceneSettings, type RobotSceneSettings } from '../../scenes/robot/scene-settings';

export interface LiveSessionOptions {
  userOrigin?: MapOrigin;
  fixedFrame?: string;
  settings?: RobotSceneSettings;
  onStatus?: (message: string) => void;
  /** Connection state and counters, for the panel (called at most a few times a second). */
  onInfo?: (text: string) => void;
}

export class LiveSession {
  readonly client: LiveClient;
  readonly live = new LiveState();
  readonly view: RobotSceneView;
  #raf = 0;
  #drawn = '';
  #lastAnchorTry = 0;
  #lastInfo = 0;
  #off: Array<() => void> = [];

  constructor(url: string, renderer: Renderer, private readonly opts: LiveSessionOptions = {}) {
    this.view = new RobotSceneView(renderer, opts.settings ?? defaultSceneSettings());
    this.client = new LiveClient(url);
    this.#off.push(
      this.client.on('data', () => this.#schedule()),
      this.client.on('reset', (r) => {
        this.live.reset();
        this.view.world = undefined; // re-anchored from the new timeline's data
        opts.onStatus?.(`${this.client.displayUrl}: time went back (${r.reason}); buffers reset`);
        this.#schedule();
      }),
      this.client.on('state', () => this.#info(true)),
      this.client.on('status', (s) => { if (s.level !== 'info') opts.onStatus?.(`${this.client.displayUrl}: ${s.message}`); }),
    );
  }

  get timeNs(): bigint | undefined { return this.live.timeNs; }

  /**
   * Live TF is drawn at 'latest' (each edge at its newest sample): header stamps come from the
   * robot's clock, which need not share an epoch with the server's log times.
   */
  frameEcef(frame: string, tNs: bigint | 'latest' = 'latest'): [number, number, number] | undefined {
    return this.view.frameEcef(this.live.tf, frame, tNs);
  }

  close(): void {
    cancelAnimationFrame(this.#raf);
    for (const off of this.#off) off();
    this.client.close();
    this.view.dispose();
  }

  #schedule(): void {
    if (!this.#raf) this.#raf = requestAnimationFrame(() => { this.#raf = 0; this.#step(); });
  }

  #step(): void {
    this.live.ingest(this.client.drain());
    const t = this.live.timeNs;
    if (!this.view.world && performance.now() - this.#lastAnchorTry > 1000) {
      this.#lastAnchorTry = performance.now();
      const w = resolveWorldAnchor(this.live, { userOrigin: this.opts.userOrigin, fixedFrame: this.opts.fixedFrame });
      if (!('reason' in w)) this.view.world = w;
    }
    const fp = `${this.live.fingerprint()}:${this.view.world ? 1 : 0}`;
    if (t !== undefined && fp !== this.#drawn) {
      this.#drawn = fp;
      this.view.updateFrames(this.live.tf, 'latest');
    }
    this.#info(false);
  }

  #info(force: boolean): void {
    const now = performance.now();
    if (!force && now - this.#lastInfo < 500) return;
    this.#lastInfo = now;
    const s = this.client.stats();
    this.opts.onInfo?.(`${s.state} · ${s.received} received · ${s.dropped} dropped · ${s.resets} resets${this.view.world ? '' : ' · not anchored yet'}`);
  }
}
