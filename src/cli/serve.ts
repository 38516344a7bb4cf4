// Tiny static HTTP server for the built viewer and the developer data folders.
//
// node:http only. Serves files under `root` and under each mount, nothing else:
// suspicious raw paths are refused before any file-system access, and every
// resolved file is re-checked with fs.realpath so symlinks cannot escape.
// Supports GET/HEAD and single HTTP byte ranges (MCAP-over-URL reads ranges).
// Logs nothing but unexpected errors.

import http from 'node:http';
import type { AddressInfo } from 'node:net';
import { createReadStream, promises as fsp } from 'node:fs';
import type { Stats } from 'node:fs';
import path from 'node:path';

export interface ServerOptions {
  /** Directory of the built app (served at `/`). */
  root: string;
  /** URL prefix (e.g. `/data/`) → absolute folder. */
  mounts?: Record<string, string>;
  /** Interface to bind; 127.0.0.1 unless told otherwise. */
  host?: string;
  /** Port; 0 picks an ephemeral one. */
  port?: number;
}

export interface RunningServer {
  url: string;
  port: number;
  /** The address actually bound (e.g. 127.0.0.1). */
  address: string;
  close(): Promise<void>;
}

export const CONTENT_TYPES: Readonly<Record<string, string>> = {
  '.html': 'text/html; charset=utf-8',
  '.htm': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/plain; charset=utf-8',
  '.xml': 'application/xml; charset=utf-8',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.webp': 'image/webp',
  '.ktx2': 'image/ktx2',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.wasm': 'application/wasm',
  '.glb': 'model/gltf-binary',
  '.gltf': 'model/gltf+json',
  '.b3dm': 'application/octet-stream',
  '.i3dm': 'application/octet-stream',
  '.pnts': 'application/octet-stream',
  '.cmpt': 'application/octet-stream',
  '.subtree': 'application/octet-stream',
  '.bin': 'application/octet-stream',
  '.mcap': 'application/octet-stream',
  '.urdf': 'application/xml; charset=utf-8',
  '.stl': 'model/stl',
  '.dae': 'model/vnd.collada+xml',
  '.pcd': 'application/octet-stream',
  '.pbf': 'application/octet-stream',
};

export function contentTypeFor(file: string): string {
  return CONTENT_TYPES[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
}

const COMMON_HEADERS: Readonly<Record<string, string>> = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
  'Cross-Origin-Resource-Policy': 'same-origin',
  'Cache-Control': 'no-cache',
  'X-Content-Type-Options': 'nosniff',
};

class HttpError extends Error {
  constructor(
    readonly status: number,
    message: string,
  ) {
    super(message);
  }
}

interface Mount {
  prefix: string; // starts and ends with '/'
  dir: string; // realpath of the folder
}

/** True when `child` is `parent` or lies inside it (both absolute, normalised). */
function isInside(parent: string, child: string): boolean {
  const rel = path.relative(parent, child);
  return rel === '' || (!rel.startsWith('..') && !path.isAbsolute(rel));
}

// Raw-path checks, done before decoding: traversal segments, encoded separators
// or dots, backslashes, NULs (raw or encoded) and control characters.
const BAD_RAW = /%2f|%5c|%2e|%00|\\|\0/i;
// eslint-disable-next-line no-control-regex
const CONTROL = /[\u0000-\u001f\u007f]/;

/**
 * Checks a raw request path and returns its decoded form, or throws an HttpError.
 * Exported for tests.
 */
export function checkRawPath(rawPath: string): string {
  if (!rawPath.startsWith('/')) throw new HttpError(400, 'path must start with /');
  if (BAD_RAW.test(rawPath)) throw new HttpError(400, 'forbidden characters in path');
  if (rawPath.startsWith('//')) throw new HttpError(400, 'absolute-looking path');
  const rawSegments = rawPath.split('/');
  if (rawSegments.some((s) => s === '..' || s === '.')) throw new HttpError(400, 'dot segment in path');
  let decoded: string;
  try {
    decoded = decodeURIComponent(rawPath);
  } catch {
    throw new HttpError(400, 'malformed percent-encoding');
  }
  if (decoded.includes('\\') || CONTROL.test(decoded)) throw new HttpError(400, 'forbidden characters in path');
  const segments = decoded.split('/');
  if (segments.some((s) => s === '..' || s === '.')) throw new HttpError(400, 'dot segment in path');
  // Empty segments other than the leading one and a trailing slash ("/a//b").
  if (segments.slice(1, -1).some((s) => s === '')) throw new HttpError(400, 'empty segment in path');
  return decoded;
}

/** Rejects a path-after-prefix that looks absolute on any OS (`/x`, `C:/x`, `C:x`). */
function checkRelative(rel: string): void {
  if (rel.startsWith('/') || rel.startsWith('\\') || /^[a-zA-Z]:/.test(rel) || path.isAbsolute(rel)) {
    throw new HttpError(400, 'absolute-looking path');
  }
  // A drive letter on any segment ("/data/C:/x" after a mount) is suspicious too.
  if (rel.split('/').some((s) => /^[a-zA-Z]:$/.test(s))) throw new HttpError(400, 'absolute-looking path');
}

interface ByteRange {
  start: number;
  end: number; // inclusive
}

/**
 * Parses a Range header for a file of `size` bytes.
 * Returns a range, 'unsatisfiable' (→ 416) or null (ignore the header, serve the whole file).
 */
export function parseRange(header: string | undefined, size: number): ByteRange | 'unsatisfiable' | null {
  if (!header) return null;
  const m = /^\s*bytes\s*=\s*(\d*)\s*-\s*(\d*)\s*$/i.exec(header);
  if (!m) return null; // multiple ranges or other units: serve the whole file (RFC 9110 allows this)
  const [, a, b] = m;
  if (a === '' && b === '') return null;
  if (a === '') {
    const suffix = Number(b);
    if (suffix === 0 || size === 0) return 'unsatisfiable';
    return { start: Math.max(0, size - suffix), end: size - 1 };
  }
  const start = Number(a);
  let end = b === '' ? size - 1 : Number(b);
  if (b !== '' && end < start) return null; // invalid range spec: ignore
  if (start >= size) return 'unsatisfiable';
  if (end >= size) end = size - 1;
  return { start, end };
}

function etagOf(st: Stats): string {
  return `W/"${st.size.toString(16)}-${Math.floor(st.mtimeMs).toString(16)}"`;
}

function sendError(res: http.ServerResponse, status: number, extra: Record<string, string> = {}): void {
  if (res.headersSent) {
    res.destroy();
    return;
  }
  const body = `${status} ${http.STATUS_CODES[status] ?? ''}\n`;
  res.writeHead(status, {
    ...COMMON_HEADERS,
    'Content-Type': 'text/plain; charset=utf-8',
    'Content-Length': Buffer.byteLength(body),
    ...extra,
  });
  res.end(res.req.method === 'HEAD' ? undefined : body);
}

async function realpathInside(base: string, file: string): Promise<string> {
  let real: string;
  try {
    real = await fsp.realpath(file);
  } catch (e) {
    const code = (e as NodeJS.ErrnoException).code;
    if (code === 'ENOENT' || code === 'ENOTDIR' || code === 'ELOOP' || code === 'ENAMETOOLONG') {
      throw new HttpError(404, 'not found');
    }
    throw e;
  }
  if (!isInside(base, real)) throw new HttpError(403, 'outside the served folder');
  return real;
}

/** Maps a checked, decoded URL path to a real file path inside root or a mount. */
async function resolveFile(decoded: string, rootDir: string, mounts: Mount[]): Promise<{ file: string; st: Stats }> {
  let base = rootDir;
  let rel = decoded.slice(1);
  for (const m of mounts) {
    if (decoded.startsWith(m.prefix)) {
      base = m.dir;
      rel = decoded.slice(m.prefix.length);
      break;
    }
  }
  checkRelative(rel);
  const candidate = path.resolve(base, rel);
  if (!isInside(base, candidate)) throw new HttpError(403, 'outside the served folder');
  let file = await realpathInside(base, candidate);
  let st = await fsp.stat(file);
  if (st.isDirectory()) {
    file = await realpathInside(base, path.join(file, 'index.html'));
    st = await fsp.stat(file);
  }
  if (!st.isFile()) throw new HttpError(404, 'not a file');
  return { file, st };
}

async function handle(req: http.IncomingMessage, res: http.ServerResponse, rootDir: string, mounts: Mount[]) {
  const method = req.method ?? '';
  if (method !== 'GET' && method !== 'HEAD') {
    sendError(res, 405, { Allow: 'GET, HEAD' });
    return;
  }
  const rawUrl = req.url ?? '';
  const cut = rawUrl.search(/[?#]/);
  const rawPath = cut === -1 ? rawUrl : rawUrl.slice(0, cut);
  const decoded = checkRawPath(rawPath);
  const { file, st } = await resolveFile(decoded, rootDir, mounts);

  const etag = etagOf(st);
  const headers: Record<string, string | number> = {
    ...COMMON_HEADERS,
    'Content-Type': contentTypeFor(file),
    'Accept-Ranges': 'bytes',
    'Last-Modified': st.mtime.toUTCString(),
    ETag: etag,
  };

  const inm = req.headers['if-none-match'];
  if (inm && inm.split(',').some((t) => t.trim() === etag || t.trim() === '*')) {
    res.writeHead(304, headers);
    res.end();
    return;
  }

  const size = st.size;
  let rangeHeader = req.headers.range;
  const ifRange = req.headers['if-range'];
  if (rangeHeader && ifRange && ifRange !== etag && ifRange !== headers['Last-Modified']) rangeHeader = undefined;
  const range = parseRange(rangeHeader, size);
  if (range === 'unsatisfiable') {
    sendError(res, 416, { 'Content-Range': `bytes */${size}`, 'Accept-Ranges': 'bytes' });
    return;
  }

  let status = 200;
  let start = 0;
  let end = size - 1;
  if (range) {
    status = 206;
    ({ start, end } = range);
    headers['Content-Range'] = `bytes ${start}-${end}/${size}`;
  }
  const length = size === 0 ? 0 : end - start + 1;
  headers['Content-Length'] = length;

  if (method === 'HEAD' || length === 0) {
    res.writeHead(status, headers);
    res.end();
    return;
  }
  await new Promise<void>((resolve) => {
    const stream = createReadStream(file, { start, end });
    stream.once('open', () => res.writeHead(status, headers));
    stream.once('error', (err) => {
      if (!res.headersSent) sendError(res, 500);
      else res.destroy();
      console.error(`[serve] error reading ${file}:`, err);
      resolve();
    });
    stream.once('end', resolve);
    res.once('close', () => {
      stream.destroy();
      resolve();
    });
    stream.pipe(res);
  });
}

function normalisePrefix(prefix: string): string {
  let p = prefix.trim();
  if (!p.startsWith('/')) p = '/' + p;
  if (!p.endsWith('/')) p += '/';
  // The prefix itself must be a clean path.
  checkRawPath(p);
  if (p === '/') throw new Error('a mount prefix cannot be "/" (that is the root)');
  return p;
}

async function realDir(dir: string, what: string): Promise<string> {
  let real: string;
  try {
    real = await fsp.realpath(path.resolve(dir));
  } catch {
    throw new Error(`${what} does not exist: ${dir}`);
  }
  const st = await fsp.stat(real);
  if (!st.isDirectory()) throw new Error(`${what} is not a directory: ${dir}`);
  return real;
}

export async function startServer(options: ServerOptions): Promise<RunningServer> {
  const host = options.host ?? '127.0.0.1';
  const port = options.port ?? 0;
  const rootDir = await realDir(options.root, 'root folder');
  const mounts: Mount[] = [];
  for (const [prefix, dir] of Object.entries(options.mounts ?? {})) {
    mounts.push({ prefix: normalisePrefix(prefix), dir: await realDir(dir, `mount ${prefix}`) });
  }
  mounts.sort((a, b) => b.prefix.length - a.prefix.length); // longest prefix wins

  const server = http.createServer((req, res) => {
    handle(req, res, rootDir, mounts).catch((err: unknown) => {
      if (err instanceof HttpError) {
        sendError(res, err.status);
      } else {
        console.error('[serve] unexpected error:', err);
        sendError(res, 500);
      }
    });
  });
  server.on('clientError', (_err, socket) => {
    if (socket.writable) socket.end('HTTP/1.1 400 Bad Request\r\nConnection: close\r\nContent-Length: 0\r\n\r\n');
    else socket.destroy();
  });

  await new Promise<void>((resolve, reject) => {
    const onError = (err: Error) => reject(err);
    server.once('error', onError);
    server.listen(port, host, () => {
      server.off('error', onError);
      resolve();
    });
  });
  server.on('error', (err) => console.error('[serve] server error:', err));

  const addr = server.address() as AddressInfo;
  const urlHost = addr.family === 'IPv6' || addr.address.includes(':') ? `[${addr.address}]` : addr.address;
  let closed: Promise<void> | undefined;
  return {
    url: `http://${urlHost}:${addr.port}/`,
    port: addr.port,
    address: addr.address,
    close() {
      closed ??= new Promise<void>((resolve, reject) => {
        server.close((err) => (err ? reject(err) : resolve()));
        server.closeAllConnections();
      });
      return closed;
    },
  };
}
