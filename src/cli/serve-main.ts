// `npm start` ends here: serve the built viewer (and /data/) until SIGINT/SIGTERM.
// Prints exactly one line on stdout: "Worldframe viewer: http://127.0.0.1:PORT/".

import { existsSync } from 'node:fs';
import path from 'node:path';
import { parseServeArgs, startServerWithFallback, UsageError, USAGE } from './serve-options';

async function main(): Promise<void> {
  const argv = process.argv.slice(2);
  if (argv.includes('--help') || argv.includes('-h')) {
    console.log(USAGE);
    return;
  }
  const opts = parseServeArgs(argv);
  if (!existsSync(path.join(opts.root, 'index.html'))) {
    throw new Error(`no built app at ${opts.root} (index.html missing): run "npm run build" or "npm start"`);
  }
  const server = await startServerWithFallback(opts);
  if (server.fellBack) console.error(`Port ${opts.port} is busy; using port ${server.port} instead.`);
  console.log(`Worldframe viewer: ${server.url}`);

  let stopping = false;
  const stop = () => {
    if (stopping) process.exit(1); // second signal: leave now
    stopping = true;
    server.close().then(
      () => process.exit(0),
      () => process.exit(1),
    );
  };
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

main().catch((err: unknown) => {
  console.error(err instanceof UsageError ? err.message : `serve: ${err instanceof Error ? err.message : String(err)}`);
  process.exit(err instanceof UsageError ? 2 : 1);
});
