import type { FrameStats } from '../engine/frame/frame-stats';

const ms = (v: number) => `${v.toFixed(v < 10 ? 2 : 1)} ms`;

/** The stats readout: fps, frame, CPU encode and GPU times (n/a without timestamp queries). */
export function formatStats(s: FrameStats, adapter: string, size: { width: number; height: number }, eyeAltitude?: number): string {
  return [
    ...(eyeAltitude !== undefined ? [`eye ${eyeAltitude >= 10_000 ? `${(eyeAltitude / 1000).toFixed(0)} km` : `${eyeAltitude.toFixed(0)} m`} above the ellipsoid`] : []),
    `${s.fps} fps · frame ${ms(s.frameMs)}`,
    `cpu encode ${ms(s.cpuMs)} · gpu ${s.gpuMs === null ? 'n/a' : ms(s.gpuMs)}`,
    `${s.frames} frames · ${size.width}×${size.height}`,
    adapter,
  ].join('\n');
}

interface TilesStats {
  selected: number;
  drawn: number;
  uploaded: number;
  gpuBytes: number;
  cachedBytes: number;
  budgetBytes: number;
  uploads: number;
  uploadMs: number;
}

const mb = (b: number) => `${(b / 2 ** 20).toFixed(1)} MB`;

/** One line per layer that reports tile statistics. */
export function formatLayerStats(layers: ReadonlyArray<{ id: string; stats?: unknown; busy?(): boolean }>): string[] {
  const out: string[] = [];
  for (const l of layers) {
    const s = l.stats as Partial<TilesStats> | undefined;
    if (!s || s.selected === undefined) continue;
    const loading = l.busy?.() ? ' · loading…' : '';
    out.push(
      `${l.id}: ${s.selected} selected · ${s.uploaded} on GPU · draws ${s.drawn}/${s.uploaded}${loading}`,
      `  memory ${mb(s.gpuBytes ?? 0)} ours · ${mb(s.cachedBytes ?? 0)} cached of ${mb(s.budgetBytes ?? 0)} budget · built ${s.uploads} in ${(s.uploadMs ?? 0).toFixed(0)} ms`,
    );
  }
  return out;
}
