// Opening a point-cloud file (bytes, a dropped File/Blob, or a URL) as a canonical cloud:
// the format is told by its magic bytes (the extension only breaks no ties and names the
// format it should have been), then PCD, PLY or LAS/LAZ is decoded, and one scan over the
// points fills in their box and whether the cloud is dense. Every failure is an Error whose
// message starts with the file's name and says what is wrong.

import { scanCloud } from './cloud-scan.js';
import { readLas } from './las-reader.js';
import { looksLikeLas } from './las-header.js';
import { looksLikePcd } from './pcd-header.js';
import { readPcd } from './pcd-reader.js';
import { count, type DecodedFile, type PointCloudFile, type PointCloudFormat } from './point-cloud-file.js';
import { looksLikePly, readPly } from './ply-reader.js';

export type PointCloudInput = ArrayBuffer | Uint8Array | Blob | URL | string;

/** Extensions this opener reads (LAZ is told from LAS by the header, not the name). */
export const POINT_CLOUD_EXTENSIONS = ['pcd', 'ply', 'las', 'laz'] as const;

function extension(name: string): string {
  const m = /\.([A-Za-z0-9]+)$/.exec(name.split(/[?#]/)[0]);
  return m ? m[1].toLowerCase() : '';
}

function nameOf(input: PointCloudInput): string {
  if (typeof input === 'string' || input instanceof URL) {
    const path = String(input).split(/[?#]/)[0].replace(/\/+$/, '');
    const last = path.slice(path.lastIndexOf('/') + 1);
    try { return decodeURIComponent(last) || String(input); } catch { return last; }
  }
  if (typeof Blob !== 'undefined' && input instanceof Blob && 'name' in input && typeof input.name === 'string') return input.name;
  return 'point cloud';
}

async function bytesOf(input: PointCloudInput): Promise<Uint8Array> {
  if (input instanceof Uint8Array) return input;
  if (input instanceof ArrayBuffer) return new Uint8Array(input);
  if (typeof input === 'string' || input instanceof URL) {
    let res: Response;
    try {
      res = await fetch(input);
    } catch (e) {
      throw new Error(`could not fetch ${String(input)}: ${(e as Error).message}`);
    }
    if (!res.ok) throw new Error(`fetching ${String(input)} answered HTTP ${res.status}${res.statusText ? ` ${res.statusText}` : ''}`);
    return new Uint8Array(await res.arrayBuffer());
  }
  return new Uint8Array(await input.arrayBuffer());
}

function printable(bytes: Uint8Array): string {
  return Array.from(bytes.subarray(0, 16), (b) => (b >= 32 && b < 127 ? String.fromCharCode(b) : '.')).join('');
}

type Family = 'pcd' | 'ply' | 'las';

function sniff(bytes: Uint8Array): Family | undefined {
  if (looksLikeLas(bytes)) return 'las';
  if (looksLikePly(bytes)) return 'ply';
  if (looksLikePcd(bytes)) return 'pcd';
  return undefined;
}

async function decode(family: Family, bytes: Uint8Array, name: string): Promise<{ format: PointCloudFormat; decoded: DecodedFile }> {
  if (family === 'pcd') return { format: 'pcd', decoded: readPcd(bytes, name) };
  if (family === 'ply') return { format: 'ply', decoded: await readPly(bytes, name) };
  const { compressed, ...decoded } = await readLas(bytes, name);
  return { format: compressed ? 'laz' : 'las', decoded };
}

/**
 * Opens a PCD, PLY, LAS or LAZ file. `name` (default: the File's or URL's name) labels errors
 * and warnings and becomes the cloud's frameId.
 */
export async function openPointCloudFile(input: PointCloudInput, name?: string): Promise<PointCloudFile> {
  const label = name ?? nameOf(input);
  try {
    const bytes = await bytesOf(input);
    if (bytes.length === 0) throw new Error('the file is empty');
    const ext = extension(label);
    const family = sniff(bytes) ?? (ext === 'pcd' ? 'pcd' : undefined);
    if (!family) {
      const expected = (POINT_CLOUD_EXTENSIONS as readonly string[]).includes(ext) ? `a ${ext.toUpperCase()} file` : 'PCD, PLY, LAS or LAZ';
      throw new Error(`unknown point-cloud format: expected ${expected}, but the file starts "${printable(bytes)}"`);
    }
    const { format, decoded } = await decode(family, bytes, label);
    const warnings = [...decoded.warnings];
    const named = ext === 'laz' || ext === 'las' ? 'las' : ext;
    if ((POINT_CLOUD_EXTENSIONS as readonly string[]).includes(ext) && named !== family) {
      warnings.unshift(`named .${ext} but the content is ${format.toUpperCase()}`);
    }
    const scan = scanCloud(decoded.cloud);
    decoded.cloud.isDense = scan.nonFinite === 0;
    const total = decoded.cloud.width * decoded.cloud.height;
    if (scan.nonFinite) warnings.push(`${count(scan.nonFinite)} of ${count(total)} points have a non-finite x, y or z (not drawn)`);
    if (scan.atOrigin && !decoded.origin) {
      warnings.push(`${count(scan.atOrigin)} of ${count(total)} points are exactly (0, 0, 0), which organised scans use for "no return"`);
    }
    return { name: label, format, ...decoded, ...(scan.bounds && { bounds: scan.bounds }), warnings };
  } catch (e) {
    throw new Error(`${label}: ${(e as Error).message || String(e)}`, { cause: e });
  }
}
