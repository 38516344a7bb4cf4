// Command-line / environment → options for startServer(). Shared by serve-main.ts
// (what `npm start` runs) and the end-to-end test, so both take the same path.

import { existsSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from './serve';
import type { RunningServer, ServerOptions } from './serve';

export const DEFAULT_PORT = 5173;
export const DEFAULT_HOST = '127.0.0.1';

/** The directory holding package.json, searched upwards from `from` (this file by default). */
export function findRepoRoot(from: string = path.dirname(fileURLToPath(import.meta.url))): string {
  let dir = path.resolve(from);
  for (;;) {
    if (existsSync(path.join(dir, 'package.json'))) return dir;
    const up = path.dirname(dir);
    if (up === dir) throw new Error(`no package.json found above ${from}`);
    dir = up;
  }
}

function isDir(p: string): boolean {
  try {
    return statSync(p).isDirectory();
  } catch {
    return false;
  }
}

/** The developer data folder (`../shared/data` next to the repo), or null when absent. */
/** The generated demo tilesets (npm run build:demo-tiles), served under /demo-tiles/. */
export function demoTilesDir(repoRoot: string = findRepoRoot()): string {
  return path.resolve(repoRoot, 'assets', 'generated');
}

export function defaultDataDir(repoRoot: string = findRepoRoot()): string | null {
  const dir = path.resolve(repoRoot, '..', 'shared', 'data');
  return isDir(dir) ? dir : null;
}

export interface ServeCliOptions extends Required<Pick<ServerOptions, 'root' | 'host' | 'port'>> {
  mounts: Record<string, string>;
}

export class UsageError extends Error {}

export const USAGE = `Usage: serve-main [--root <dir>] [--data <dir>] [--host <addr>] [--port <n>]
  --root   built app folder (default: <repo>/dist)
  --data   folder served at /data/ (default: <repo>/../shared/data when it exists)
  --host   interface to bind (default: ${DEFAULT_HOST})
  --port   port (default: $PORT or ${DEFAULT_PORT}; falls back to an ephemeral port when busy)`;

function parsePort(value: string, what: string): number {
  if (!/^\d+$/.test(value) || Number(value) > 65535) throw new UsageError(`${what} must be a port number 0-65535, got "${value}"`);
  return Number(value);
}

/** Parses `--root dist --data <dir> --host <h> --port <n>` (also `--flag=value`). */
export function parseServeArgs(
  argv: readonly string[],
  env: NodeJS.ProcessEnv = process.env,
  cwd: string = process.cwd(),
  repoRoot: string = findRepoRoot(),
): ServeCliOptions {
  const flags: Record<string, string> = {};
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--') continue;
    const m = /^--(root|data|host|port)(?:=(.*))?$/.exec(arg);
    if (!m) throw new UsageError(`unknown argument "${arg}"\n${USAGE}`);
    const value = m[2] ?? argv[++i];
    if (value === undefined || value === '') throw new UsageError(`--${m[1]} needs a value\n${USAGE}`);
    flags[m[1]] = value;
  }
  const root = flags.root ? path.resolve(cwd, flags.root) : path.join(repoRoot, 'dist');
  const data = flags.data ? path.resolve(cwd, flags.data) : defaultDataDir(repoRoot);
  const mounts: Record<string, string> = { '/demo-tiles/': demoTilesDir(repoRoot) };
  if (data) mounts['/data/'] = data;
  let port = DEFAULT_PORT;
  if (env.PORT !== undefined && env.PORT !== '') port = parsePort(env.PORT, 'PORT');
  if (flags.port !== undefined) port = parsePort(flags.port, '--port');
  return { root, mounts, host: flags.host ?? DEFAULT_HOST, port };
}

/** Starts the server; when the port is busy, falls back to an ephemeral one. */
export async function startServerWithFallback(opts: ServerOptions): Promise<RunningServer & { fellBack: boolean }> {
  try {
    return { ...(await startServer(opts)), fellBack: false };
  } catch (err) {
    if ((err as NodeJS.ErrnoException).code !== 'EADDRINUSE' || !opts.port) throw err;
    return { ...(await startServer({ ...opts, port: 0 })), fellBack: true };
  }
}
