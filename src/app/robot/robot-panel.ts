// Where recordings come in: a file picker, a URL field, and dropping a file on the page. One
// recording is open at a time; opening another closes the first. Progress and problems are
// shown in the panel itself, so a broken file names itself and the globe keeps rendering.

import type { Renderer } from '../../engine/renderer';
import type { MapOrigin } from '../../core/tf/anchor';
import type { McapInput } from '../../sources/mcap/open';
import { LiveSession } from './live-session';
import { isPointCloudFileName, openFileCloud } from '../../scenes/robot/file-cloud';
import { ecefToGeodetic } from '../../core/wgs84';
import { RobotSession } from './robot-session';
import { defaultSceneSettings, type RobotSceneSettings } from '../../scenes/robot/scene-settings';
import { TimelineView } from './timeline-view';
import { renderTopicList } from './topic-list-view';

export interface RobotPanelOptions {
  userOrigin?: MapOrigin;
  fixedFrame?: string;
  /** Point the camera at the robot when a recording opens (default true). */
  lookAtRobot?: boolean;
  /** Extra UI (e.g. the live connection form) appended under the open controls. */
  onSession?: (session: RobotSession | undefined) => void;
}

export class RobotPanel {
  readonly root = document.createElement('section');
  readonly progress = document.createElement('div');
  readonly problems = document.createElement('ul');
  readonly controls = document.createElement('form');
  readonly liveForm = document.createElement('form');
  readonly liveInfo = document.createElement('div');
  /** Shared by every session this panel opens, edited by the control panel. */
  readonly settings: RobotSceneSettings = defaultSceneSettings();
  #session: RobotSession | undefined;
  #live: LiveSession | undefined;
  #views: HTMLElement[] = [];
  #opening = 0;

  constructor(private readonly renderer: Renderer, parent: HTMLElement, private readonly opts: RobotPanelOptions = {}) {
    this.root.id = 'robot';
    this.root.setAttribute('aria-label', 'Recording');
    this.progress.id = 'robot-progress';
    this.problems.id = 'robot-problems';
    this.controls.id = 'open-recording';
    this.controls.innerHTML = `
      <label class="file">Open file…<input type="file" id="recording-file" accept=".mcap,.pcd,.ply,.las,.laz" hidden></label>
      <input type="url" id="recording-url" placeholder="https://…/recording.mcap" aria-label="Recording URL">
      <button type="submit">Open URL</button>`;
    this.liveForm.id = 'connect-live';
    this.liveForm.innerHTML = `
      <input type="url" id="live-url" placeholder="ws://127.0.0.1:8765" aria-label="Foxglove WebSocket URL">
      <button type="submit">Connect</button>`;
    this.liveInfo.id = 'live-info';
    this.root.append(this.controls, this.liveForm, this.liveInfo, this.progress, this.problems);
    this.liveForm.addEventListener('submit', (e) => {
      e.preventDefault();
      const url = this.liveForm.querySelector<HTMLInputElement>('#live-url')!.value.trim();
      if (url) this.connect(url);
    });
    parent.append(this.root);

    const file = this.controls.querySelector<HTMLInputElement>('#recording-file')!;
    file.addEventListener('change', () => { if (file.files?.[0]) void this.open(file.files[0]); });
    this.controls.addEventListener('submit', (e) => {
      e.preventDefault();
      const url = this.controls.querySelector<HTMLInputElement>('#recording-url')!.value.trim();
      if (url) void this.open(url);
    });
    window.addEventListener('dragover', (e) => { e.preventDefault(); });
    window.addEventListener('drop', (e) => {
      e.preventDefault();
      const f = e.dataTransfer?.files?.[0];
      if (f) void this.open(f);
    });
  }

  get session(): RobotSession | undefined { return this.#session; }
  get live(): LiveSession | undefined { return this.#live; }

  /** Connects to a Foxglove WebSocket server (closing any open recording). */
  connect(url: string): LiveSession | undefined {
    this.close();
    this.problems.replaceChildren();
    try {
      this.#live = new LiveSession(url, this.renderer, {
        userOrigin: this.opts.userOrigin, fixedFrame: this.opts.fixedFrame, settings: this.settings,
        onStatus: (m) => this.problem(m),
        onInfo: (t) => { this.liveInfo.textContent = t; },
      });
    } catch (err) {
      this.problem(`${url.replace(/[?#].*$/, '')}: ${err instanceof Error ? err.message : String(err)}`);
    }
    return this.#live;
  }

  /** Applies changed settings to whatever is open. */
  settingsChanged(): void {
    this.#session?.settingsChanged();
    this.#live?.view.redraw();
  }

  problem(message: string): void {
    const li = document.createElement('li');
    li.textContent = message;
    this.problems.append(li);
    while (this.problems.children.length > 8) this.problems.firstElementChild!.remove();
  }

  /** Adds a point-cloud file (PCD, PLY, LAS/LAZ) as a layer, beside whatever else is open. */
  async openPointCloud(input: File | string): Promise<void> {
    const name = input instanceof File ? input.name : input;
    try {
      // Without a CRS or an origin, the cloud goes where the camera looks.
      const cam = this.renderer.cameraMatrices;
      const g = ecefToGeodetic(cam.eye[0], cam.eye[1], cam.eye[2]);
      const look = this.renderer.camera;
      const fallback = 'globe' in look ? { lat: look.globe.lat, lng: look.globe.lng, altitude: look.globe.altitude } : { lat: g.lat, lng: g.lon, altitude: 0 };
      const { layer, file } = await openFileCloud(input, { name, origin: this.opts.userOrigin, fallbackOrigin: fallback });
      this.renderer.addLayer(layer);
      for (const w of file.warnings) this.problem(`${file.name}: ${w}`);
      this.progress.textContent = `${file.name}: ${file.cloud.width * file.cloud.height} points (${file.format})`;
    } catch (err) {
      this.problem(err instanceof Error ? err.message : String(err));
    }
  }

  async open(input: McapInput): Promise<RobotSession | undefined> {
    const fileName = input instanceof File ? input.name : typeof input === 'string' ? input : '';
    if ((input instanceof File || typeof input === 'string') && isPointCloudFileName(fileName)) {
      await this.openPointCloud(input);
      return undefined;
    }
    const ticket = ++this.#opening;
    this.close();
    this.problems.replaceChildren();
    const name = input instanceof File ? input.name : String(input);
    try {
      const session = await RobotSession.open(input, this.renderer, {
        userOrigin: this.opts.userOrigin, fixedFrame: this.opts.fixedFrame, lookAtRobot: this.opts.lookAtRobot, settings: this.settings,
        onStatus: (m) => this.problem(m),
        onProgress: (t) => { this.progress.textContent = t; },
      });
      if (ticket !== this.#opening) { session.dispose(); return undefined; }
      this.#session = session;
      this.#views.push(new TimelineView(session, this.root).root, renderTopicList(session.data.topics, this.root));
      this.opts.onSession?.(session);
      return session;
    } catch (err) {
      this.progress.textContent = '';
      this.problem(`${name}: ${err instanceof Error ? err.message : String(err)}`);
      return undefined;
    }
  }

  close(): void {
    this.#session?.dispose();
    this.#session = undefined;
    this.#live?.close();
    this.#live = undefined;
    this.liveInfo.textContent = '';
    for (const v of this.#views) v.remove();
    this.#views = [];
    this.opts.onSession?.(undefined);
  }
}
