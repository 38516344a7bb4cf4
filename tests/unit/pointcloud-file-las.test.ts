import proj4 from 'proj4';
import { describe, expect, test } from 'vitest';
import { transformPoint } from '../../src/core/mat4';
import { findField, type PointCloud } from '../../src/core/messages/point-cloud';
import { ecefToGeodetic, geodeticToEcef } from '../../src/core/wgs84';
import { analyzeCloudLayout } from '../../src/layers/points/cloud-layout';
import { parseLasHeader } from '../../src/sources/pointcloud-files/las-header';
import { decodeWithLoadersGl, readLasRecords } from '../../src/sources/pointcloud-files/las-points';
import { openPointCloudFile } from '../../src/sources/pointcloud-files/open-pointcloud-file';
import { placeOnGlobe, type PlacedCloud } from '../../src/sources/pointcloud-files/placement';

interface P { x: number; y: number; z: number; intensity: number; cls: number; rgb: [number, number, number] }
interface Vlr { userId: string; recordId: number; data: Uint8Array }

// Around the ETRS-TM35FIN control point E 385 700, N 6 672 400 (central Helsinki), spread ±600 m.
const POINTS: P[] = [
  { x: 385700.123, y: 6672400.456, z: 12.789, intensity: 100, cls: 2, rgb: [65535, 32768, 0] },
  { x: 385100.001, y: 6671800.999, z: -3.5, intensity: 65535, cls: 6, rgb: [0, 256, 65280] },
  { x: 386300.5, y: 6673000.25, z: 44.001, intensity: 0, cls: 9, rgb: [4096, 8192, 12288] },
  { x: 385712.345, y: 6672398.765, z: 11.111, intensity: 12, cls: 31, rgb: [1, 2, 3] },
];
const SCALE = [0.001, 0.001, 0.001], OFFSET = [300000, 6600000, 0];

const ascii = (s: string) => new TextEncoder().encode(s);
const TM35FIN_WKT = 'PROJCS["ETRS89 / TM35FIN(E,N)",GEOGCS["ETRS89",DATUM["European_Terrestrial_Reference_System_1989",' +
  'SPHEROID["GRS 1980",6378137,298.257222101,AUTHORITY["EPSG","7019"]],TOWGS84[0,0,0,0,0,0,0],AUTHORITY["EPSG","6258"]],' +
  'PRIMEM["Greenwich",0,AUTHORITY["EPSG","8901"]],UNIT["degree",0.0174532925199433,AUTHORITY["EPSG","9122"]],AUTHORITY["EPSG","4258"]],' +
  'PROJECTION["Transverse_Mercator"],PARAMETER["latitude_of_origin",0],PARAMETER["central_meridian",27],PARAMETER["scale_factor",0.9996],' +
  'PARAMETER["false_easting",500000],PARAMETER["false_northing",0],UNIT["metre",1,AUTHORITY["EPSG","9001"]],' +
  'AXIS["Easting",EAST],AXIS["Northing",NORTH],AUTHORITY["EPSG","3067"]]';
const wktVlr = (wkt: string): Vlr => ({ userId: 'LASF_Projection', recordId: 2112, data: ascii(wkt + '\0') });
function geoKeyVlr(projected: number, vertical?: number): Vlr {
  const keys = [[1024, 0, 1, 1], [3072, 0, 1, projected], ...(vertical ? [[4096, 0, 1, vertical]] : [])];
  return { userId: 'LASF_Projection', recordId: 34735, data: new Uint8Array(Uint16Array.from([1, 1, 0, keys.length, ...keys.flat()]).buffer) };
}

/** A LAS file written field by field from the ASPRS specification (formats 2 and 7). */
function writeLas(opts: { minor: 2 | 4; format: 2 | 7; points?: P[]; vlrs?: Vlr[]; evlrs?: Vlr[] }): Uint8Array {
  const pts = opts.points ?? POINTS, vlrs = opts.vlrs ?? [], evlrs = opts.evlrs ?? [];
  const headerSize = opts.minor === 4 ? 375 : 227, recLen = opts.format === 7 ? 36 : 26;
  const pointOffset = headerSize + vlrs.reduce((s, v) => s + 54 + v.data.length, 0);
  const evlrStart = pointOffset + recLen * pts.length;
  const size = evlrStart + evlrs.reduce((s, v) => s + 60 + v.data.length, 0);
  const bytes = new Uint8Array(size), dv = new DataView(bytes.buffer);
  bytes.set(ascii('LASF'), 0);
  dv.setUint16(6, opts.minor === 4 && vlrs.concat(evlrs).some((v) => v.recordId === 2112) ? 16 : 0, true);
  dv.setUint8(24, 1); dv.setUint8(25, opts.minor);
  bytes.set(ascii('worldframe test'), 26);
  dv.setUint16(94, headerSize, true); dv.setUint32(96, pointOffset, true); dv.setUint32(100, vlrs.length, true);
  dv.setUint8(104, opts.format); dv.setUint16(105, recLen, true);
  dv.setUint32(107, opts.format < 6 ? pts.length : 0, true);
  for (let c = 0; c < 3; c++) {
    dv.setFloat64(131 + 8 * c, SCALE[c], true); dv.setFloat64(155 + 8 * c, OFFSET[c], true);
    const v = pts.map((p) => [p.x, p.y, p.z][c]);
    dv.setFloat64(179 + 16 * c, Math.max(...v), true); dv.setFloat64(187 + 16 * c, Math.min(...v), true);
  }
  if (opts.minor === 4) {
    dv.setBigUint64(235, evlrs.length ? BigInt(evlrStart) : 0n, true); dv.setUint32(243, evlrs.length, true);
    dv.setBigUint64(247, BigInt(pts.length), true);
  }
  let at = headerSize;
  for (const v of vlrs) {
    bytes.set(ascii(v.userId), at + 2); dv.setUint16(at + 18, v.recordId, true); dv.setUint16(at + 20, v.data.length, true);
    bytes.set(v.data, at + 54);
    at += 54 + v.data.length;
  }
  pts.forEach((p, i) => {
    const o = pointOffset + i * recLen;
    [p.x, p.y, p.z].forEach((v, c) => dv.setInt32(o + 4 * c, Math.round((v - OFFSET[c]) / SCALE[c]), true));
    dv.setUint16(o + 12, p.intensity, true);
    if (opts.format === 2) {
      dv.setUint8(o + 14, 0x09); dv.setUint8(o + 15, p.cls | 0x80); // return 1 of 1; withheld flag set
      p.rgb.forEach((v, c) => dv.setUint16(o + 20 + 2 * c, v, true));
    } else {
      dv.setUint8(o + 14, 0x11); dv.setUint8(o + 15, 0x0f); dv.setUint8(o + 16, p.cls);
      dv.setFloat64(o + 22, 1e9 + i, true);
      p.rgb.forEach((v, c) => dv.setUint16(o + 30 + 2 * c, v, true));
    }
  });
  at = evlrStart;
  for (const v of evlrs) {
    bytes.set(ascii(v.userId), at + 2); dv.setUint16(at + 18, v.recordId, true); dv.setBigUint64(at + 20, BigInt(v.data.length), true);
    bytes.set(v.data, at + 60);
    at += 60 + v.data.length;
  }
  return bytes;
}

function field(cloud: PointCloud, i: number, name: string): number {
  const f = findField(cloud.fields, name)!;
  const dv = new DataView(cloud.data.buffer, cloud.data.byteOffset + i * cloud.pointStride);
  switch (f.type) {
    case 'float32': return dv.getFloat32(f.offset, true);
    case 'uint16': return dv.getUint16(f.offset, true);
    case 'uint8': return dv.getUint8(f.offset);
    default: return dv.getUint32(f.offset, true);
  }
}
const rel = (cloud: PointCloud, i: number) => ['x', 'y', 'z'].map((n) => field(cloud, i, n));

describe('LAS 1.2, point format 2, written by hand (through loaders.gl)', async () => {
  const las = await openPointCloudFile(writeLas({ minor: 2, format: 2, vlrs: [geoKeyVlr(3067)] }), 'helsinki.las');

  test('scale and offset applied, relative to the origin within 1 mm', () => {
    expect(las.format).toBe('las');
    expect(las.cloud.width).toBe(4);
    const origin = las.origin!;
    expect(origin).toEqual([(385100.001 + 386300.5) / 2, (6671800.999 + 6673000.25) / 2, (-3.5 + 44.001) / 2]);
    POINTS.forEach((p, i) => {
      const r = rel(las.cloud, i);
      expect(Math.abs(origin[0] + r[0] - p.x)).toBeLessThan(1e-3);
      expect(Math.abs(origin[1] + r[1] - p.y)).toBeLessThan(1e-3);
      expect(Math.abs(origin[2] + r[2] - p.z)).toBeLessThan(1e-3);
    });
  });

  test('intensity, classification (flags removed) and rgb (16-bit → 8-bit) are carried', () => {
    expect(las.cloud.fields.map((f) => `${f.name}:${f.type}@${f.offset}`)).toEqual(
      ['x:float32@0', 'y:float32@4', 'z:float32@8', 'intensity:uint16@12', 'classification:uint8@14', 'rgb:uint32@16']);
    expect(las.cloud.pointStride).toBe(20);
    POINTS.forEach((p, i) => {
      expect(field(las.cloud, i, 'intensity')).toBe(p.intensity);
      expect(field(las.cloud, i, 'classification')).toBe(p.cls);
      expect(field(las.cloud, i, 'rgb')).toBe(((p.rgb[0] >> 8) << 16) | ((p.rgb[1] >> 8) << 8) | (p.rgb[2] >> 8));
    });
    expect(analyzeCloudLayout(las.cloud, { colorField: 'rgb' }).path).toBe('fast');
  });

  test('the CRS comes from the GeoTIFF keys', () => {
    expect(las.crs).toMatchObject({ epsg: 3067, name: 'EPSG:3067 ETRS89 / TM35FIN(E,N)' });
    expect(las.warnings).toEqual([]);
  });

  test('loaders.gl and the direct record reader agree', async () => {
    const bytes = writeLas({ minor: 2, format: 2 });
    const h = parseLasHeader(bytes);
    const a = await decodeWithLoadersGl(bytes, h), b = readLasRecords(bytes, h);
    expect(a).toEqual(b);
  });
});

describe('LAS 1.4, point format 7, WKT CRS (read directly: loaders.gl stops at 1.3)', () => {
  test('the same points as the 1.2 file, byte for byte', async () => {
    const v12 = await openPointCloudFile(writeLas({ minor: 2, format: 2 }), 'a.las');
    const v14 = await openPointCloudFile(writeLas({ minor: 4, format: 7, vlrs: [wktVlr(TM35FIN_WKT)] }), 'b.las');
    expect(v14.cloud.data).toEqual(v12.cloud.data);
    expect(v14.origin).toEqual(v12.origin);
    expect(v14.crs).toMatchObject({ epsg: 3067, name: 'EPSG:3067 ETRS89 / TM35FIN(E,N)' });
  });

  test('WKT in an EVLR, a compound CRS with a vertical part, an unknown code handed to proj4', async () => {
    const compound = `COMPD_CS["TM35FIN + N2000",${TM35FIN_WKT.replace('AUTHORITY["EPSG","3067"]]', 'AUTHORITY["EPSG","99999"]]')},` +
      'VERT_CS["N2000 height",VERT_DATUM["Finnish Height System N2000",2005,AUTHORITY["EPSG","1030"]],UNIT["metre",1],AUTHORITY["EPSG","3900"]]]';
    const las = await openPointCloudFile(writeLas({ minor: 4, format: 7, evlrs: [wktVlr(compound)] }), 'c.las');
    expect(las.crs?.epsg).toBe(99999);
    expect(las.crs?.proj4.startsWith('PROJCS["ETRS89 / TM35FIN(E,N)"')).toBe(true);
    expect(las.warnings).toEqual(['heights are in vertical CRS "N2000 height"; they are used as heights above the WGS84 ellipsoid (no geoid model is applied)']);
    const placed = placeOnGlobe(las) as PlacedCloud;
    expect(placed.origin.lat).toBeCloseTo(60.17, 1);
  });
});

describe('refusals and files without a CRS', () => {
  test('truncated point records are refused, naming the byte counts', async () => {
    const bytes = writeLas({ minor: 2, format: 2 });
    await expect(openPointCloudFile(bytes.subarray(0, bytes.length - 5), 'cut.las')).rejects.toThrow(
      'cut.las: LAS point records are truncated: the file has 326 bytes; 4 records of 26 bytes from byte 227 need 331');
    await expect(openPointCloudFile(bytes.subarray(0, 100), 'tiny.las')).rejects.toThrow('tiny.las: LAS header is truncated: the file has 100 bytes, the header needs 227');
  });

  test('no CRS: a warning, and placement says why not', async () => {
    const las = await openPointCloudFile(writeLas({ minor: 2, format: 2 }), 'plain.las');
    expect(las.crs).toBeUndefined();
    expect(las.warnings).toEqual(['the file states no CRS (no WKT or GeoTIFF key VLR): set an origin to place it']);
    const p = placeOnGlobe(las);
    expect(p.ecefFromCloud).toBeUndefined();
    expect('reason' in p && p.reason).toMatch(/^plain\.las states no coordinate reference system/);
  });

  test('an EPSG code outside the table says how to register it', async () => {
    const las = await openPointCloudFile(writeLas({ minor: 2, format: 2, vlrs: [geoKeyVlr(2393)] }), 'kkj.las');
    expect(las.crs).toBeUndefined();
    expect(las.warnings[0]).toMatch(/EPSG:2393, which is not built in: register it with proj4\.defs/);
  });
});

describe('placement from EPSG:3067 (ETRS-TM35FIN) at the Helsinki control point', async () => {
  const las = await openPointCloudFile(writeLas({ minor: 4, format: 7, vlrs: [wktVlr(TM35FIN_WKT)] }), 'helsinki.las');
  const placed = placeOnGlobe(las) as PlacedCloud;
  // The reference, straight from proj4 with the projection's own parameters.
  const tm35fin = '+proj=tmerc +lat_0=0 +lon_0=27 +k=0.9996 +x_0=500000 +y_0=0 +ellps=GRS80 +units=m +no_defs';
  const geodetic = (p: P) => { const [lng, lat] = proj4(tm35fin, 'WGS84', [p.x, p.y]); return { lat, lng }; };

  test('the control point is about 60.17°N 24.94°E', () => {
    const g = geodetic(POINTS[0]);
    expect(g.lat).toBeGreaterThan(60.16); expect(g.lat).toBeLessThan(60.18);
    expect(g.lng).toBeGreaterThan(24.93); expect(g.lng).toBeLessThan(24.95);
    expect(placed.source).toBe('crs');
    expect(placed.origin.lat).toBeGreaterThan(60.16); expect(placed.origin.lat).toBeLessThan(60.18);
    expect(placed.origin.lng).toBeGreaterThan(24.93); expect(placed.origin.lng).toBeLessThan(24.95);
  });

  test('every point lands within 1 m of its geodetic position (the control point within 1 cm)', () => {
    POINTS.forEach((p, i) => {
      const g = geodetic(p);
      const want = geodeticToEcef(g.lat, g.lng, p.z);
      const got = transformPoint(new Float64Array(3), placed.ecefFromCloud, rel(las.cloud, i));
      const d = Math.hypot(got[0] - want[0], got[1] - want[1], got[2] - want[2]);
      expect(d).toBeLessThan(i === 0 ? 0.01 : 1);
      const back = ecefToGeodetic(got[0], got[1], got[2]);
      expect(Math.abs(back.height - p.z)).toBeLessThan(0.1);
    });
  });

  test('grid convergence and scale are those of TM35FIN at 24.94°E', () => {
    // γ ≈ (λ − λ0)·sin φ = (24.94 − 27)·sin 60.17° ≈ −1.79°; the grid scale k ≈ 0.9996·(1 + (E − 500 km)²/2R²)
    // ≈ 0.99976 grid metres per ground metre, so one cloud unit is 1/k ground metres.
    expect(placed.convergenceDeg!).toBeCloseTo(-1.79, 1);
    expect(placed.headingDeg).toBeCloseTo(90 + placed.convergenceDeg!, 6);
    expect(placed.metresPerUnit).toBeCloseTo(1 / 0.99976, 5);
    expect(placed.linearErrorM!).toBeGreaterThan(0);
    expect(placed.linearErrorM!).toBeLessThan(0.2);
  });
});
