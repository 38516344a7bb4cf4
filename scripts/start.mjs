// npm start: install dependencies if needed, build the viewer, serve it.
// Arguments are passed through to the server: npm start -- --port 8080 --data ./my-data

import { spawn } from 'node:child_process';
import { build, ensureDeps, repoRoot, StepError } from './lib/setup.mjs';

async function main() {
  await ensureDeps();
  await build();
  // Own process group, so that a signal reaches npx, tsx and the server alike
  // (npx does not pass SIGTERM on to its child).
  const child = spawn('npx', ['tsx', 'src/cli/serve-main.ts', ...process.argv.slice(2)], {
    cwd: repoRoot,
    stdio: 'inherit',
    detached: true,
  });
  let forwarded = false;
  /** @param {NodeJS.Signals} sig */
  const forward = (sig) => {
    forwarded = true;
    try {
      if (child.pid) process.kill(-child.pid, sig);
    } catch {
      // already gone
    }
  };
  for (const sig of /** @type {const} */ (['SIGINT', 'SIGTERM', 'SIGHUP'])) process.on(sig, () => forward(sig));
  process.on('exit', () => forwarded || forward('SIGTERM'));
  const code = await new Promise((resolve) => {
    child.once('error', (err) => {
      console.error(`[worldframe] could not start the server: ${err.message}`);
      resolve(127);
    });
    child.once('exit', (c, signal) => resolve(c ?? (signal ? 0 : 1)));
  });
  process.exit(code);
}

main().catch((err) => {
  console.error(`[worldframe] npm start failed: ${err instanceof Error ? err.message : err}`);
  process.exit(err instanceof StepError ? err.exitCode : 1);
});
