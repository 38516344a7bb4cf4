import { mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { once } from 'node:events';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { ServerCapability, type IWebSocket } from '@foxglove/ws-protocol';
import { FoxgloveServer } from '../../src/sources/live/ws-protocol';
import { WebSocketServer } from 'ws';
import { afterAll, afterEach, describe, expect, test } from 'vitest';
import { resolveAssetPath } from '../../src/cli/live-replay';
import { AssetFetchError } from '../../src/sources/live/index';
import { LiveFixture, liveRecording, waitFor } from '../support/live';

// fetchAsset end to end: bytes of a file under the served folder; paths that would leave the
// folder refused by the server, and the client's error names the asset.

const fx = new LiveFixture();
afterEach(() => fx.cleanup());

const dir = mkdtempSync(path.join(tmpdir(), 'live-assets-'));
const root = path.join(dir, 'root');
const MESH = new Uint8Array([0x73, 0x6f, 0x6c, 0x69, 0x64, 0x20, 0, 1, 2, 255]);
mkdirSync(path.join(root, 'robot', 'meshes'), { recursive: true });
writeFileSync(path.join(root, 'robot', 'meshes', 'base.stl'), MESH);
writeFileSync(path.join(dir, 'secret.txt'), 'outside');
symlinkSync(path.join(dir, 'secret.txt'), path.join(root, 'robot', 'escape.txt'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

async function connected(assetsRoot?: string) {
  const server = await fx.server({ recording: await liveRecording(), ...(assetsRoot ? { assetsRoot } : {}) });
  const client = fx.client(server.url);
  await waitFor(() => client.serverInfo() !== undefined, 'the server info');
  return client;
}

describe('fetchAsset', () => {
  test('returns the bytes of a file under the asset folder', async () => {
    const client = await connected(root);
    expect(client.serverInfo()?.capabilities).toContain('assets');
    const bytes = await client.fetchAsset('package://robot/meshes/base.stl');
    expect(bytes).toEqual(MESH);
    expect(client.stats().assetsInFlight).toBe(0);
  });

  test.each([
    'package://robot/../../secret.txt',
    'package://..%2Fsecret.txt',
    '../secret.txt',
    'package://robot/escape.txt',
  ])('%s is refused by the server and the error names the asset', async (uri) => {
    const client = await connected(root);
    const err = await client.fetchAsset(uri).then(() => undefined, (e: unknown) => e);
    expect(err).toBeInstanceOf(AssetFetchError);
    expect((err as AssetFetchError).uri).toBe(uri);
    expect((err as Error).message).toBe(`asset ${uri} could not be fetched: ${uri}: the path is outside the asset folder`);
  });

  test('a missing file and a server without the assets capability give clear errors', async () => {
    const withAssets = await connected(root);
    await expect(withAssets.fetchAsset('package://robot/nope.stl')).rejects.toThrow('asset package://robot/nope.stl could not be fetched: package://robot/nope.stl: no such file');
    const without = await connected();
    await expect(without.fetchAsset('package://robot/meshes/base.stl')).rejects.toThrow("the server does not serve assets (no 'assets' capability)");
  });

  test('a server that never answers: the request times out with the asset named', async () => {
    const server = new FoxgloveServer({ name: 'silent', capabilities: [ServerCapability.assets] });
    const wss = new WebSocketServer({ host: '127.0.0.1', port: 0, handleProtocols: (p) => server.handleProtocols(p) });
    wss.on('connection', (c) => server.handleConnection(c as unknown as IWebSocket, 'test'));
    await once(wss, 'listening');
    try {
      const port = (wss.address() as { port: number }).port;
      const client = fx.client(`ws://127.0.0.1:${port}`);
      await waitFor(() => client.serverInfo() !== undefined, 'the server info');
      await expect(client.fetchAsset('package://robot/slow.dae', { timeoutMs: 50 })).rejects.toThrow('asset package://robot/slow.dae could not be fetched: no answer within 50 ms');
      expect(client.stats().assetsInFlight).toBe(0);
      client.close();
    } finally {
      for (const c of wss.clients) c.terminate();
      await new Promise((r) => wss.close(r));
    }
  });
});

describe('resolveAssetPath', () => {
  test('maps package:// and relative paths under the root and refuses everything else', async () => {
    expect(await resolveAssetPath(root, 'package://robot/meshes/base.stl')).toBe(path.join(root, 'robot', 'meshes', 'base.stl'));
    expect(await resolveAssetPath(root, 'robot/meshes/base.stl')).toBe(path.join(root, 'robot', 'meshes', 'base.stl'));
    await expect(resolveAssetPath(root, `package://${path.join(dir, 'secret.txt')}`)).rejects.toThrow('outside the asset folder');
    await expect(resolveAssetPath(root, 'file:///etc/passwd')).rejects.toThrow('only package:// URIs and relative paths are served');
    await expect(resolveAssetPath(root, 'package://robot%00/x')).rejects.toThrow('outside the asset folder');
    await expect(resolveAssetPath(root, 'package://%E0%A4%A')).rejects.toThrow('not valid percent-encoding');
    await expect(resolveAssetPath(root, 'package://robot')).rejects.toThrow('not a file');
    await expect(resolveAssetPath(root, 'package://')).rejects.toThrow('outside the asset folder');
  });
});
