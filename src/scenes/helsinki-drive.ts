import { resolveWorldAnchor, mapOriginFromMetadata } from '../core/player/world-anchor';
import { isColormapName } from '../layers/points/colormaps';
import type { PointColorSettings } from '../layers/points/color-modes';
import { openRecordingPlayer } from '../sources/mcap/recording-player';
import { helsinkiScene } from './helsinki';
import { calibrationsAtPlayhead, calibrationTopicsOf, cloudsAtPlayhead, cloudTopicsOf, depthAtPlayhead, imageTopicsOf } from './robot/cloud-topics';
import { RobotSceneView } from './robot/robot-scene-view';
import { bodyFrameOf, viewBehindFrame } from './robot/robot-view-camera';
import { defaultSceneSettings } from './robot/scene-settings';
import { num, type SceneDefinition } from './scene-types';

// The demo recording over the Helsinki tiles at one instant, for renders and goldens: TF
// frames and the lidar (with decay) where the recording puts them, the camera behind the
// robot. Params: t (s from the start), decay (s), encoding (cdr | protobuf), colormap,
// color (field | axis | solid), size (px), range/tilt of the camera.

export const DEMO_RECORDING_DIR = '/demo-tiles/demo-recording';
const MAP_ORIGIN_METADATA = 'worldframe.map_origin';

export const helsinkiDriveScene: SceneDefinition = {
  name: 'helsinki-drive',
  description: 'The demo robot drive over Helsinki at one instant (params t, decay, encoding, colormap, color, size).',
  options: (p) => helsinkiScene.options!({ ...p, view: 'street' }),
  camera: (p) => helsinkiScene.camera({ ...p, view: 'street' }),
  layers: async (p, renderer) => {
    const tiles = await helsinkiScene.layers({ ...p, view: 'street' }, renderer);
    const encoding = p.encoding === 'protobuf' ? 'protobuf' : 'cdr';
    const url = new URL(`${DEMO_RECORDING_DIR}/helsinki-drive.${encoding}.mcap`, typeof location !== 'undefined' ? location.href : 'http://127.0.0.1/').href;
    const { player, topics, recording } = await openRecordingPlayer(url);
    await player.preload();
    const world = resolveWorldAnchor(player, { metadataOrigin: mapOriginFromMetadata(recording.metadata.get(MAP_ORIGIN_METADATA)) });
    if ('reason' in world) throw new Error(`helsinki-drive: ${world.reason}`);
    const settings = { ...defaultSceneSettings(), decaySeconds: num(p, 'decay', 0) };
    player.setDecay(BigInt(Math.round(settings.decaySeconds * 1e9)));
    player.seek(player.clock.startNs + BigInt(Math.round(num(p, 't', 20) * 1e9)));
    await player.settled();
    const view = new RobotSceneView(renderer, settings, (m) => { throw new Error(m); });
    view.world = world;
    view.updateFrames(player.tf, player.timeNs);
    const style: Partial<PointColorSettings> = { pointSize: num(p, 'size', 3) };
    if (typeof p.colormap === 'string' && isColormapName(p.colormap)) style.colormap = p.colormap;
    if (p.color === 'axis' || p.color === 'solid' || p.color === 'field') style.mode = p.color;
    for (const topic of cloudTopicsOf(topics)) {
      const msgs = cloudsAtPlayhead(player, topic);
      view.cloudLayer(topic, msgs[0]).setStyle(style);
      view.updateClouds(topic, msgs, player.tf);
    }
    if (p.depth) {
      const calibrations = calibrationsAtPlayhead(player, calibrationTopicsOf(topics));
      for (const topic of imageTopicsOf(topics)) {
        view.cloudLayer(topic).setStyle({ mode: 'field', pointSize: num(p, 'size', 3), colormap: style.colormap ?? 'turbo' });
        view.updateDepth(topic, depthAtPlayhead(player, topic), calibrations, player.tf);
      }
    }
    const body = bodyFrameOf(player.tf, world.fixedFrame);
    const cam = body ? viewBehindFrame(player.tf, world, body, player.timeNs, { range: num(p, 'range', 35), tilt: num(p, 'tilt', 42) }) : undefined;
    if (cam) renderer.setCamera({ globe: cam });
    return tiles;
  },
};
