// Placement from glTF content to the globe, checked with math.gl rather than our own geodesy:
// glTF y-up -> 3D Tiles z-up rotation, then the tile transform, must land a building's roof
// corner on its latitude/longitude at ground + height above the WGS84 ellipsoid.

import { describe, expect, it } from 'vitest';
import { parse } from '@loaders.gl/core';
import { GLTFLoader, postProcessGLTF } from '@loaders.gl/gltf';
import { Matrix4 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import { LocalFrame } from '../../src/cli/demo-tiles/local-frame.js';
import { Mesh } from '../../src/cli/demo-tiles/mesh.js';
import { extrudePrism } from '../../src/cli/demo-tiles/extrude.js';
import { writeGlb } from '../../src/cli/demo-tiles/glb.js';
import { rootTransform, tileCentre } from '../../src/cli/demo-tiles/tileset-json.js';
import { orient, type Ring } from '../../src/cli/demo-tiles/rings.js';

const GROUND = 25.7;
// A 70 m tower's footprint corners (degrees), about 600 m from the frame origin.
const CORNERS: [number, number][] = [[60.16805, 24.93835], [60.16805, 24.93875], [60.16825, 24.93875], [60.16825, 24.93835]];
const HEIGHT = 70;

async function decodedPositions(bytes: Uint8Array): Promise<Float32Array[]> {
  const gltf = postProcessGLTF(await parse(bytes.slice().buffer, GLTFLoader, { worker: false, gltf: { loadImages: false } } as never));
  return gltf.meshes[0].primitives.map((p) => p.attributes.POSITION.value as Float32Array);
}

function toGeodetic(m: Matrix4, p: Float32Array, i: number): number[] {
  const ecef = m.transformAsPoint([p[3 * i], p[3 * i + 1], p[3 * i + 2]]);
  return Ellipsoid.WGS84.cartesianToCartographic(ecef); // [lon, lat, height]
}

async function build() {
  const frame = new LocalFrame(60.171634, 24.944295, GROUND);
  const ring: Ring = orient(CORNERS.map(([lat, lon]) => frame.toEnu(lat, lon)), true);
  const mesh = new Mesh();
  extrudePrism(mesh.part('facade-0'), mesh.part('roof-0'), { polygon: { outer: ring, holes: [] }, minHeight: 0, height: HEIGHT, floorHeight: 3 }, 8);
  const centre = tileCentre(mesh.bounds()!);
  const glb = writeGlb(mesh, centre, 'test');
  const tileTransform = new Matrix4(rootTransform(frame, centre));
  return { positions: await decodedPositions(glb.bytes), tileTransform };
}

/** Distance in metres from each expected roof corner to the nearest decoded vertex. */
function worstCornerMiss(positions: Float32Array[], m: Matrix4): number {
  const all: number[][] = [];
  for (const p of positions) for (let i = 0; i < p.length / 3; i++) all.push(m.transformAsPoint([p[3 * i], p[3 * i + 1], p[3 * i + 2]]) as number[]);
  let worst = 0;
  for (const [lat, lon] of CORNERS) {
    const want = Ellipsoid.WGS84.cartographicToCartesian([lon, lat, GROUND + HEIGHT]);
    const d = Math.min(...all.map((q) => Math.hypot(q[0] - want[0], q[1] - want[1], q[2] - want[2])));
    worst = Math.max(worst, d);
  }
  return worst;
}

describe('glTF y-up content placed by the tile transform', () => {
  it('puts the roof corners at their latitude, longitude and ellipsoid height', async () => {
    const { positions, tileTransform } = await build();
    // 3D Tiles: rotate glTF y-up to z-up (+90 deg about x), then apply the tile transform.
    const m = new Matrix4(tileTransform).multiplyRight(new Matrix4().rotateX(Math.PI / 2));
    // The ground is the tangent plane at the origin: a few centimetres below the ellipsoid here.
    expect(worstCornerMiss(positions, m)).toBeLessThan(0.1);
    let top = -Infinity, bottom = Infinity;
    for (const p of positions) {
      for (let i = 0; i < p.length / 3; i++) {
        const [lon, lat, h] = toGeodetic(m, p, i);
        expect(lat).toBeGreaterThan(60.168 - 1e-6);
        expect(lon).toBeGreaterThan(24.9383 - 1e-6);
        top = Math.max(top, h); bottom = Math.min(bottom, h);
      }
    }
    expect(top).toBeCloseTo(GROUND + HEIGHT, 1);
    expect(bottom).toBeCloseTo(GROUND, 1);
  });

  it('would miss by tens of metres without the up-axis rotation (the check is sensitive)', async () => {
    const { positions, tileTransform } = await build();
    expect(worstCornerMiss(positions, tileTransform)).toBeGreaterThan(10);
  });

  it('stores positions relative to the tile centre, small enough for f32', async () => {
    const { positions } = await build();
    for (const p of positions) for (const v of p) expect(Math.abs(v)).toBeLessThan(40);
  });
});
