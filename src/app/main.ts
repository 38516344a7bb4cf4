import { Pane } from 'tweakpane';
import { WebGPUUnavailableError } from '../engine/gpu/device';
import type { Renderer } from '../engine/renderer';
import { TONEMAPS, type Tonemap } from '../engine/present/tonemap';
import { SCENES } from '../scenes/index';
import { createSceneRenderer } from '../scenes/mount';
import { eyeAltitude } from '../core/camera';
import { formatLayerStats, formatStats } from './stats-text';
import { showNoWebGPU } from './no-webgpu';
import { RobotPanel } from './robot/robot-panel';
import { colormapNames, type ColormapName } from '../layers/points/colormaps';
import { parseMapOrigin } from '../core/player/world-anchor';

// The viewer: a full-window canvas, a control panel and live stats, over the public API only.

interface Probe {
  ready: boolean;
  framesDrawn: number;
  stats: unknown;
  renderer?: Renderer;
  robot?: RobotPanel;
}
const probe: Probe = { ready: false, framesDrawn: 0, stats: null };
(window as unknown as { __worldframe: Probe }).__worldframe = probe;

const DEFAULT_SCENE = 'helsinki';
/** npm run build:demo-recording: a robot driving the streets of the default scene. */
const DEMO_RECORDING = '/demo-tiles/demo-recording/helsinki-drive.cdr.mcap';
const query = new URLSearchParams(location.search);
// ?tiles=<url> opens any 3D Tiles tileset; ?key= alone opens Google Photorealistic 3D Tiles.
const implied = query.has('tiles') ? 'tiles-sample' : query.has('key') ? 'google' : DEFAULT_SCENE;
const sceneName = query.get('scene') && SCENES[query.get('scene')!] ? query.get('scene')! : implied;
if (query.has('tiles')) query.set('url', query.get('tiles')!);
const statusEl = document.getElementById('status')!;
const statsEl = document.getElementById('stats')!;
const creditsEl = document.getElementById('credits')!;
const canvas = document.getElementById('view') as HTMLCanvasElement;

function setStatus(text: string): void {
  statusEl.textContent = text;
}

async function main(): Promise<void> {
  if (!('gpu' in navigator)) {
    showNoWebGPU('navigator.gpu is missing');
    return;
  }
  let renderer: Renderer;
  try {
    renderer = await createSceneRenderer(canvas, sceneName, Object.fromEntries(query));
  } catch (err) {
    if (err instanceof WebGPUUnavailableError) showNoWebGPU(err.message.replace(/^WebGPU is not available: /, ''));
    else setStatus(`Could not start: ${(err as Error).message}`);
    return;
  }
  probe.renderer = renderer;
  // Errors raised while the scene was built (a missing key, a tileset that failed) come first.
  const errors: string[] = renderer.errors.map((e) => `${e.source}: ${e.message}`);
  setStatus(errors.slice(-5).join('\n'));
  renderer.events.on('error', (e) => {
    errors.push(`${e.source}: ${e.message}`);
    setStatus(errors.slice(-5).join('\n'));
  });
  renderer.events.on('device-lost', (e) => setStatus(`GPU device lost (${e.reason}); rebuilding…`));
  renderer.events.on('device-restored', () => setStatus(''));
  const showStats = () => {
    const s = renderer.stats;
    probe.framesDrawn = s.frames;
    probe.stats = s;
    statsEl.textContent = [formatStats(s, renderer.adapterLabel, renderer.size, eyeAltitude(renderer.cameraMatrices)), ...formatLayerStats(renderer.layers)].join('\n');
    const credits = renderer.credits;
    creditsEl.textContent = credits.join(' · ');
  };
  renderer.events.on('frame', () => {
    showStats();
    probe.ready = true;
  });
  setInterval(showStats, 500);

  const pane = new Pane({ container: document.getElementById('panel')!, title: 'Worldframe' });
  const look = { scene: sceneName, tonemap: renderer.tonemap as Tonemap, exposure: renderer.exposure };
  pane
    .addBinding(look, 'scene', { options: Object.fromEntries(Object.keys(SCENES).map((k) => [k, k])) })
    .on('change', (ev) => {
      const q = new URLSearchParams({ scene: ev.value });
      location.search = q.toString();
    });
  pane
    .addBinding(look, 'tonemap', { options: Object.fromEntries(TONEMAPS.map((t) => [t, t])) })
    .on('change', (ev) => renderer.setTonemap(ev.value));
  pane.addBinding(look, 'exposure', { min: 0.05, max: 8, step: 0.01 }).on('change', (ev) => renderer.setExposure(ev.value));
  const debug = pane.addFolder({ title: 'Debug', expanded: false });
  debug.addButton({ title: 'Simulate GPU device loss' }).on('click', () => renderer.forceDeviceLoss());

  // Robot data: ?recording=<url> opens one; the default scene opens the demo drive unless
  // ?norecording; ?origin=lat,lng,alt,heading anchors the fixed frame by hand.
  const robot = new RobotPanel(renderer, document.body, {
    userOrigin: parseMapOrigin(query.get('origin')),
    fixedFrame: query.get('fixed') ?? undefined,
    // A camera given in the URL stays where it was put.
    lookAtRobot: !['lat', 'lng', 'range', 'view'].some((k) => query.has(k)),
  });
  probe.robot = robot;
  const scene = pane.addFolder({ title: 'Robot scene', expanded: false });
  const changed = () => robot.settingsChanged();
  scene.addBinding(robot.settings.frames, 'visible', { label: 'frames' }).on('change', changed);
  scene.addBinding(robot.settings.frames, 'axisLength', { label: 'axis size', min: 0.05, max: 5, step: 0.05 }).on('change', changed);
  scene.addBinding(robot.settings.frames, 'links', { label: 'parent links' }).on('change', changed);
  scene.addBinding(robot.settings.grid, 'visible', { label: 'grid' }).on('change', changed);
  scene.addBinding(robot.settings.grid, 'halfSize', { label: 'grid half size', min: 5, max: 500, step: 5 }).on('change', changed);
  scene.addBinding(robot.settings.grid, 'spacing', { label: 'grid spacing', min: 0.25, max: 20, step: 0.25 }).on('change', changed);
  scene.addBinding(robot.settings, 'decaySeconds', { label: 'cloud decay (s)', min: 0, max: 10, step: 0.5 }).on('change', changed);
  // Point style for every cloud of the open session (per-topic settings come with the layer panel).
  const points = { colormap: 'turbo' as ColormapName, size: 2, unit: 'px' as 'px' | 'm' };
  const restyle = () => {
    const view = robot.session?.view ?? robot.live?.view;
    for (const topic of view?.cloudTopics ?? []) {
      view!.cloudLayer(topic).setStyle({ colormap: points.colormap, pointSize: points.size, sizeUnit: points.unit });
    }
  };
  scene.addBinding(points, 'colormap', { options: Object.fromEntries(colormapNames.map((c) => [c, c])) }).on('change', restyle);
  scene.addBinding(points, 'size', { label: 'point size', min: 0.05, max: 10, step: 0.05 }).on('change', restyle);
  scene.addBinding(points, 'unit', { label: 'size unit', options: { pixels: 'px', metres: 'm' } }).on('change', restyle);
  // The look chain: AO and eye-dome lighting, saturation (the globe starts without them).
  const lookFolder = pane.addFolder({ title: 'Look', expanded: false });
  const knobs = { ssao: renderer.look.ssao.enabled, edl: renderer.look.edl.enabled, edlOnPoints: renderer.look.edl.onPoints, saturation: renderer.look.saturation };
  const relook = () => renderer.setLook({ ssao: { enabled: knobs.ssao }, edl: { enabled: knobs.edl, onPoints: knobs.edlOnPoints }, saturation: knobs.saturation });
  lookFolder.addBinding(knobs, 'ssao', { label: 'SSAO' }).on('change', relook);
  lookFolder.addBinding(knobs, 'edl', { label: 'eye-dome lighting' }).on('change', relook);
  lookFolder.addBinding(knobs, 'edlOnPoints', { label: 'EDL on points' }).on('change', relook);
  lookFolder.addBinding(knobs, 'saturation', { min: 0, max: 2, step: 0.01 }).on('change', relook);
  if (query.has('ws')) robot.connect(query.get('ws')!);
  const recording = query.has('ws') ? null : query.get('recording') ?? (sceneName === DEFAULT_SCENE && !query.has('url') && !query.has('norecording') ? DEMO_RECORDING : null);
  if (recording) await robot.open(new URL(recording, location.href).href);
}

void main();
