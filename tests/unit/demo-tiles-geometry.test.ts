import { describe, expect, it } from 'vitest';
import { joinRings } from '../../src/cli/demo-tiles/osm-polygons.js';
import { simplifyRing } from '../../src/cli/demo-tiles/simplify.js';
import { clipPolygon } from '../../src/cli/demo-tiles/clip.js';
import { ribbonQuads } from '../../src/cli/demo-tiles/ribbon.js';
import { interiorPoint, pointInRing, signedArea, type Ring } from '../../src/cli/demo-tiles/rings.js';

describe('multipolygon ring assembly', () => {
  it('joins ways end to end in either direction', () => {
    const rings = joinRings([[1, 2, 3], [5, 4, 3], [5, 6, 1]]);
    expect(rings).toEqual([[1, 2, 3, 4, 5, 6, 1]]);
  });
  it('drops a chain that cannot close (a member outside the extract)', () => {
    expect(joinRings([[1, 2, 3], [3, 4]])).toEqual([]);
    expect(joinRings([[1, 2, 3, 1], [7, 8]])).toEqual([[1, 2, 3, 1]]);
  });
});

describe('footprint simplification', () => {
  // A 40 x 20 m rectangle with a 0.5 m bump and redundant collinear vertices.
  const ring: Ring = [[0, 0], [10, 0], [20, 0], [20, -0.5], [22, -0.5], [22, 0], [40, 0], [40, 20], [20, 20], [0, 20]];
  it('removes detail under the tolerance and reports the measured deviation', () => {
    const s = simplifyRing(ring, 1);
    expect(s.ring.length).toBe(4);
    expect(s.error).toBeCloseTo(0.5, 9);
    expect(Math.abs(signedArea(s.ring))).toBeCloseTo(800, 6);
  });
  it('keeps detail above the tolerance', () => {
    const s = simplifyRing(ring, 0.25);
    expect(s.ring.length).toBeGreaterThan(4);
    expect(s.error).toBeLessThanOrEqual(0.25);
  });
  it('refuses a result that collapses the footprint', () => {
    const thin: Ring = [[0, 0], [10, 0], [10, 1], [0, 1], [-0.5, 0.5]];
    const s = simplifyRing(thin, 5);
    expect(s.ring).toBe(thin);
    expect(s.error).toBe(0);
  });
});

describe('clipping to a tile', () => {
  it('keeps exactly the part inside the rectangle', () => {
    const p = clipPolygon({ outer: [[-5, -5], [5, -5], [5, 5], [-5, 5]], holes: [] }, { minE: 0, minN: 0, maxE: 100, maxN: 100 });
    expect(Math.abs(signedArea(p!.outer))).toBeCloseTo(25, 9);
    expect(clipPolygon({ outer: [[-5, -5], [-1, -5], [-1, -1]], holes: [] }, { minE: 0, minN: 0, maxE: 1, maxN: 1 })).toBeUndefined();
  });
});

describe('street ribbons', () => {
  it('have the tagged width and share corners between segments', () => {
    const quads = ribbonQuads([[0, 0], [10, 0], [10, 10]], 6);
    expect(quads.length).toBe(2);
    const [a, b] = quads;
    expect(a.corners[0]).toEqual([0, -3]);
    expect(a.corners[3]).toEqual([0, 3]);
    // The mitred corner at the turn is common to both quads.
    expect(a.corners[1]).toEqual(b.corners[0]);
    expect(a.corners[2]).toEqual(b.corners[3]);
    expect(a.corners[1][0]).toBeCloseTo(13, 9);
    expect(a.corners[1][1]).toBeCloseTo(-3, 9);
    // Each quad is counter-clockwise from above.
    for (const q of quads) expect(signedArea(q.corners)).toBeGreaterThan(0);
  });
});

describe('interior point', () => {
  it('lies inside a concave ring whose centroid does not', () => {
    const u: Ring = [[0, 0], [30, 0], [30, 30], [20, 30], [20, 5], [10, 5], [10, 30], [0, 30]];
    const p = interiorPoint(u);
    expect(pointInRing(p, u)).toBe(true);
  });
});
