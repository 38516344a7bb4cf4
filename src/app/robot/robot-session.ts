// A recording opened in the viewer: the player ticked from the page's frame loop, its TF frames
// drawn on the globe through the world anchor, and a repaint only when a render key moves (a
// paused or idle view costs no frames). Also the public API the end-to-end tests check TF by.

import type { MapOrigin } from '../../core/tf/anchor';
import { resolveWorldAnchor, mapOriginFromMetadata, type WorldAnchorResult } from '../../core/player/world-anchor';
import { bodyFrameOf, viewBehindFrame } from '../../scenes/robot/robot-view-camera';
import type { Renderer } from '../../engine/renderer';
import { RobotSceneView } from '../../scenes/robot/robot-scene-view';
import { calibrationsAtPlayhead, calibrationTopicsOf, cloudsAtPlayhead, cloudTopicsOf, depthAtPlayhead, imageTopicsOf } from '../../scenes/robot/cloud-topics';
import { defaultSceneSettings, type RobotSceneSettings } from '../../scenes/robot/scene-settings';
import { openRecordingPlayer, type RecordingPlayer } from '../../sources/mcap/recording-player';
import type { McapInput } from '../../sources/mcap/open';

export interface RobotSessionOptions {
  userOrigin?: MapOrigin;
  fixedFrame?: string;
  autoplay?: boolean;
  settings?: RobotSceneSettings;
  /** Point the camera at the robot once it is placed (default true). */
  lookAtRobot?: boolean;
  loop?: boolean;
  /** Readable problems: a broken file, a topic that cannot be decoded, no anchor. */
  onStatus?: (message: string) => void;
  onProgress?: (text: string) => void;
}

/** Metadata record a recorder may write to say where its map frame is. */
export const MAP_ORIGIN_METADATA = 'worldframe.map_origin';

export class RobotSession {
  readonly view: RobotSceneView;
  #raf = 0;
  #last = 0;
  #disposed = false;
  #listeners = new Set<() => void>();

  private constructor(
    readonly renderer: Renderer,
    readonly data: RecordingPlayer,
    readonly world: WorldAnchorResult | undefined,
    settings: RobotSceneSettings,
    private readonly onStatus: (m: string) => void,
  ) {
    this.view = new RobotSceneView(renderer, settings, (m) => this.#status(m));
    this.view.world = world;
    this.player.keys.register('tf', (t) => this.player.tfFingerprint(t));
    for (const topic of cloudTopicsOf(data.topics)) {
      this.#cloudTopics.push(topic);
      this.player.keys.register(`cloud:${topic}`, this.player.fingerprint(topic));
    }
    this.#calibrationTopics = calibrationTopicsOf(data.topics);
    for (const topic of imageTopicsOf(data.topics)) {
      this.#imageTopics.push(topic);
      this.player.keys.register(`depth:${topic}`, this.player.fingerprint(topic));
    }
    this.#applyDecay(settings);
  }

  readonly #cloudTopics: string[] = [];
  readonly #imageTopics: string[] = [];
  #calibrationTopics: string[] = [];

  #applyDecay(settings: RobotSceneSettings): void {
    this.player.setDecay(BigInt(Math.round(Math.max(0, settings.decaySeconds) * 1e9)));
  }

  /** The panel changed the settings: the decay window, then a redraw with what is loaded. */
  settingsChanged(): void {
    this.#applyDecay(this.view.settings);
    this.#refresh();
    void this.player.settled().then(() => { this.#refresh(); this.view.redraw(); });
    this.view.redraw();
  }

  static async open(input: McapInput, renderer: Renderer, opts: RobotSessionOptions = {}): Promise<RobotSession> {
    const status = (m: string) => opts.onStatus?.(m);
    opts.onProgress?.('opening the recording…');
    const data = await openRecordingPlayer(input, {
      loop: opts.loop ?? true, onError: status,
      // Only a file without a usable index needs a full pass at open; it reports here.
      onProgress: (read, total) => opts.onProgress?.(`indexing… ${Math.round((read / Math.max(1, total)) * 100)}%`),
    });
    for (const p of data.recording.problems) status(`${data.recording.description}: ${p.message}`);
    for (const t of data.topics) if (t.skipReason) status(`${t.topic} skipped: ${t.skipReason}`);
    const range = data.recording.timeRange;
    await data.player.preload((until) => {
      if (range && range.endNs > range.startNs) {
        opts.onProgress?.(`reading TF and state… ${Math.round((Number(until - range.startNs) / Number(range.endNs - range.startNs)) * 100)}%`);
      }
    });
    const world = resolveWorldAnchor(data.player, {
      userOrigin: opts.userOrigin, fixedFrame: opts.fixedFrame,
      metadataOrigin: mapOriginFromMetadata(data.recording.metadata.get(MAP_ORIGIN_METADATA)),
    });
    if ('reason' in world) status(`${data.recording.description}: robot content cannot be placed: ${world.reason}`);
    const session = new RobotSession(renderer, data, 'reason' in world ? undefined : world, opts.settings ?? defaultSceneSettings(), status);
    opts.onProgress?.('');
    session.#refresh();
    if (opts.lookAtRobot ?? true) session.lookAtRobot();
    if (opts.autoplay ?? true) session.play();
    return session;
  }

  get player() { return this.data.player; }
  get fixedFrame(): string | undefined { return this.world?.fixedFrame; }

  play(): void { this.player.clock.play(); this.#loop(); this.#emit(); }
  pause(): void { this.player.clock.pause(); this.#emit(); }
  setSpeed(s: number): void { this.player.clock.speed = s; this.#emit(); }
  async seek(tNs: bigint): Promise<void> {
    this.player.seek(tNs);
    this.#refresh();
    this.#emit();
    await this.player.settled();
    this.#refresh();
  }

  /** The robot's body frame: base_link (or base_footprint), else the first child of the fixed frame. */
  get bodyFrame(): string | undefined {
    return this.fixedFrame ? bodyFrameOf(this.player.tf, this.fixedFrame) : undefined;
  }

  /** Points the camera at the robot from `range` metres, from behind it and above. */
  lookAtRobot(range = 40): boolean {
    const body = this.bodyFrame;
    const view = body && this.world ? viewBehindFrame(this.player.tf, this.world, body, this.player.timeNs, { range }) : undefined;
    if (view) this.renderer.setCamera({ globe: view });
    return view !== undefined;
  }

  /** Called on any change of time or play state (the timeline redraws from it). */
  onChange(fn: () => void): () => void { this.#listeners.add(fn); return () => this.#listeners.delete(fn); }

  /**
   * ECEF position (f64, metres) of a TF frame's origin at t (default: the playhead), through
   * the world anchor; undefined when the frame cannot be placed.
   */
  frameEcef(frame: string, tNs: bigint = this.player.timeNs): [number, number, number] | undefined {
    return this.view.frameEcef(this.player.tf, frame, tNs);
  }

  dispose(): void {
    this.#disposed = true;
    cancelAnimationFrame(this.#raf);
    this.view.dispose();
    this.#listeners.clear();
  }

  #loop(): void {
    if (this.#raf || this.#disposed) return;
    this.#last = performance.now();
    const step = (now: number) => {
      this.#raf = 0;
      if (this.#disposed) return;
      this.player.tick(now - this.#last);
      this.#last = now;
      this.#refresh();
      this.#emit();
      if (this.player.clock.playing) this.#raf = requestAnimationFrame(step);
    };
    this.#raf = requestAnimationFrame(step);
  }

  /** Rebuilds what changed at the playhead; the layer's setLines asks for the frame. */
  #refresh(): void {
    const u = this.player.keys.update(this.player.timeNs);
    if (!u.changed || !this.world) return;
    if (u.changedLayers.includes('tf')) this.view.updateFrames(this.player.tf, this.player.timeNs);
    for (const topic of this.#cloudTopics) {
      if (!u.changedLayers.includes(`cloud:${topic}`)) continue;
      this.view.updateClouds(topic, cloudsAtPlayhead(this.player, topic), this.player.tf);
    }
    for (const topic of this.#imageTopics) {
      if (!u.changedLayers.includes(`depth:${topic}`)) continue;
      const depth = depthAtPlayhead(this.player, topic);
      if (depth) this.view.updateDepth(topic, depth, calibrationsAtPlayhead(this.player, this.#calibrationTopics), this.player.tf);
    }
  }

  readonly #reported = new Set<string>();
  /** Per-message problems (a cloud TF cannot place) are reported once per text. */
  #status(m: string): void {
    if (this.#reported.has(m) || this.#reported.size > 50) return;
    this.#reported.add(m);
    this.onStatus(m);
  }

  #emit(): void { for (const fn of this.#listeners) fn(); }
}
