import type { PointColorMode, PointColorSettings } from '../layers/points/color-modes';
import { isColormapName } from '../layers/points/colormaps';
import { openFileCloud } from './robot/file-cloud';
import { num, type SceneDefinition, type SceneParams } from './scene-types';

// A point-cloud file (PCD, PLY, LAS/LAZ) on the globe: placed by the CRS it states, else at an
// origin (default: a street corner in Helsinki). Params: url (default the shared 16-ring
// scan), colormap, color (field | axis | rgb | solid), field, size (px), lat/lng/altitude.

const DEFAULT_URL = '/data/pointcloud/binary.pcd';
const ORIGIN = { lat: 60.1699, lng: 24.9469, altitude: 27.5 };

const origin = (p: SceneParams) => ({ lat: num(p, 'lat', ORIGIN.lat), lng: num(p, 'lng', ORIGIN.lng), altitude: num(p, 'altitude', ORIGIN.altitude), headingDeg: num(p, 'heading', 90) });

export const pointcloudFileScene: SceneDefinition = {
  name: 'pointcloud-file',
  description: 'A PCD/PLY/LAS file as a point layer (params url, colormap, color, field, size, lat, lng, altitude).',
  options: () => ({ tonemap: 'aces', exposure: 1, background: [0.1, 0.11, 0.13] }),
  camera: (p) => {
    const o = origin(p);
    return { globe: { lat: o.lat, lng: o.lng, altitude: o.altitude, range: num(p, 'range', 60), heading: num(p, 'camHeading', 30), tilt: num(p, 'tilt', 55) } };
  },
  layers: async (p) => {
    const url = new URL(typeof p.url === 'string' ? p.url : DEFAULT_URL, typeof location !== 'undefined' ? location.href : 'http://127.0.0.1/').href;
    const style: Partial<PointColorSettings> = { pointSize: num(p, 'size', 2) };
    if (typeof p.color === 'string' && ['field', 'axis', 'rgb', 'solid'].includes(p.color)) style.mode = p.color as PointColorMode;
    if (typeof p.field === 'string') style.field = p.field;
    if (typeof p.colormap === 'string' && isColormapName(p.colormap)) style.colormap = p.colormap;
    // A file with a CRS places itself unless a position is given.
    const { layer } = await openFileCloud(url, { origin: p.lat === undefined ? undefined : origin(p), fallbackOrigin: origin(p), style });
    return [layer];
  },
};
