import proj4 from 'proj4';
import { describe, expect, test } from 'vitest';
import { enuToEcefMatrix } from '../../src/core/enu';
import { transformPoint } from '../../src/core/mat4';
import { anchorFromOrigin } from '../../src/core/tf/anchor';
import { geodeticToEcef } from '../../src/core/wgs84';
import { epsgToProj4 } from '../../src/sources/pointcloud-files/epsg';
import { placeOnGlobe, type PlacedCloud } from '../../src/sources/pointcloud-files/placement';
import type { CloudCrs, Vec3Tuple } from '../../src/sources/pointcloud-files/point-cloud-file';
import { parseWkt, wktEpsg, wktParts } from '../../src/sources/pointcloud-files/wkt';

const crsOf = (code: number): CloudCrs => ({ ...epsgToProj4(code)!, epsg: code });
const apply = (m: Float64Array, p: number[]) => Array.from(transformPoint(new Float64Array(3), m, p));
const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** Where proj4 itself puts file coordinate (x, y, z) of `def`, in ECEF. */
function reference(def: string, x: number, y: number, z: number): Float64Array {
  const [lng, lat] = proj4(def, 'WGS84', [x, y]);
  return geodeticToEcef(lat, lng, z);
}

describe('the EPSG table', () => {
  test('UTM zones by formula, the named codes by table, unknown codes undefined', () => {
    expect(epsgToProj4(32635)!.proj4).toBe('+proj=utm +zone=35 +datum=WGS84 +units=m +no_defs');
    expect(epsgToProj4(32718)!.proj4).toContain('+zone=18 +south');
    expect(epsgToProj4(25832)!.name).toBe('ETRS89 / UTM zone 32N');
    expect(epsgToProj4(26910)!.proj4).toContain('+datum=NAD83');
    expect(epsgToProj4(3067)!.name).toBe('ETRS89 / TM35FIN(E,N)');
    expect(epsgToProj4(4326)!.geographic).toBe(true);
    expect(epsgToProj4(32661)).toBeUndefined(); // UPS North, not a UTM zone
    expect(epsgToProj4(2393)).toBeUndefined();
  });

  test('WKT: the system’s own code, not its datum’s; compound parts', () => {
    const wkt = 'COMPD_CS["x",PROJCS["WGS 84 / UTM zone 35N",GEOGCS["WGS 84",AUTHORITY["EPSG","4326"]],AUTHORITY["EPSG","32635"]],VERT_CS["h",AUTHORITY["EPSG","5773"]]]';
    const parts = wktParts(parseWkt(wkt));
    expect(wktEpsg(parts.horizontal!)).toBe(32635);
    expect(wktEpsg(parts.vertical!)).toBe(5773);
    const wkt2 = 'PROJCRS["ETRS89 / TM35FIN(E,N)",BASEGEOGCRS["ETRS89",ID["EPSG",4258]],CS[Cartesian,2],ID["EPSG",3067]]';
    expect(wktEpsg(wktParts(parseWkt(wkt2)).horizontal!)).toBe(3067);
    expect(() => parseWkt('PROJCS["open"')).toThrow('WKT: the text ends inside a bracket');
  });
});

describe('placement from a CRS', () => {
  const bounds = { min: [-500, -500, -10] as Vec3Tuple, max: [500, 500, 30] as Vec3Tuple };

  test('UTM 35N (WGS84) and TM35FIN (ETRS89 taken as WGS84) place Helsinki alike', () => {
    const origin: Vec3Tuple = [385700, 6672400, 20];
    const a = placeOnGlobe({ name: 'a', crs: crsOf(32635), origin, bounds }) as PlacedCloud;
    const b = placeOnGlobe({ name: 'b', crs: crsOf(3067), origin, bounds }) as PlacedCloud;
    for (const p of [[0, 0, 0], [400, -300, 5], [-450, 450, -8]]) {
      expect(dist(apply(a.ecefFromCloud, p), apply(b.ecefFromCloud, p))).toBeLessThan(1e-3);
      const want = reference(crsOf(32635).proj4, origin[0] + p[0], origin[1] + p[1], origin[2] + p[2]);
      expect(dist(apply(a.ecefFromCloud, p), want)).toBeLessThan(0.1); // ±500 m: curvature ≤ 4 cm
    }
    expect(a.linearErrorM!).toBeGreaterThan(0.01);
    expect(a.linearErrorM!).toBeLessThan(0.1);
    expect(a.notes).toEqual([]);
  });

  test('a southern UTM zone', () => {
    const origin: Vec3Tuple = [333000, 6250000, 100]; // near Santiago de Chile, zone 19S
    const p = placeOnGlobe({ name: 's', crs: crsOf(32719), origin }) as PlacedCloud;
    expect(p.origin.lat).toBeGreaterThan(-34); expect(p.origin.lat).toBeLessThan(-33);
    expect(p.origin.lng).toBeGreaterThan(-71); expect(p.origin.lng).toBeLessThan(-70);
    expect(dist(apply(p.ecefFromCloud, [100, 200, 0]), reference(crsOf(32719).proj4, 333100, 6250200, 100))).toBeLessThan(0.01);
  });

  test('web mercator: one unit is cos φ metres at 60°N', () => {
    const [x, y] = proj4('WGS84', crsOf(3857).proj4, [24.94, 60.17]);
    const p = placeOnGlobe({ name: 'm', crs: crsOf(3857), origin: [x, y, 0] }) as PlacedCloud;
    expect(p.origin.lat).toBeCloseTo(60.17, 9);
    expect(p.metresPerUnit).toBeCloseTo(Math.cos((60.17 * Math.PI) / 180), 2);
    expect(p.headingDeg).toBeCloseTo(90, 6);
  });

  test('geographic coordinates: degrees placed as metres through the projection’s scale', () => {
    const p = placeOnGlobe({ name: 'g', crs: crsOf(4326), origin: [24.94, 60.17, 15] }) as PlacedCloud;
    const north = apply(p.ecefFromCloud, [0, 0.001, 0]);
    expect(dist(north, geodeticToEcef(60.171, 24.94, 15))).toBeLessThan(0.01);
    expect(dist(apply(p.ecefFromCloud, [0, 0, 0]), geodeticToEcef(60.17, 24.94, 15))).toBeLessThan(1e-6);
  });

  test('what cannot be placed says why', () => {
    const none = placeOnGlobe({ name: 'scan.pcd' });
    expect(none).toEqual({ ecefFromCloud: undefined, reason: 'scan.pcd states no coordinate reference system: set an origin (lat, lng, altitude, heading) to place it' });
    const bad = placeOnGlobe({ name: 'bad.las', crs: { proj4: '+proj=nonsense', name: 'nonsense' }, origin: [0, 0, 0] });
    expect('reason' in bad && bad.reason).toMatch(/^proj4 cannot use bad\.las's CRS nonsense/);
    const off = placeOnGlobe({ name: 'off.las', crs: crsOf(4326), origin: [10, 200, 0] });
    expect('reason' in off && off.reason).toMatch(/^off\.las's origin \(10, 200\) does not project to a place on Earth/);
  });

  test('a wide cloud gets a note on the affine error', () => {
    const wide = { min: [-5000, -5000, 0] as Vec3Tuple, max: [5000, 5000, 0] as Vec3Tuple };
    const p = placeOnGlobe({ name: 'w', crs: crsOf(3067), origin: [385700, 6672400, 0], bounds: wide }) as PlacedCloud;
    expect(p.linearErrorM!).toBeGreaterThan(3); // (7.07 km)² / 2R ≈ 3.9 m
    expect(p.notes[0]).toMatch(/^the affine placement is off by up to \d+\.\d\d m/);
  });
});

describe('placement from an origin the user sets', () => {
  test('ENU at the origin, heading the compass bearing of +x, as the map anchor', () => {
    const o = { lat: 60.17, lng: 24.94, altitude: 12, headingDeg: 0 };
    const p = placeOnGlobe({ name: 'scan.pcd' }, o) as PlacedCloud;
    expect(p.source).toBe('origin');
    expect(Array.from(p.ecefFromCloud)).toEqual(Array.from(anchorFromOrigin(o).ecefFromMap));
    // heading 0: +x points north, so +y points west.
    const enu = enuToEcefMatrix(60.17, 24.94, 12);
    expect(dist(apply(p.ecefFromCloud, [10, 0, 0]), apply(enu, [0, 10, 0]))).toBeLessThan(1e-6);
    expect(dist(apply(p.ecefFromCloud, [0, 10, 0]), apply(enu, [-10, 0, 0]))).toBeLessThan(1e-6);
  });

  test('the user’s origin wins over the CRS', () => {
    const p = placeOnGlobe({ name: 'a.las', crs: crsOf(3067), origin: [385700, 6672400, 0] }, { lat: 1, lng: 2, altitude: 3 }) as PlacedCloud;
    expect(p.source).toBe('origin');
    expect(p.headingDeg).toBe(90);
    expect(p.notes[0]).toBe("the cloud's (0, 0, 0) (file coordinates 385700, 6672400, 0) is put at the origin set");
  });
});
