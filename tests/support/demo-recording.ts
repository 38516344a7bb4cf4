// Shared by the demo-recording tests: a short recording generated into a temp folder, every
// message of a file decoded, the TF history, and independent references for rigid transforms
// and for "is this point on a building or the ground" (textbook formulas over the OSM
// footprints, never the generator's ray caster).

import { mkdtemp, readFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { openMcap } from '../../src/sources/mcap/index';
import { MessageDecoder } from '../../src/sources/decode/index';
import type { CanonicalMessage, FrameTransform } from '../../src/core/messages/index';
import { CDR_FILE, PROTOBUF_FILE, generateRecording, type GenerateReport } from '../../src/cli/demo-recording/generate';
import { McapIndexedReader } from '@mcap/core';
import { pointInRing } from '../../src/cli/demo-tiles/rings';
import { readOsmPbf, type OsmData } from '../../src/cli/demo-tiles/osm-read';
import { LocalFrame } from '../../src/cli/demo-tiles/local-frame';
import { extractBuildings } from '../../src/cli/demo-tiles/buildings';
import { memorySource } from '../../src/sources/mcap/index';
import { defaultDecompressHandlers } from '../../src/sources/mcap/index';
import type { V3 } from './reference-geometry';

export const OSM_INPUT = 'assets/osm/helsinki.osm.pbf';

export interface ShortRecording { dir: string; report: GenerateReport; cdr: Uint8Array; protobuf: Uint8Array }

export async function shortRecording(durationS = 3): Promise<ShortRecording> {
  const dir = await mkdtemp(join(tmpdir(), 'wf-demo-recording-'));
  const report = await generateRecording({ input: OSM_INPUT, outDir: dir, durationS });
  return { dir, report, cdr: await readFile(join(dir, CDR_FILE)), protobuf: await readFile(join(dir, PROTOBUF_FILE)) };
}

export interface Decoded { topic: string; logTime: bigint; schemaName: string; message: CanonicalMessage }

/** Every message decoded to canonical form, plus anything that failed or was skipped. */
export async function decodeAll(bytes: Uint8Array): Promise<{ messages: Decoded[]; problems: string[] }> {
  const rec = await openMcap(bytes);
  const decoder = new MessageDecoder();
  const messages: Decoded[] = [], problems: string[] = [...rec.problems.map((p) => p.message)];
  for await (const m of rec.readMessages()) {
    const r = decoder.decode(m.channel, m.data);
    if (r.status === 'ok') messages.push({ topic: m.topic, logTime: m.logTime, schemaName: m.channel.schemaName, message: r.message });
    else problems.push(`${m.topic}: ${r.reason}`);
  }
  problems.push(...decoder.skipped().map((s) => `${s.topic}: ${s.reason}`));
  return { messages, problems };
}

export function ofKind<K extends CanonicalMessage['kind']>(messages: Decoded[], topic: string, kind: K): (Extract<CanonicalMessage, { kind: K }> & { logTime: bigint })[] {
  return messages.filter((m) => m.topic === topic && m.message.kind === kind).map((m) => ({ ...(m.message as Extract<CanonicalMessage, { kind: K }>), logTime: m.logTime }));
}

// ---- Rigid transforms (textbook quaternion algebra) ----

export type Q = [number, number, number, number];
export interface Rigid { t: V3; q: Q }

export function rotate(q: Q, v: ArrayLike<number>): V3 {
  const [x, y, z, w] = q;
  // v + 2w (u × v) + 2 u × (u × v)
  const cx = y * v[2] - z * v[1], cy = z * v[0] - x * v[2], cz = x * v[1] - y * v[0];
  const ccx = y * cz - z * cy, ccy = z * cx - x * cz, ccz = x * cy - y * cx;
  return [v[0] + 2 * (w * cx + ccx), v[1] + 2 * (w * cy + ccy), v[2] + 2 * (w * cz + ccz)];
}

function qmul(a: Q, b: Q): Q {
  return [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
}

/** a ∘ b: first b, then a. */
export function composeRigid(a: Rigid, b: Rigid): Rigid {
  const r = rotate(a.q, b.t);
  return { t: [a.t[0] + r[0], a.t[1] + r[1], a.t[2] + r[2]], q: qmul(a.q, b.q) };
}

export const apply = (a: Rigid, p: ArrayLike<number>): V3 => { const r = rotate(a.q, p); return [r[0] + a.t[0], r[1] + a.t[1], r[2] + a.t[2]]; };

export const yawOf = (q: Q) => Math.atan2(2 * (q[3] * q[2] + q[0] * q[1]), 1 - 2 * (q[1] * q[1] + q[2] * q[2]));

/** TF samples by 'parent>child' and stamp, exact lookups only (the streams share one time grid). */
export class TfHistory {
  private readonly samples = new Map<string, Map<bigint, Rigid>>();

  constructor(messages: Decoded[]) {
    for (const m of messages) {
      if (m.message.kind !== 'frame-transforms') continue;
      for (const t of m.message.transforms) this.add(t, m.message.isStatic);
    }
  }

  private add(t: FrameTransform, isStatic: boolean): void {
    const key = `${t.parentFrameId}>${t.childFrameId}`;
    let byStamp = this.samples.get(key);
    if (!byStamp) this.samples.set(key, (byStamp = new Map()));
    byStamp.set(isStatic ? -1n : t.stamp, { t: [t.translation.x, t.translation.y, t.translation.z], q: [t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w] });
  }

  get(parent: string, child: string, stamp: bigint): Rigid {
    const byStamp = this.samples.get(`${parent}>${child}`);
    const r = byStamp?.get(-1n) ?? byStamp?.get(stamp);
    if (!r) throw new Error(`no ${parent} -> ${child} at ${stamp}`);
    return r;
  }

  /** map -> base_link at a stamp on the 10 Hz grid (where map -> odom is published). */
  mapFromBase(stamp: bigint): Rigid {
    return composeRigid(this.get('map', 'odom', stamp), this.get('odom', 'base_link', stamp));
  }
}

/** The file's Metadata records by name and its chunk compressions (read with @mcap/core directly). */
export async function summaryOf(bytes: Uint8Array): Promise<{ metadata: Map<string, Map<string, string>>; compressions: Set<string> }> {
  const src = memorySource(bytes);
  const reader = await McapIndexedReader.Initialize({
    readable: { size: async () => BigInt(bytes.byteLength), read: async (o, n) => src.read(Number(o), Number(n)) },
    decompressHandlers: defaultDecompressHandlers(),
  });
  const metadata = new Map<string, Map<string, string>>();
  for await (const m of reader.readMetadata()) metadata.set(m.name, m.metadata);
  return { metadata, compressions: new Set(reader.chunkIndexes.map((c) => c.compression)) };
}

// ---- The city's surfaces, straight from the footprints ----

/** The OSM extract and its building footprints in an ENU frame at (lat, lng, alt). */
export async function cityAt(lat: number, lng: number, alt: number): Promise<{ osm: OsmData; frame: LocalFrame; footprints: Footprint[] }> {
  const osm = await readOsmPbf(OSM_INPUT);
  const frame = new LocalFrame(lat, lng, alt);
  const footprints = extractBuildings(osm, frame).buildings.map((b): Footprint => {
    const xs = b.polygon.outer.map((p) => p[0]), ys = b.polygon.outer.map((p) => p[1]);
    return {
      rings: [b.polygon.outer, ...b.polygon.holes], minHeight: b.vertical.minHeight, height: b.vertical.height,
      box: [Math.min(...xs), Math.min(...ys), Math.max(...xs), Math.max(...ys)],
    };
  });
  return { osm, frame, footprints };
}

export interface Footprint { rings: [number, number][][]; minHeight: number; height: number; box: [number, number, number, number] }

function segmentDistance(p: readonly number[], a: readonly number[], b: readonly number[]): number {
  const ex = b[0] - a[0], ey = b[1] - a[1];
  const l2 = ex * ex + ey * ey;
  const s = l2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / l2)) : 0;
  return Math.hypot(p[0] - a[0] - s * ex, p[1] - a[1] - s * ey);
}

export function edgeDistance(f: Footprint, p: readonly number[]): number {
  let d = Infinity;
  for (const r of f.rings) for (let i = 0; i < r.length; i++) d = Math.min(d, segmentDistance(p, r[i], r[(i + 1) % r.length]));
  return d;
}

export function inside(f: Footprint, p: readonly number[]): boolean {
  const q: [number, number] = [p[0], p[1]];
  return pointInRing(q, f.rings[0]) && !f.rings.slice(1).some((h) => pointInRing(q, h));
}

/** 'ground' | 'wall' | 'roof' when p lies within tol of that surface, else undefined. */
export function surfaceOf(p: V3, footprints: readonly Footprint[], tol: number): string | undefined {
  if (Math.abs(p[2]) <= tol) return 'ground';
  for (const f of footprints) {
    const [x0, y0, x1, y1] = f.box;
    if (p[0] < x0 - tol || p[0] > x1 + tol || p[1] < y0 - tol || p[1] > y1 + tol) continue;
    if (p[2] >= f.minHeight - tol && p[2] <= f.height + tol && edgeDistance(f, p) <= tol) return 'wall';
    const onCap = Math.abs(p[2] - f.height) <= tol || (f.minHeight > 0 && Math.abs(p[2] - f.minHeight) <= tol);
    if (onCap && (inside(f, p) || edgeDistance(f, p) <= tol)) return 'roof';
  }
  return undefined;
}
