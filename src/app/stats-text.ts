import type { FrameStats } from '../engine/frame/frame-stats';

const ms = (v: number) => `${v.toFixed(v < 10 ? 2 : 1)} ms`;

/** The stats readout: fps, frame, CPU encode and GPU times (n/a without timestamp queries). */
export function formatStats(s: FrameStats, adapter: string, size: { width: number; height: number }): string {
  return [
    `${s.fps} fps · frame ${ms(s.frameMs)}`,
    `cpu encode ${ms(s.cpuMs)} · gpu ${s.gpuMs === null ? 'n/a' : ms(s.gpuMs)}`,
    `${s.frames} frames · ${size.width}×${size.height}`,
    adapter,
  ].join('\n');
}
