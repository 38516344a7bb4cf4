// The static server must serve root + mounts only, refuse traversal in every spelling,
// and speak enough HTTP (types, HEAD, ranges) for the viewer and MCAP-over-URL.
// Requests are written raw over TCP: fetch/URL would normalise "..", "%2e" and "\" away.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { mkdtemp, mkdir, rm, symlink, writeFile } from 'node:fs/promises';
import { startServer } from '../../src/cli/serve';
import type { RunningServer } from '../../src/cli/serve';
import { parseServeArgs, startServerWithFallback } from '../../src/cli/serve-options';

const SECRET = 'TOP-SECRET-do-not-serve-7f3a';

interface RawResponse {
  status: number;
  headers: Record<string, string>;
  body: Buffer;
}

/** Sends one request exactly as written (no normalisation) and reads until the server closes. */
function rawRequest(port: number, rawPath: string, method = 'GET', extraHeaders: Record<string, string> = {}): Promise<RawResponse> {
  return new Promise((resolve, reject) => {
    const socket = net.connect(port, '127.0.0.1');
    const chunks: Buffer[] = [];
    socket.setTimeout(5000, () => socket.destroy(new Error(`timeout on ${method} ${rawPath}`)));
    socket.on('data', (c) => chunks.push(c));
    socket.on('error', reject);
    socket.on('close', () => {
      const all = Buffer.concat(chunks);
      const sep = all.indexOf('\r\n\r\n');
      if (sep < 0) {
        reject(new Error(`no HTTP response for ${method} ${JSON.stringify(rawPath)}: ${JSON.stringify(all.toString('latin1'))}`));
        return;
      }
      const [statusLine, ...lines] = all.subarray(0, sep).toString('latin1').split('\r\n');
      const headers: Record<string, string> = {};
      for (const l of lines) {
        const i = l.indexOf(':');
        headers[l.slice(0, i).trim().toLowerCase()] = l.slice(i + 1).trim();
      }
      resolve({ status: Number(statusLine.split(' ')[1]), headers, body: all.subarray(sep + 4) });
    });
    const head = Object.entries({ Host: `127.0.0.1:${port}`, Connection: 'close', ...extraHeaders })
      .map(([k, v]) => `${k}: ${v}\r\n`)
      .join('');
    socket.write(Buffer.from(`${method} ${rawPath} HTTP/1.1\r\n${head}\r\n`, 'latin1'));
  });
}

let base: string;
let server: RunningServer;
const appJs = 'export const hello = "world";\n';
const mcapBytes = Buffer.from([0x89, 0x4d, 0x43, 0x41, 0x50, 0x30, 0x0d, 0x0a, 1, 2, 3, 4, 5, 6, 7, 8]);

beforeAll(async () => {
  base = await mkdtemp(path.join(os.tmpdir(), 'wf-serve-'));
  const root = path.join(base, 'root');
  const data = path.join(base, 'data');
  await mkdir(path.join(root, 'a', 'b'), { recursive: true });
  await mkdir(path.join(root, 'assets'), { recursive: true });
  await mkdir(path.join(data, 'mcap'), { recursive: true });
  await writeFile(path.join(base, 'secret'), SECRET);
  await writeFile(path.join(root, 'index.html'), '<!doctype html><title>Worldframe</title>');
  await writeFile(path.join(root, 'assets', 'app.js'), appJs);
  await writeFile(path.join(root, 'assets', 'style.css'), 'body{}');
  await writeFile(path.join(root, 'assets', 'mod.wasm'), Buffer.from([0, 0x61, 0x73, 0x6d]));
  await writeFile(path.join(root, 'assets', 'blob.xyz'), 'x');
  await writeFile(path.join(root, 'a', 'b', 'index.html'), '<p>nested</p>');
  await writeFile(path.join(data, 'mcap', 'demo.mcap'), mcapBytes);
  await writeFile(path.join(data, 'tileset.json'), '{"asset":{"version":"1.1"}}');
  await writeFile(path.join(data, 'robot.urdf'), '<robot name="r"/>');
  await writeFile(path.join(data, 'empty.bin'), Buffer.alloc(0));
  // Symlinks inside the served folders that point outside them.
  await symlink(path.join(base, 'secret'), path.join(root, 'link-to-secret'));
  await symlink(base, path.join(root, 'link-to-base'), 'dir');
  await symlink(path.join(base, 'secret'), path.join(data, 'secret.mcap'));
  // A symlink that stays inside the root is fine.
  await symlink(path.join(root, 'assets', 'app.js'), path.join(root, 'alias.js'));
  server = await startServer({ root, mounts: { '/data/': data }, port: 0 });
});

afterAll(async () => {
  await server?.close();
  if (base) await rm(base, { recursive: true, force: true });
});

describe('startServer', () => {
  it('binds 127.0.0.1 on an ephemeral port by default', async () => {
    expect(server.address).toBe('127.0.0.1');
    expect(server.port).toBeGreaterThan(0);
    expect(server.url).toBe(`http://127.0.0.1:${server.port}/`);
    // Not reachable on any other interface address of this machine.
    const others = Object.values(os.networkInterfaces())
      .flat()
      .filter((i): i is os.NetworkInterfaceInfo => !!i && i.family === 'IPv4' && !i.internal);
    for (const iface of others) {
      const err = await new Promise<NodeJS.ErrnoException | null>((resolve) => {
        const s = net.connect(server.port, iface.address);
        s.setTimeout(2000, () => {
          s.destroy();
          resolve({ code: 'ETIMEDOUT' } as NodeJS.ErrnoException);
        });
        s.once('connect', () => {
          s.destroy();
          resolve(null);
        });
        s.once('error', resolve);
      });
      expect(err, `server reachable on ${iface.address}`).not.toBeNull();
    }
  });

  it('serves index.html at / and files with the right Content-Type', async () => {
    const cases: [string, string, string | Buffer][] = [
      ['/', 'text/html', '<!doctype html><title>Worldframe</title>'],
      ['/index.html', 'text/html', '<!doctype html><title>Worldframe</title>'],
      ['/assets/app.js', 'text/javascript', appJs],
      ['/assets/app.js?v=123#x', 'text/javascript', appJs],
      ['/assets/style.css', 'text/css', 'body{}'],
      ['/assets/mod.wasm', 'application/wasm', Buffer.from([0, 0x61, 0x73, 0x6d])],
      ['/assets/blob.xyz', 'application/octet-stream', 'x'],
      ['/a/b/', 'text/html', '<p>nested</p>'],
      ['/alias.js', 'text/javascript', appJs],
      ['/data/mcap/demo.mcap', 'application/octet-stream', mcapBytes],
      ['/data/tileset.json', 'application/json', '{"asset":{"version":"1.1"}}'],
      ['/data/robot.urdf', 'application/xml', '<robot name="r"/>'],
      ['/data/empty.bin', 'application/octet-stream', ''],
    ];
    for (const [p, type, body] of cases) {
      const r = await rawRequest(server.port, p);
      expect(r.status, p).toBe(200);
      expect(r.headers['content-type'], p).toMatch(new RegExp(`^${type.replace('+', '\\+')}`));
      expect(r.body.equals(Buffer.from(body)), p).toBe(true);
      expect(r.headers['content-length'], p).toBe(String(Buffer.from(body).length));
    }
  });

  it('sends the isolation and caching headers', async () => {
    const r = await rawRequest(server.port, '/');
    expect(r.headers['cross-origin-opener-policy']).toBe('same-origin');
    expect(r.headers['cross-origin-embedder-policy']).toBe('require-corp');
    expect(r.headers['cross-origin-resource-policy']).toBe('same-origin');
    expect(r.headers['cache-control']).toBe('no-cache');
    expect(r.headers['accept-ranges']).toBe('bytes');
    const missing = await rawRequest(server.port, '/nope.js');
    expect(missing.status).toBe(404);
    expect(missing.headers['cross-origin-opener-policy']).toBe('same-origin');
  });

  const attacks = [
    '/../secret',
    '/a/../../secret',
    '/%2e%2e/secret',
    '/%2E%2E%2Fsecret',
    '/..%2fsecret',
    '/..%5csecret',
    '/..\\secret',
    '/a/..\\..\\secret',
    '//etc/passwd',
    '///etc/passwd',
    '/data/../secret',
    '/data/../../secret',
    '/data//etc/passwd',
    '/data/%2e%2e/secret',
    '/C:/Windows/win.ini',
    '/data/C:/Windows/win.ini',
    '/./secret',
    '/a/./../secret',
    '/secret%00.html',
    '/secret\u0000.html',
    '/%252e%252e/secret',
    '/link-to-secret',
    '/link-to-base/secret',
    '/data/secret.mcap',
    'http://127.0.0.1/../secret',
    '*',
  ];
  it.each(attacks)('refuses %j without leaking the file', async (p) => {
    const r = await rawRequest(server.port, p);
    expect([400, 403, 404]).toContain(r.status);
    expect(r.body.toString('latin1')).not.toContain(SECRET);
    expect(r.body.toString('latin1')).not.toContain('root:');
  });

  it('refuses traversal on HEAD too', async () => {
    const r = await rawRequest(server.port, '/../secret', 'HEAD');
    expect([400, 403, 404]).toContain(r.status);
    expect(r.body.length).toBe(0);
  });

  it.each(['POST', 'PUT', 'DELETE', 'OPTIONS', 'PATCH'])('answers %s with 405', async (method) => {
    const r = await rawRequest(server.port, '/index.html', method, { 'Content-Length': '0' });
    expect(r.status).toBe(405);
    expect(r.headers['allow']).toBe('GET, HEAD');
  });

  it('answers HEAD with headers and no body', async () => {
    const r = await rawRequest(server.port, '/data/mcap/demo.mcap', 'HEAD');
    expect(r.status).toBe(200);
    expect(r.headers['content-length']).toBe(String(mcapBytes.length));
    expect(r.headers['content-type']).toBe('application/octet-stream');
    expect(r.body.length).toBe(0);
  });

  it('serves single byte ranges with 206', async () => {
    const r = await rawRequest(server.port, '/data/mcap/demo.mcap', 'GET', { Range: 'bytes=0-3' });
    expect(r.status).toBe(206);
    expect(r.headers['content-range']).toBe(`bytes 0-3/${mcapBytes.length}`);
    expect(r.headers['content-length']).toBe('4');
    expect(r.body.equals(mcapBytes.subarray(0, 4))).toBe(true);

    const tail = await rawRequest(server.port, '/data/mcap/demo.mcap', 'GET', { Range: 'bytes=-4' });
    expect(tail.status).toBe(206);
    expect(tail.body.equals(mcapBytes.subarray(-4))).toBe(true);

    const open = await rawRequest(server.port, '/data/mcap/demo.mcap', 'GET', { Range: 'bytes=10-' });
    expect(open.status).toBe(206);
    expect(open.headers['content-range']).toBe(`bytes 10-15/16`);
    expect(open.body.equals(mcapBytes.subarray(10))).toBe(true);

    const clipped = await rawRequest(server.port, '/data/mcap/demo.mcap', 'GET', { Range: 'bytes=12-1000' });
    expect(clipped.status).toBe(206);
    expect(clipped.body.equals(mcapBytes.subarray(12))).toBe(true);

    const head = await rawRequest(server.port, '/data/mcap/demo.mcap', 'HEAD', { Range: 'bytes=0-3' });
    expect(head.status).toBe(206);
    expect(head.headers['content-length']).toBe('4');
    expect(head.body.length).toBe(0);
  });

  it('answers unsatisfiable ranges with 416', async () => {
    const r = await rawRequest(server.port, '/data/mcap/demo.mcap', 'GET', { Range: 'bytes=999999-' });
    expect(r.status).toBe(416);
    expect(r.headers['content-range']).toBe(`bytes */${mcapBytes.length}`);
    const empty = await rawRequest(server.port, '/data/empty.bin', 'GET', { Range: 'bytes=0-0' });
    expect(empty.status).toBe(416);
  });

  it('ignores multi-range and malformed Range headers (serves the whole file)', async () => {
    for (const range of ['bytes=0-1,4-5', 'items=0-3', 'bytes=5-2']) {
      const r = await rawRequest(server.port, '/data/mcap/demo.mcap', 'GET', { Range: range });
      expect(r.status, range).toBe(200);
      expect(r.body.equals(mcapBytes), range).toBe(true);
    }
  });
});

describe('serve CLI options', () => {
  it('defaults to <repo>/dist, 127.0.0.1:5173 and mounts ../shared/data when present', () => {
    const repo = path.join(base, 'repo');
    const o = parseServeArgs([], {}, '/somewhere', repo);
    expect(o.root).toBe(path.join(repo, 'dist'));
    expect(o.host).toBe('127.0.0.1');
    expect(o.port).toBe(5173);
    // <base>/shared/data does not exist; the generated demo tilesets are always mounted.
    expect(o.mounts).toEqual({ '/demo-tiles/': path.join(repo, 'assets', 'generated') });
  });

  it('parses --root --data --host --port and PORT', () => {
    const o = parseServeArgs(['--root', 'out', '--data=/d', '--host', '0.0.0.0'], { PORT: '8080' }, '/w', '/repo');
    expect(o).toEqual({ root: '/w/out', mounts: { '/demo-tiles/': '/repo/assets/generated', '/data/': '/d' }, host: '0.0.0.0', port: 8080 });
    expect(parseServeArgs(['--port', '9000'], { PORT: '8080' }, '/w', '/repo').port).toBe(9000);
    expect(() => parseServeArgs(['--bogus'], {}, '/w', '/repo')).toThrow(/unknown argument/);
    expect(() => parseServeArgs(['--port', 'x'], {}, '/w', '/repo')).toThrow(/port/);
  });

  it('falls back to an ephemeral port when the port is busy', async () => {
    const other = await startServerWithFallback({ root: path.join(base, 'root'), port: server.port });
    try {
      expect(other.fellBack).toBe(true);
      expect(other.port).not.toBe(server.port);
      expect((await rawRequest(other.port, '/')).status).toBe(200);
    } finally {
      await other.close();
    }
  });
});
