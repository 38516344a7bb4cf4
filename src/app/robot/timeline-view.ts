// The timeline under the view: play/pause, speed, a scrubber over the recording's range, the
// time, and a strip of message density (every preloaded topic), so busy and quiet stretches
// show before you scrub into them.

import { densityBins } from '../../core/player/density';
import { MAX_SPEED, MIN_SPEED } from '../../core/player/clock';
import type { RobotSession } from './robot-session';

const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4, 8, 16].filter((s) => s >= MIN_SPEED && s <= MAX_SPEED);
const STEPS = 10_000;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, text = ''): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

export function formatSeconds(ns: bigint): string {
  const s = Number(ns) / 1e9;
  const m = Math.floor(s / 60);
  return m > 0 ? `${m}:${(s - m * 60).toFixed(1).padStart(4, '0')}` : `${s.toFixed(2)} s`;
}

export class TimelineView {
  readonly root = el('div', { id: 'timeline', role: 'group', 'aria-label': 'Playback' });
  readonly playButton = el('button', { id: 'play', type: 'button', 'aria-label': 'Play' }, '▶');
  readonly speed = el('select', { id: 'speed', 'aria-label': 'Speed' });
  readonly scrubber = el('input', { id: 'scrubber', type: 'range', min: '0', max: String(STEPS), step: '1', value: '0', 'aria-label': 'Playback position' });
  readonly time = el('span', { id: 'time' });
  readonly density = el('canvas', { id: 'density', height: '14', 'aria-hidden': 'true' });
  #scrubbing = false;

  constructor(private readonly session: RobotSession, parent: HTMLElement) {
    for (const s of SPEEDS) this.speed.append(el('option', { value: String(s), ...(s === 1 ? { selected: '' } : {}) }, `${s}×`));
    const track = el('div', { class: 'track' });
    track.append(this.density, this.scrubber);
    this.root.append(this.playButton, this.speed, track, this.time);
    parent.append(this.root);

    this.playButton.addEventListener('click', () => (this.player.clock.playing ? session.pause() : session.play()));
    this.speed.addEventListener('change', () => session.setSpeed(Number(this.speed.value)));
    this.scrubber.addEventListener('input', () => {
      this.#scrubbing = true;
      void session.seek(this.timeAt(Number(this.scrubber.value))).finally(() => { this.#scrubbing = false; });
    });
    session.onChange(() => this.update());
    new ResizeObserver(() => this.drawDensity()).observe(this.density);
    this.update();
  }

  private get player() { return this.session.player; }

  private timeAt(step: number): bigint {
    const { startNs, endNs } = this.player.clock;
    return startNs + ((endNs - startNs) * BigInt(Math.round(step))) / BigInt(STEPS);
  }

  update(): void {
    const c = this.player.clock;
    this.playButton.textContent = c.playing ? '❚❚' : '▶';
    this.playButton.setAttribute('aria-label', c.playing ? 'Pause' : 'Play');
    const span = c.endNs - c.startNs;
    if (!this.#scrubbing && span > 0n) this.scrubber.value = String(Number(((c.timeNs - c.startNs) * BigInt(STEPS)) / span));
    this.time.textContent = `${formatSeconds(c.timeNs - c.startNs)} / ${formatSeconds(span)}`;
  }

  drawDensity(): void {
    const canvas = this.density;
    const w = Math.max(1, Math.round(canvas.clientWidth * devicePixelRatio));
    canvas.width = w;
    const g = canvas.getContext('2d');
    if (!g) return;
    const c = this.player.clock;
    const total = new Uint32Array(w);
    for (const topic of this.player.preloadTopics) {
      const bins = densityBins(this.player.topicTimes(topic), c.startNs, c.endNs, w);
      for (let i = 0; i < w; i++) total[i] += bins[i];
    }
    const max = Math.max(1, ...total);
    g.clearRect(0, 0, w, canvas.height);
    g.fillStyle = '#7fb2ff';
    for (let i = 0; i < w; i++) {
      const h = Math.ceil((total[i] / max) * canvas.height);
      if (h) g.fillRect(i, canvas.height - h, 1, h);
    }
  }
}
