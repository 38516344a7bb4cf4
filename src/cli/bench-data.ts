import { mkdtemp, rm, stat } from 'node:fs/promises';
import os from 'node:os';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { parseArgs } from 'node:util';
import { openMcap } from '../sources/mcap/open';
import { openRecordingPlayer, type RecordingPlayer } from '../sources/mcap/recording-player';
import { BENCH_INTRO, insertSection, machineDescription } from './bench-report';
import { DECODE_CASES, measureDecode, type DecodeResult } from './bench-data/encodings';
import { fileSource, type FileByteSource } from './bench-data/file-io';
import { computedNotes, dataRunToMarkdown, type DataRun, type OpenTimings } from './bench-data/report';
import { START_NS, writeRobotLog, type RobotLogResult } from './bench-data/robot-log';
import { measureSeeks, type SeekSample } from './bench-data/seek';
import { GIB, fmt, fmtBytes, median, timeMs } from './bench-data/stats';
import { findRepoRoot } from './serve-options';

// npm run bench:data [-- --size-gb 1 --keep --file big.mcap --opens 20 --preloads 3 --clouds 200
//                        --runs 5 --seek-trials 5 --no-write]
// The data path in Node, no browser or GPU: writes a large robot log to a temp dir (streamed),
// times opening its index and the player's preload, backward seeks with the Player, and
// PointCloud2 decode throughput through each encoding; records medians in BENCHMARKS.md.

const log = (what: string, o: object) => console.log(JSON.stringify({ what, ...o }, (_k, v: unknown) => (typeof v === 'bigint' ? String(v) : v)));

async function openTimings(src: FileByteSource, opens: number, preloads: number): Promise<{ open: OpenTimings; last: RecordingPlayer }> {
  const indexMs: number[] = [];
  for (let i = 0; i < opens; i++) {
    src.resetCounters();
    indexMs.push(await timeMs(() => openMcap(src)));
  }
  const indexBytesRead = src.bytesRead, indexReads = src.reads;
  const playerOpenMs: number[] = [], preloadMs: number[] = [];
  let last: RecordingPlayer | undefined;
  let preloadBytesRead = 0;
  for (let i = 0; i < preloads; i++) {
    last = undefined; // let the previous player's TF buffer go before the next is built
    playerOpenMs.push(await timeMs(async () => { last = await openRecordingPlayer(src); }));
    src.resetCounters();
    preloadMs.push(await timeMs(() => last!.player.preload()));
    preloadBytesRead = src.bytesRead;
    const errors = last!.player.stats.errors;
    if (errors.length) throw new Error(`preload: ${errors.join('; ')}`);
    log('preload', { run: i, ms: preloadMs[i], bytesRead: preloadBytesRead });
  }
  const open = { indexMs, indexBytesRead, indexReads, playerOpenMs, preloadMs, preloadBytesRead, preloadMessages: last!.player.stats.preloadedMessages };
  return { open, last: last! };
}

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: {
      'size-gb': { type: 'string', default: '1' },
      keep: { type: 'boolean' },
      file: { type: 'string' },
      opens: { type: 'string', default: '20' },
      preloads: { type: 'string', default: '3' },
      clouds: { type: 'string', default: '200' },
      runs: { type: 'string', default: '5' },
      'seek-trials': { type: 'string', default: '5' },
      'no-write': { type: 'boolean' },
    },
  });
  const t0 = performance.now();
  const dir = values.file ? undefined : await mkdtemp(path.join(os.tmpdir(), 'worldframe-bench-data-'));
  const file = values.file ?? path.join(dir!, 'robot-log.mcap');
  try {
    let robotLog: RobotLogResult | undefined;
    if (!values.file) {
      const targetBytes = Math.round(Number(values['size-gb']) * GIB);
      robotLog = await writeRobotLog({ path: file, targetBytes, onProgress: (b) => process.stdout.write(`\rwriting ${fmtBytes(b)} of ${fmtBytes(targetBytes)}`) });
      process.stdout.write('\n');
      log('generated', { file, ...robotLog });
    }
    const fileBytes = (await stat(file)).size;

    const src = await fileSource(file);
    let open: OpenTimings, seeks: SeekSample[];
    try {
      const opened = await openTimings(src, Number(values.opens), Number(values.preloads));
      open = opened.open;
      log('open', { indexMedianMs: median(open.indexMs), indexBytesRead: open.indexBytesRead, playerOpenMedianMs: median(open.playerOpenMs), preloadMedianMs: median(open.preloadMs) });
      seeks = await measureSeeks(opened.last.player, { trials: Number(values['seek-trials']), lidarStartNs: START_NS, bytesRead: () => src.bytesRead });
      log('seeks', { samples: seeks.length, wrong: seeks.filter((s) => !s.ok).length, cache: opened.last.player.stats.cache });
    } finally {
      await src.close();
    }

    const decode: DecodeResult[] = [];
    for (const c of DECODE_CASES) {
      const r = await measureDecode(c, Number(values.clouds), Number(values.runs));
      decode.push(r);
      log('decode', { encoding: c.encoding, compression: c.compression, payloadBytes: r.payloadBytes, medians: Object.fromEntries(Object.entries(r.ms).map(([s, v]) => [s, median(v!)])) });
    }

    const run: DataRun = {
      date: new Date().toISOString().slice(0, 10), runtime: `Node ${process.version}`, machine: machineDescription(),
      log: robotLog, fileBytes, open, decode, seeks, notes: [],
    };
    run.notes = computedNotes(run);
    const markdown = dataRunToMarkdown(run);
    console.log(`\n${markdown}`);
    if (!values['no-write']) {
      const out = path.join(findRepoRoot(), 'BENCHMARKS.md');
      insertSection(out, markdown, BENCH_INTRO);
      console.log(`recorded in ${out}`);
    }
    console.log(`bench:data took ${fmt((performance.now() - t0) / 1000)} s`);
  } finally {
    if (dir && !values.keep) await rm(dir, { recursive: true, force: true });
    else if (dir) console.log(`kept ${file}`);
  }
}

main().then(() => process.exit(0), (err) => {
  console.error(`bench:data failed: ${err instanceof Error ? err.stack ?? err.message : err}`);
  process.exit(1);
});
