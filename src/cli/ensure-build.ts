import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { findRepoRoot } from './serve-options';

// Rebuilds dist/ with Vite when any source is newer than the last build, so the CLI always
// renders the code as it is (and tests the built bundle, not the dev server).

function newestMtime(p: string): number {
  if (!existsSync(p)) return 0;
  const s = statSync(p);
  if (!s.isDirectory()) return s.mtimeMs;
  let t = 0;
  for (const e of readdirSync(p)) t = Math.max(t, newestMtime(path.join(p, e)));
  return t;
}

export function ensureBuilt(root = findRepoRoot()): string {
  const dist = path.join(root, 'dist');
  const built = newestMtime(path.join(dist, 'harness.html'));
  const inputs = ['src', 'index.html', 'harness.html', 'vite.config.ts', 'package-lock.json'].map((p) => newestMtime(path.join(root, p)));
  if (built > 0 && built >= Math.max(...inputs)) return dist;
  process.stderr.write('[worldframe] building the app (vite build)…\n');
  const r = spawnSync('npx', ['vite', 'build', '--logLevel', 'warn'], { cwd: root, stdio: ['ignore', 'inherit', 'inherit'] });
  if (r.status !== 0) throw new Error(`vite build failed (exit ${r.status})`);
  return dist;
}
