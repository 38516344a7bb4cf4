// The coordinate reference system a LAS file states: an OGC WKT VLR (LAS 1.4; required with
// point formats 6–10) or GeoTIFF keys (GeoKeyDirectoryTag, LAS ≤ 1.3), both under the user id
// "LASF_Projection". An EPSG code resolves through the built-in table (epsg.ts) or anything
// registered with proj4.defs; a WKT with an unknown code goes to proj4 as text.

import proj4 from 'proj4';
import { epsgToProj4 } from './epsg.js';
import type { LasHeader, LasVlr } from './las-header.js';
import type { CloudCrs } from './point-cloud-file.js';
import { parseWkt, wktEpsg, wktName, wktParts } from './wkt.js';

const PROJECTION = 'LASF_Projection';
const GEOKEY_DIRECTORY = 34735;
const WKT_CRS = 2112;
const KEY = { model: 1024, geographic: 2048, projected: 3072, vertical: 4096 } as const;
const USER_DEFINED = 32767;

export interface LasCrs {
  crs?: CloudCrs;
  warnings: string[];
}

function byCode(code: number): CloudCrs | undefined {
  const known = epsgToProj4(code);
  if (known) return { proj4: known.proj4, name: `EPSG:${code} ${known.name}`, epsg: code };
  const registered = proj4.defs(`EPSG:${code}`);
  return registered ? { proj4: `EPSG:${code}`, name: `EPSG:${code}`, epsg: code } : undefined;
}

const unknownCode = (code: number, via: string) =>
  `${via} names EPSG:${code}, which is not built in: register it with proj4.defs('EPSG:${code}', …) or set an origin`;

/** GeoTIFF keys: id → value, for keys stored inline (TIFFTagLocation 0). */
function geoKeys(vlr: LasVlr): Map<number, number> {
  const dv = new DataView(vlr.data.buffer, vlr.data.byteOffset, vlr.data.byteLength);
  const keys = new Map<number, number>();
  if (vlr.data.byteLength < 8) return keys;
  const n = dv.getUint16(6, true);
  for (let k = 0; k < n && 8 + k * 8 + 8 <= vlr.data.byteLength; k++) {
    const at = 8 + k * 8;
    if (dv.getUint16(at + 2, true) === 0) keys.set(dv.getUint16(at, true), dv.getUint16(at + 6, true));
  }
  return keys;
}

function fromGeoKeys(vlr: LasVlr, warnings: string[]): CloudCrs | undefined {
  const keys = geoKeys(vlr);
  const vertical = keys.get(KEY.vertical);
  if (vertical !== undefined && vertical !== 0) {
    warnings.push(`heights are in vertical CRS EPSG:${vertical}; they are used as heights above the WGS84 ellipsoid (no geoid model is applied)`);
  }
  const code = keys.get(KEY.projected) ?? (keys.get(KEY.model) === 2 ? keys.get(KEY.geographic) : undefined);
  if (code === undefined) {
    warnings.push('the GeoTIFF keys give no projected or geographic CRS code');
    return undefined;
  }
  if (code === USER_DEFINED) {
    warnings.push('the GeoTIFF keys define a user-defined CRS (32767), whose parameters are not read: set an origin');
    return undefined;
  }
  const crs = byCode(code);
  if (!crs) warnings.push(unknownCode(code, 'the GeoTIFF keys'));
  return crs;
}

function fromWkt(vlr: LasVlr, warnings: string[]): CloudCrs | undefined {
  const end = vlr.data.indexOf(0);
  const text = new TextDecoder().decode(end < 0 ? vlr.data : vlr.data.subarray(0, end)).trim();
  let parts: ReturnType<typeof wktParts>;
  try {
    parts = wktParts(parseWkt(text));
  } catch (e) {
    warnings.push(`the CRS WKT could not be parsed: ${(e as Error).message}`);
    return undefined;
  }
  if (parts.vertical) {
    warnings.push(`heights are in vertical CRS "${wktName(parts.vertical)}"; they are used as heights above the WGS84 ellipsoid (no geoid model is applied)`);
  }
  const h = parts.horizontal;
  if (!h) {
    warnings.push('the CRS WKT has no horizontal (projected or geographic) part');
    return undefined;
  }
  const name = wktName(h), code = wktEpsg(h);
  const known = code !== undefined ? byCode(code) : undefined;
  if (known) return { ...known, name: `EPSG:${code} ${name}` };
  const def = text.slice(h.start, h.end);
  try {
    proj4(def, 'WGS84');
  } catch (e) {
    warnings.push(`the CRS WKT "${name}" could not be read by proj4 (${(e as Error).message || String(e)})` +
      (code !== undefined ? `; ${unknownCode(code, 'it')}` : ''));
    return undefined;
  }
  return { proj4: def, name, ...(code !== undefined && { epsg: code }) };
}

/** The file's CRS, preferring WKT over GeoTIFF keys (LAS 1.4: WKT is authoritative). */
export function lasCrs(header: LasHeader): LasCrs {
  const warnings: string[] = [];
  const find = (id: number) => header.vlrs.find((v) => v.userId === PROJECTION && v.recordId === id);
  const wkt = find(WKT_CRS), keys = find(GEOKEY_DIRECTORY);
  let crs = wkt ? fromWkt(wkt, warnings) : undefined;
  if (!crs && keys) crs = fromGeoKeys(keys, warnings);
  else if (crs && keys) {
    const other = fromGeoKeys(keys, []);
    if (other?.epsg !== undefined && other.epsg !== crs.epsg) {
      warnings.push(`the WKT (${crs.name}) and the GeoTIFF keys (${other.name}) disagree; the WKT is used`);
    }
  }
  if (!wkt && !keys) warnings.push('the file states no CRS (no WKT or GeoTIFF key VLR): set an origin to place it');
  return { crs, warnings };
}
