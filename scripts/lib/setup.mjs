// Steps shared by `npm start`, `npm test` and the end-to-end test.
// Plain Node ESM with no dependencies: it must run before node_modules exists.

import { spawn } from 'node:child_process';
import { existsSync, statSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

/** Repository root (the folder holding package.json). */
export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

/** Path of the system Chromium the browser tests drive. */
export const CHROMIUM_PATH = '/usr/bin/chromium';

/** An error carrying the exit code the calling script should end with. */
export class StepError extends Error {
  /** @param {string} message @param {number} [exitCode] */
  constructor(message, exitCode = 1) {
    super(message);
    this.name = 'StepError';
    this.exitCode = exitCode;
  }
}

/** @param {string} msg */
function say(msg) {
  console.log(`[worldframe] ${msg}`);
}

/**
 * Runs a command with inherited stdio in the repo root; resolves to its exit code
 * (a signal death counts as 128 + signal number; a spawn failure as 127).
 * @param {string} cmd
 * @param {readonly string[]} [args]
 * @param {{ env?: NodeJS.ProcessEnv, cwd?: string }} [opts]
 * @returns {Promise<number>}
 */
export function run(cmd, args = [], opts = {}) {
  return new Promise((resolve) => {
    const child = spawn(cmd, args, {
      cwd: opts.cwd ?? repoRoot,
      env: opts.env ?? process.env,
      stdio: 'inherit',
    });
    child.once('error', (err) => {
      console.error(`[worldframe] could not run ${cmd}: ${err.message}`);
      resolve(127);
    });
    child.once('exit', (code, signal) => {
      if (signal) {
        resolve(128 + (os.constants.signals[signal] ?? 1));
      } else resolve(code ?? 1);
    });
  });
}

/** @param {string} p */
function mtimeMs(p) {
  try {
    return statSync(p).mtimeMs;
  } catch {
    return null;
  }
}

/**
 * Why dependencies need installing, or null when node_modules is up to date:
 * node_modules is missing, or package-lock.json is newer than npm's own record of
 * what it installed (node_modules/.package-lock.json).
 * @returns {string | null}
 */
export function depsOutOfDate() {
  const nm = path.join(repoRoot, 'node_modules');
  if (!existsSync(nm)) return 'node_modules is missing';
  const installed = mtimeMs(path.join(nm, '.package-lock.json'));
  if (installed === null) return 'node_modules/.package-lock.json is missing';
  const lock = mtimeMs(path.join(repoRoot, 'package-lock.json'));
  if (lock !== null && lock > installed) return 'package-lock.json is newer than node_modules';
  return null;
}

/** Installs dependencies when needed (`npm ci`, falling back to `npm install`). */
export async function ensureDeps() {
  const why = depsOutOfDate();
  if (!why) return;
  say(`${why}: installing dependencies with npm ci`);
  let code = await run('npm', ['ci']);
  if (code !== 0) {
    say(`npm ci failed (exit ${code}); trying npm install`);
    code = await run('npm', ['install']);
    if (code !== 0) throw new StepError(`npm install failed (exit ${code})`, code);
  }
}

/** Generates the Helsinki demo tileset (the default scene) when it is missing. */
export async function ensureDemoTiles() {
  if (existsSync(path.join(repoRoot, 'assets', 'generated', 'helsinki-tiles', 'tileset.json'))) return;
  say('the Helsinki demo tileset is missing: building it (npm run build:demo-tiles)');
  const code = await run('npm', ['run', '--silent', 'build:demo-tiles']);
  if (code !== 0) throw new StepError(`npm run build:demo-tiles failed (exit ${code})`, code);
}

/** Generates the Helsinki demo drive (MCAP in CDR and protobuf, robot URDF) when it is missing. */
export async function ensureDemoRecording() {
  const dir = path.join(repoRoot, 'assets', 'generated', 'demo-recording');
  const files = ['helsinki-drive.cdr.mcap', 'helsinki-drive.protobuf.mcap', path.join('robot', 'urdf', 'worldframe_demo.urdf')];
  if (files.every((f) => existsSync(path.join(dir, f)))) return;
  say('the Helsinki demo recording is missing: building it (npm run build:demo-recording)');
  const code = await run('npm', ['run', '--silent', 'build:demo-recording']);
  if (code !== 0) throw new StepError(`npm run build:demo-recording failed (exit ${code})`, code);
}

/** Builds the viewer into dist/ with `npx vite build`. */
export async function build() {
  await ensureDemoTiles();
  await ensureDemoRecording();
  // The viewer and the harness (dist/), then the library bundle (dist-lib/).
  for (const args of [['vite', 'build'], ['vite', 'build', '-c', 'vite.lib.config.ts']]) {
    const code = await run('npx', args);
    if (code !== 0) throw new StepError(`${args.join(' ')} failed (exit ${code})`, code);
  }
}

/** @param {string} cmd */
function onPath(cmd) {
  return (process.env.PATH ?? '')
    .split(path.delimiter)
    .filter(Boolean)
    .some((dir) => existsSync(path.join(dir, cmd)));
}

/** Installs Debian's chromium (and chromium-driver) with apt-get when /usr/bin/chromium is missing. */
export async function ensureChromium() {
  if (existsSync(CHROMIUM_PATH)) return;
  console.log("Chromium not found: installing Debian's chromium and chromium-driver with apt-get");
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (!isRoot && !onPath('sudo')) {
    throw new StepError(
      `Chromium is missing at ${CHROMIUM_PATH} and cannot be installed: not root and no sudo. ` +
        'Install it with: apt-get install chromium chromium-driver',
    );
  }
  const aptEnv = ['DEBIAN_FRONTEND=noninteractive', 'apt-get'];
  /** @param {string[]} args */
  const apt = (args) => (isRoot ? run('env', [...aptEnv, ...args]) : run('sudo', ['env', ...aptEnv, ...args]));
  let code = await apt(['update']);
  if (code !== 0) throw new StepError(`apt-get update failed (exit ${code}); could not install Chromium`, code);
  code = await apt(['install', '-y', 'chromium', 'chromium-driver']);
  if (code !== 0) throw new StepError(`apt-get install chromium chromium-driver failed (exit ${code})`, code);
  if (!existsSync(CHROMIUM_PATH)) throw new StepError(`apt-get finished but ${CHROMIUM_PATH} is still missing`);
}

