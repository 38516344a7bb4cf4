// The static map: a 0.5 m occupancy grid around the route, rasterised from the building
// footprints (a cell is occupied when its centre lies in a footprint whose walls reach down to
// the robot, free otherwise: the whole area is known from the map data). Rows run along +y from
// the origin, x fastest, as nav_msgs/OccupancyGrid and foxglove.Grid both store them.

import type { Bounds } from './raycast.js';
import type { Solid } from './world.js';

export const GRID_RESOLUTION = 0.5;
export const OCCUPIED = 100;
export const FREE = 0;
/** Footprints raised above this (arcades, passages) do not block the robot. */
const CLEARANCE_M = 1.2;

export interface Occupancy {
  originX: number;
  originY: number;
  resolution: number;
  width: number;
  height: number;
  data: Int8Array;
}

export function occupancyGrid(solids: readonly Solid[], area: Bounds): Occupancy {
  const r = GRID_RESOLUTION;
  const originX = Math.floor(area.minX / r) * r, originY = Math.floor(area.minY / r) * r;
  const width = Math.ceil((area.maxX - originX) / r), height = Math.ceil((area.maxY - originY) / r);
  const data = new Int8Array(width * height).fill(FREE);
  for (const s of solids) {
    if (s.minHeight > CLEARANCE_M) continue;
    const row0 = Math.max(0, Math.ceil((s.minY - originY) / r - 0.5));
    const row1 = Math.min(height - 1, Math.floor((s.maxY - originY) / r - 0.5));
    for (let row = row0; row <= row1; row++) {
      const y = originY + (row + 0.5) * r;
      // Even-odd scanline over all rings: holes cut themselves out.
      const xs: number[] = [];
      for (const ring of s.rings) {
        for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
          const a = ring[i], b = ring[j];
          if ((a[1] > y) !== (b[1] > y)) xs.push(a[0] + ((y - a[1]) * (b[0] - a[0])) / (b[1] - a[1]));
        }
      }
      xs.sort((p, q) => p - q);
      for (let k = 0; k + 1 < xs.length; k += 2) {
        const c0 = Math.max(0, Math.ceil((xs[k] - originX) / r - 0.5));
        const c1 = Math.min(width - 1, Math.floor((xs[k + 1] - originX) / r - 0.5));
        for (let c = c0; c <= c1; c++) data[row * width + c] = OCCUPIED;
      }
    }
  }
  return { originX, originY, resolution: r, width, height, data };
}
