// The data-path benchmark's section of BENCHMARKS.md: the large file, opening it, decode
// throughput per encoding and chunk compression, backward seeks; notes written by hand go in
// `notes` (what the numbers say), as bench.ts does for its flight figures.

import type { DecodeCase, DecodeResult, Stage } from './encodings.js';
import type { RobotLogResult } from './robot-log.js';
import type { SeekKind, SeekSample, SeekState } from './seek.js';
import { MB, fmt, fmtBytes, mbPerS, median } from './stats.js';

export interface OpenTimings {
  indexMs: number[];
  indexBytesRead: number;
  indexReads: number;
  playerOpenMs: number[];
  preloadMs: number[];
  preloadBytesRead: number;
  preloadMessages: number;
}

export interface DataRun {
  date: string;
  runtime: string;
  machine: string;
  /** Undefined when an existing file was reused (--file). */
  log: RobotLogResult | undefined;
  fileBytes: number;
  open: OpenTimings;
  decode: DecodeResult[];
  seeks: SeekSample[];
  notes: string[];
}

function table(head: string[], rows: string[][]): string[] {
  return [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`), ''];
}

const n = (v: number) => v.toLocaleString('en-US');
const ms = (values: number[]) => fmt(median(values));

function logLine(run: DataRun): string {
  const l = run.log;
  if (!l) return `Large recording: ${fmtBytes(run.fileBytes)}, an existing file (--file).`;
  const spanS = Number(l.endNs - l.startNs) / 1e9;
  return `Large recording: ${fmtBytes(l.bytes)} (${n(l.bytes)} bytes) on disk, ${fmt(spanS)} s of log, ${n(l.messages)} messages ` +
    `(${fmt(l.payloadBytes / MB)} MB of payload): /tf at 100 Hz (2 transforms), /tf_static once, ${n(l.lidarScans)} lidar ` +
    'scans at 10 Hz (PointCloud2, 32×1024 points of x, y, z, intensity float32 + ring uint16, 0.59 MB each), ' +
    `a 60 kB CompressedImage at 10 Hz; CDR, zstd level 3 in ${n(l.chunks)} chunks of ~4 MiB, full index. ` +
    `Written (streamed to disk) in ${fmt(l.ms / 1000)} s, ${fmt(mbPerS(l.bytes, l.ms))} MB/s: synthesising points ${fmt(l.synthMs / 1000)} s, ` +
    `zstd ${fmt(l.compressMs / 1000)} s, the rest CDR serialization, CRCs, indexing and writes.`;
}

function openRows(o: OpenTimings, fileBytes: number): string[][] {
  return [
    ['`openMcap` (summary: channels, statistics, chunk indexes)', `${o.indexMs.length}`, ms(o.indexMs), `${fmtBytes(o.indexBytesRead)} in ${o.indexReads} reads`],
    ['`openRecordingPlayer` (the same + topic list, decoders)', `${o.playerOpenMs.length}`, ms(o.playerOpenMs), 'as above'],
    [`\`player.preload()\` (/tf, /tf_static: ${n(o.preloadMessages)} messages)`, `${o.preloadMs.length}`, ms(o.preloadMs),
      `${fmtBytes(o.preloadBytesRead)} (${fmt((100 * o.preloadBytesRead) / fileBytes)}% of the file)`],
  ];
}

const cell = (r: DecodeResult, s: Stage) => (r.ms[s] ? fmt(mbPerS(r.payloadBytes, median(r.ms[s]!))) : '—');

const READERS = { 'wasm-zstd': 'read with @foxglove/wasm-zstd', 'no-crc': 'CRCs not checked' };

function decodeRows(results: DecodeResult[]): string[][] {
  return results.map((r) => {
    const read = r.ms.read ? median(r.ms.read) : Number.NaN;
    const canon = r.ms.canonical ? median(r.ms.canonical) : Number.NaN;
    return [
      r.c.encoding, r.c.schemaName, r.c.compression + (r.c.reader ? `, ${READERS[r.c.reader]}` : ''), fmt(r.payloadBytes / MB), fmt(r.fileBytes / MB),
      cell(r, 'read'), cell(r, 'raw'), cell(r, 'canonical'),
      fmt(read / r.clouds), r.ms.raw ? fmt((canon - read) / r.clouds) : '—',
    ];
  });
}

const SEEKS: [SeekKind, SeekState][] = [
  ['back 1 s', 'warm, played through'], ['back 1 s', 'cold'], ['back 10 s', 'cold'], ['back 10 s', 'warm'], ['to start', 'cold'], ['to start', 'warm'],
];

function seekRows(samples: SeekSample[]): string[][] {
  return SEEKS.map(([kind, state]) => {
    const s = samples.filter((x) => x.kind === kind && x.state === state);
    const v = s.map((x) => x.ms);
    return [kind, state, `${s.length}`, ms(v), `${fmt(Math.min(...v))}–${fmt(Math.max(...v))}`, fmt(median(s.map((x) => x.bytesRead)) / MB), `${s.filter((x) => x.ok).length}/${s.length}`];
  });
}

export function dataRunToMarkdown(run: DataRun): string {
  const d = run.decode[0];
  return [
    `## ${run.date} — Data path (${run.runtime})`,
    '',
    `Machine: ${run.machine}. No GPU: the MCAP reader, the decoders and the player, in Node (\`npm run bench:data\`). ` +
      'The 2 cores were shared with other jobs during the run: medians; compare rows within this run.',
    '',
    logLine(run),
    '',
    '**Opening the large file** (a file ByteSource: positional reads, bytes counted; the file is in the OS page cache).',
    '',
    ...table(['step', 'runs', 'median ms', 'bytes read'], openRows(run.open, run.fileBytes)),
    `**PointCloud2 decode throughput** — ${d ? n(d.clouds) : 0} clouds per file, in memory; MB/s of message payload ` +
      `(10^6 bytes) over all messages; medians of ${d?.ms.read?.length ?? 0} runs (uncompressed) and ` +
      `${run.decode.find((r) => r.c.compression !== 'none')?.ms.read?.length ?? 0} (compressed), stages in rotating order, a GC before each. read: \`recording.readMessages\` (chunk ` +
      'CRC, decompression, record parsing); + raw: the encoding\'s decoder (`MessageDecoder.decodeRaw`); + canonical: ' +
      '`recordingMessageSource(...).readMessages` (decode to the canonical point cloud, what the player gets). ' +
      'decode ms/cloud = (+ canonical − read) per cloud, given for uncompressed chunks only: behind decompression the ' +
      'difference is below the run-to-run noise.',
    '',
    ...table(['encoding', 'schema', 'chunks', 'payload MB', 'file MB', 'read MB/s', '+ raw MB/s', '+ canonical MB/s', 'read ms/cloud', 'decode ms/cloud'], decodeRows(run.decode)),
    '**Backward seeks** on the large file with `openRecordingPlayer`\'s Player (after preload): ms from `player.seek(t)` ' +
      'until `settled()` resolves and `latest(\'/lidar/points\')` is the scan at or before t (checked: the last column). ' +
      'Each trial empties the decoded-batch cache at its own t; cold = never loaded by this player, warm = in the cache.',
    '',
    ...table(['seek', 'state', 'trials', 'median ms', 'min–max ms', 'MB read (median)', 'right scan'], seekRows(run.seeks)),
    ...run.notes.map((x) => `- ${x}`),
    '',
  ].join('\n');
}

/** Sentences computed from the numbers (ratios within this run); the reading goes in by hand. */
export function computedNotes(run: DataRun): string[] {
  const o = run.open;
  const notes = [
    `Opening the index read ${fmtBytes(o.indexBytesRead)} of the ${fmtBytes(run.fileBytes)} file in ${o.indexReads} reads ` +
      `(${fmt(median(o.indexMs))} ms): the cost is the summary${run.log ? ` (${n(run.log.chunks)} chunk indexes)` : ''}, not the file's size.`,
    `\`preload()\` read ${fmt((100 * o.preloadBytesRead) / run.fileBytes)}% of the file for ${n(o.preloadMessages)} TF messages ` +
      `(${fmt(mbPerS(o.preloadBytesRead, median(o.preloadMs)))} MB/s of file): /tf shares every chunk with the lidar and camera, ` +
      'so every chunk is read, CRC-checked and decompressed for its few kB of TF.',
  ];
  const find = (encoding: string, compression: string, reader?: DecodeCase['reader']) =>
    run.decode.find((d) => d.c.encoding === encoding && d.c.compression === compression && d.c.reader === reader);
  const readMbS = (d: DecodeResult | undefined) => (d?.ms.read ? mbPerS(d.payloadBytes, median(d.ms.read)) : Number.NaN);
  const none = find('cdr', 'none'), lz4 = find('cdr', 'lz4'), zstd = find('cdr', 'zstd');
  if (none && lz4 && zstd) {
    notes.push(`Reading CDR clouds: ${fmt(readMbS(none))} MB/s from uncompressed chunks, ${fmt(readMbS(lz4))} MB/s from lz4, ` +
      `${fmt(readMbS(zstd))} MB/s from zstd (fzstd, pure JS): zstd is ${fmt(readMbS(none) / readMbS(zstd))}× slower than no compression, ` +
      `${fmt(readMbS(lz4) / readMbS(zstd))}× slower than lz4.`);
  }
  const wasm = find('cdr', 'zstd', 'wasm-zstd'), noCrc = find('cdr', 'none', 'no-crc');
  if (zstd && wasm) notes.push(`The same zstd chunks through the wasm decoder: ${fmt(readMbS(wasm))} MB/s, ${fmt(readMbS(wasm) / readMbS(zstd))}× fzstd.`);
  if (none && noCrc) notes.push(`Uncompressed chunks without the CRC check: ${fmt(readMbS(noCrc))} MB/s, against ${fmt(readMbS(none))} with it (the default).`);
  const decodeMs = (d: DecodeResult) => (median(d.ms.canonical!) - median(d.ms.read!)) / d.clouds;
  const plain = run.decode.filter((d) => d.c.compression === 'none' && d.ms.raw && d.ms.canonical && d.ms.read);
  const binary = plain.filter((d) => d.c.encoding !== 'json'), json = plain.find((d) => d.c.encoding === 'json');
  if (binary.length && json) {
    notes.push(`Decoding to the canonical cloud costs ${binary.map((d) => `${d.c.encoding} ${fmt(decodeMs(d))}`).join(', ')} ms a cloud ` +
      `(the point data stays a view of the chunk) and json ${fmt(decodeMs(json))} ms (JSON.parse and base64 of ${fmt(json.payloadBytes / json.clouds / MB)} MB).`);
  }
  const seek = (kind: SeekKind, state: SeekState) => median(run.seeks.filter((s) => s.kind === kind && s.state === state).map((s) => s.ms));
  notes.push(`A cold backward seek waits ${fmt(seek('back 10 s', 'cold'))} ms (10 s back) for the lidar's 1 s lookback window; ` +
    `a warm one ${fmt(seek('back 10 s', 'warm'))} ms (the decoded-batch cache).`);
  return notes;
}
