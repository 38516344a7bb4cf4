// `npx tsx src/cli/live-replay-main.ts --file rec.mcap --port 8765 [--loop] [--speed 1]`:
// serves a recording as a live Foxglove WebSocket until SIGINT/SIGTERM. Prints one line on
// stdout, the URL to connect to.

import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { openMcap } from '../sources/mcap/open';
import { LiveReplayServer } from './live-replay';

const USAGE = `Usage: live-replay-main --file <rec.mcap> [--port <n>] [--host <addr>] [--speed <x>|max] [--loop] [--assets <dir>]
  --file    the MCAP recording to play
  --port    port (default 8765; 0 picks a free one)
  --host    interface to bind (default 127.0.0.1)
  --speed   playback speed factor (default 1); "max" sends as fast as possible
  --loop    start over at the end (clients see time go back and reset)
  --assets  folder served to fetchAsset (package://pkg/file -> <dir>/pkg/file)`;

class UsageError extends Error {}

interface Args { file: string; port: number; host: string; speed: number; loop: boolean; assets?: string }

function parseReplayArgs(argv: readonly string[], cwd = process.cwd()): Args {
  const flags: Record<string, string> = {};
  let loop = false;
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--') continue;
    if (arg === '--loop') { loop = true; continue; }
    const m = /^--(file|port|host|speed|assets)(?:=(.*))?$/.exec(arg);
    if (!m) throw new UsageError(`unknown argument "${arg}"\n${USAGE}`);
    const value = m[2] ?? argv[++i];
    if (value === undefined || value === '') throw new UsageError(`--${m[1]} needs a value\n${USAGE}`);
    flags[m[1]] = value;
  }
  if (!flags.file) throw new UsageError(`--file is required\n${USAGE}`);
  const port = Number(flags.port ?? 8765);
  if (!Number.isInteger(port) || port < 0 || port > 65535) throw new UsageError(`--port must be a port number 0-65535, got "${flags.port}"`);
  const speed = flags.speed === 'max' ? Infinity : Number(flags.speed ?? 1);
  if (!(speed > 0)) throw new UsageError(`--speed must be a positive number or "max", got "${flags.speed}"`);
  return {
    file: path.resolve(cwd, flags.file), port, host: flags.host ?? '127.0.0.1', speed, loop,
    ...(flags.assets ? { assets: path.resolve(cwd, flags.assets) } : {}),
  };
}

async function main(): Promise<void> {
  const argv = process.argv.slice(2);
  if (argv.includes('--help') || argv.includes('-h')) { console.log(USAGE); return; }
  const args = parseReplayArgs(argv);
  const recording = await openMcap(new Uint8Array(await readFile(args.file)));
  for (const p of recording.problems) console.error(`live-replay: ${p.severity}: ${p.message}`);
  const server = await LiveReplayServer.start({
    recording, host: args.host, port: args.port, speed: args.speed, loop: args.loop,
    ...(args.assets ? { assetsRoot: args.assets } : {}),
  });
  console.log(server.url);
  console.error(`live-replay: ${recording.channels.length} channels, ${recording.messageCount ?? '?'} messages; playback starts when a client subscribes`);
  let stopping = false;
  const stop = () => {
    if (stopping) process.exit(1);
    stopping = true;
    server.stop().then(() => process.exit(0), () => process.exit(1));
  };
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}

main().catch((err: unknown) => {
  console.error(err instanceof UsageError ? err.message : `live-replay: ${err instanceof Error ? err.message : String(err)}`);
  process.exit(err instanceof UsageError ? 2 : 1);
});
