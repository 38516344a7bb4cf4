// Integration: generate the Helsinki tileset from the vendored extract into a temp folder and
// read it back with loaders.gl (Tiles3DLoader + Tileset3D for the tree, GLTFLoader for content),
// as any 3D Tiles viewer would. No network: files come through a local `fetch`.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdtemp, readFile, readdir, rm } from 'node:fs/promises';
import { createHash } from 'node:crypto';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { load } from '@loaders.gl/core';
import { Tiles3DLoader } from '@loaders.gl/3d-tiles';
import { GLTFLoader, postProcessGLTF } from '@loaders.gl/gltf';
import { Tileset3D } from '@loaders.gl/tiles';
import { Matrix4 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import { createOSMStream } from 'osm-pbf-parser-node';
import { PNG } from 'pngjs';
import { generateTileset, type GenerateReport } from '../../src/cli/demo-tiles/generate.js';

const INPUT = 'assets/osm/helsinki.osm.pbf';
const GROUND = 25.7; // documented in src/cli/demo-tiles/site.ts
const Y_UP_TO_Z_UP = new Matrix4().rotateX(Math.PI / 2);

const fsFetch = async (url: string) => {
  const res = new Response(await readFile(url));
  Object.defineProperty(res, 'url', { value: url }); // Tiles3DLoader resolves content against it
  return res;
};
const OPTIONS = { worker: false, fetch: fsFetch, gltf: { loadImages: false } } as never;

interface Obb { center: number[]; halfAxes: number[] }
interface Tile {
  id: string; depth: number; contentUrl: string; lodMetricValue: number; refine: number;
  computedTransform: Matrix4; boundingVolume: Obb; _contentBoundingVolume: Obb; children: Tile[];
  header: { boundingVolume: { box: number[] } };
}
interface Decoded { tile: Tile; ecef: number[][]; materials: string[]; gltf: ReturnType<typeof postProcessGLTF> }

/** Is an ECEF point inside an oriented box (centre + half-axis columns), within `slack` metres? */
function inObb(p: number[], box: Obb, slack = 1e-3): boolean {
  const d = [p[0] - box.center[0], p[1] - box.center[1], p[2] - box.center[2]];
  for (let i = 0; i < 3; i++) {
    const h = [box.halfAxes[3 * i], box.halfAxes[3 * i + 1], box.halfAxes[3 * i + 2]];
    const len = Math.hypot(h[0], h[1], h[2]);
    if (Math.abs((d[0] * h[0] + d[1] * h[1] + d[2] * h[2]) / len) > len + slack) return false;
  }
  return true;
}

function obbCorners(box: Obb): number[][] {
  const out: number[][] = [];
  for (const sx of [-1, 1]) for (const sy of [-1, 1]) for (const sz of [-1, 1]) {
    out.push([0, 1, 2].map((k) => box.center[k] + sx * box.halfAxes[k] + sy * box.halfAxes[3 + k] + sz * box.halfAxes[6 + k]));
  }
  return out;
}

const allTiles = (t: Tile): Tile[] => [t, ...t.children.flatMap(allTiles)];

/** Node positions of one OSM way, read straight from the PBF (not through the generator). */
async function wayNodes(wayId: number): Promise<{ lat: number; lon: number }[]> {
  const nodes = new Map<number, { lat: number; lon: number }>();
  let refs: number[] = [];
  for await (const it of createOSMStream(INPUT, { withTags: false }) as AsyncGenerator<{ type?: string; id: number; lat: number; lon: number; refs: number[] }>) {
    if (it.type === 'node') nodes.set(it.id, { lat: it.lat, lon: it.lon });
    if (it.type === 'way' && it.id === wayId) refs = it.refs;
  }
  return refs.map((r) => nodes.get(r)!);
}

async function hashFolder(dir: string): Promise<string> {
  const h = createHash('sha256');
  const files = [...(await readdir(dir, { recursive: true }))].sort();
  for (const f of files) {
    if (!f.endsWith('.glb') && !f.endsWith('.json') && !f.endsWith('.txt')) continue;
    h.update(f).update(await readFile(join(dir, f)));
  }
  return h.digest('hex');
}

describe('generated Helsinki tileset, read back with loaders.gl', () => {
  let dir: string;
  let report: GenerateReport;
  let tilesetJson: { asset: { version: string; extras: { attribution: string } }; geometricError: number; root: { refine: string } };
  let root: Tile;
  let tiles: Tile[];
  const decoded = new Map<string, Decoded>();

  beforeAll(async () => {
    dir = await mkdtemp(join(tmpdir(), 'helsinki-tiles-'));
    report = await generateTileset({ input: INPUT, outDir: dir });
    tilesetJson = JSON.parse(await readFile(join(dir, 'tileset.json'), 'utf8'));
    const loaded = await load(join(dir, 'tileset.json'), Tiles3DLoader, OPTIONS);
    const tileset = new Tileset3D(loaded as never, { loadOptions: OPTIONS } as never);
    root = tileset.root as unknown as Tile;
    tiles = allTiles(root);
    for (const tile of tiles) {
      const gltf = postProcessGLTF(await load(tile.contentUrl, GLTFLoader, OPTIONS));
      const m = new Matrix4(tile.computedTransform).multiplyRight(Y_UP_TO_Z_UP);
      const ecef: number[][] = [];
      const materials: string[] = [];
      for (const prim of gltf.meshes[0].primitives) {
        const p = prim.attributes.POSITION.value as Float32Array;
        for (let i = 0; i < p.length; i += 3) ecef.push(m.transformAsPoint([p[i], p[i + 1], p[i + 2]]) as number[]);
        materials.push(prim.material?.name ?? '');
      }
      decoded.set(tile.id, { tile, ecef, materials, gltf });
    }
  }, 120_000);

  afterAll(async () => { if (dir) await rm(dir, { recursive: true, force: true }); });

  it('is a 3D Tiles 1.1 REPLACE quadtree with the OSM attribution', () => {
    expect(tilesetJson.asset.version).toBe('1.1');
    expect(tilesetJson.root.refine).toBe('REPLACE');
    expect(tilesetJson.asset.extras.attribution).toBe('© OpenStreetMap contributors');
    for (const t of tiles) expect(t.children.length === 0 || t.children.length === 4).toBe(true);
  });

  it('has the counts the report states, one GLB per tile', async () => {
    const files = (await readdir(join(dir, 'tiles'))).filter((f) => f.endsWith('.glb'));
    expect(tiles.length).toBe(report.tiles);
    expect(files.length).toBe(report.tiles);
    expect(report.levels).toBe(4);
    expect(report.tilesPerLevel[0]).toBe(1);
    expect(Math.max(...tiles.map((t) => t.depth))).toBe(report.levels - 1);
    // The extract has ~440 building outlines and ~130 parts; most become drawn buildings.
    expect(report.buildings).toBeGreaterThan(400);
    expect(report.streetWays).toBeGreaterThan(1000);
    expect(report.totalBytes).toBeGreaterThan(report.glbBytes);
  });

  it('bounding volumes contain every decoded vertex, and children sit inside their parent', () => {
    for (const { tile, ecef } of decoded.values()) {
      expect(ecef.length).toBeGreaterThan(0);
      for (const p of ecef) {
        expect(inObb(p, tile._contentBoundingVolume), `${tile.id} content`).toBe(true);
        expect(inObb(p, tile.boundingVolume), `${tile.id} tile`).toBe(true);
      }
      for (const c of tile.children) for (const q of obbCorners(c.boundingVolume)) expect(inObb(q, tile.boundingVolume, 2e-3)).toBe(true);
    }
  });

  it('bounding volumes are tight: each content box touches its content', () => {
    for (const { tile, ecef } of decoded.values()) {
      const box = tile._contentBoundingVolume;
      for (let i = 0; i < 3; i++) {
        const h = [box.halfAxes[3 * i], box.halfAxes[3 * i + 1], box.halfAxes[3 * i + 2]];
        const len = Math.hypot(h[0], h[1], h[2]);
        const reach = Math.max(...ecef.map((p) => Math.abs(((p[0] - box.center[0]) * h[0] + (p[1] - box.center[1]) * h[1] + (p[2] - box.center[2]) * h[2]) / len)));
        expect(len - reach, `${tile.id} axis ${i}`).toBeLessThan(0.02);
      }
    }
  });

  it('geometric errors decrease with depth and reach 0 at the leaves', () => {
    expect(tilesetJson.geometricError).toBeGreaterThan(root.lodMetricValue);
    for (const t of tiles) {
      if (t.children.length === 0) expect(t.lodMetricValue).toBe(0);
      for (const c of t.children) expect(c.lodMetricValue).toBeLessThanOrEqual(t.lodMetricValue);
    }
    const perLevel = report.errorPerLevel;
    for (let l = 1; l < perLevel.length; l++) expect(perLevel[l]).toBeLessThan(perLevel[l - 1]);
    expect(root.lodMetricValue).toBeGreaterThan(0);
  });

  it('puts a known building where OSM says: Hotelli Torni, 70 m, at ground + 70 m', async () => {
    const nodes = await wayNodes(123525580);
    expect(nodes.length).toBeGreaterThan(3);
    const leaves = [...decoded.values()].filter((d) => d.tile.children.length === 0);
    for (const n of nodes) {
      const want = Ellipsoid.WGS84.cartographicToCartesian([n.lon, n.lat, GROUND + 70]);
      let best = Infinity;
      for (const d of leaves) for (const p of d.ecef) best = Math.min(best, Math.hypot(p[0] - want[0], p[1] - want[1], p[2] - want[2]));
      // Tangent-plane ground: within a few centimetres of the ellipsoid over the extract.
      expect(best).toBeLessThan(0.1);
    }
  });

  it('lays the ground at the documented ellipsoid height', () => {
    for (const { gltf, tile } of decoded.values()) {
      const prim = gltf.meshes[0].primitives.find((p) => p.material?.name === 'ground')!;
      const m = new Matrix4(tile.computedTransform).multiplyRight(Y_UP_TO_Z_UP);
      const pos = prim.attributes.POSITION.value as Float32Array;
      for (let i = 0; i < pos.length; i += 3) {
        const [, , h] = Ellipsoid.WGS84.cartesianToCartographic(m.transformAsPoint([pos[i], pos[i + 1], pos[i + 2]]));
        expect(Math.abs(h - GROUND)).toBeLessThan(0.1);
      }
    }
  });

  it('leaves carry every building and street, coarser levels fewer; the root no streets', () => {
    const leaves = tiles.filter((t) => t.children.length === 0);
    expect(leaves.every((t) => t.depth === report.levels - 1)).toBe(true); // every leaf is full depth here
    const last = report.levels - 1;
    expect(report.buildingsPerLevel[last]).toBe(report.buildings);
    expect(report.streetQuadsPerLevel[last]).toBe(report.streetQuads);
    expect(report.streetQuadsPerLevel[0]).toBe(0);
    for (let l = 1; l <= last; l++) {
      expect(report.buildingsPerLevel[l]).toBeGreaterThan(report.buildingsPerLevel[l - 1]);
      expect(report.streetQuadsPerLevel[l]).toBeGreaterThanOrEqual(report.streetQuadsPerLevel[l - 1]);
    }
    const leafMaterials = new Set([...decoded.values()].filter((d) => d.tile.children.length === 0).flatMap((d) => d.materials));
    for (const m of ['asphalt', 'paving', 'ground', 'green']) expect(leafMaterials).toContain(m);
  });

  it('uses 16-bit indices, normals, texcoords and small embedded PNG textures', () => {
    for (const { gltf } of decoded.values()) {
      expect(gltf.asset?.copyright).toBe('© OpenStreetMap contributors');
      for (const prim of gltf.meshes[0].primitives) {
        expect(prim.indices!.value).toBeInstanceOf(Uint16Array);
        expect(prim.attributes.NORMAL).toBeDefined();
        expect(prim.attributes.TEXCOORD_0).toBeDefined();
      }
      for (const image of gltf.images ?? []) {
        const bytes = Buffer.from((image as unknown as { bufferView: { data: Uint8Array } }).bufferView.data);
        const png = PNG.sync.read(bytes);
        expect(png.width).toBeLessThanOrEqual(64);
        expect(png.width).toBe(png.height);
      }
    }
  });

  it('is deterministic: the same input gives the same bytes', async () => {
    const bbox = { west: 24.9375, south: 60.1670, east: 24.9405, north: 60.1690 };
    const a = await mkdtemp(join(tmpdir(), 'helsinki-a-'));
    const b = await mkdtemp(join(tmpdir(), 'helsinki-b-'));
    try {
      const ra = await generateTileset({ input: INPUT, outDir: a, bbox });
      await generateTileset({ input: INPUT, outDir: b, bbox });
      expect(ra.buildings).toBeGreaterThan(5);
      expect(await hashFolder(a)).toBe(await hashFolder(b));
    } finally {
      await rm(a, { recursive: true, force: true });
      await rm(b, { recursive: true, force: true });
    }
  }, 60_000);
});
