import { describe, expect, test, vi } from 'vitest';
import { FrameStatsTracker, median } from '../../src/engine/frame/frame-stats';

describe('median', () => {
  test('odd, even, empty, single', () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([9, -4, 7, 1, 100])).toBe(7);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(median([10, 0])).toBe(5);
    expect(median([])).toBe(0);
    expect(median([42])).toBe(42);
  });

  test('sorts numerically (not as strings) and leaves the input alone', () => {
    const xs = [10, 9, 100, 2, 1000];
    expect(median(xs)).toBe(10); // string order would give "100"
    expect(xs).toEqual([10, 9, 100, 2, 1000]);
  });

  test('one outlier does not move it', () => {
    expect(median([16, 16.5, 17, 250, 16.2])).toBe(16.5);
  });
});

describe('FrameStatsTracker', () => {
  test('fresh tracker: zeros and gpuMs null', () => {
    const s = new FrameStatsTracker().snapshot(0);
    expect(s).toEqual({ frames: 0, frameMs: 0, cpuMs: 0, gpuMs: null, fps: 0 });
  });

  test('gpuMs stays null until a GPU time arrives; null times are ignored', () => {
    const t = new FrameStatsTracker();
    t.frameSubmitted(0, 1);
    t.gpuTime(null);
    expect(t.snapshot(10).gpuMs).toBeNull();
    t.gpuTime(3);
    expect(t.snapshot(10).gpuMs).toBe(3);
    t.gpuTime(null);
    t.gpuTime(5);
    t.gpuTime(4);
    expect(t.snapshot(10).gpuMs).toBe(4);
    expect(t.recentGpu(2)).toEqual([5, 4]);
  });

  test('fps counts the frames submitted during the last 1000 ms before `now`', () => {
    const t = new FrameStatsTracker();
    // 20 frames, one every 100 ms, at 50, 150, ..., 1950 ms.
    for (let k = 0; k < 20; k++) t.frameSubmitted(50 + 100 * k, 1);
    expect(t.snapshot(2000).fps).toBe(10); // 1050 ... 1950
    expect(t.snapshot(2500).fps).toBe(5); // 1550 ... 1950
    expect(t.snapshot(5000).fps).toBe(0); // idle: nothing drawn lately
    expect(t.snapshot(2000).frames).toBe(20);
  });

  test('fps is not capped by the 60-frame median window (120 Hz display)', () => {
    const t = new FrameStatsTracker();
    const dt = 1000 / 120;
    for (let k = 0; k < 240; k++) t.frameSubmitted(k * dt, 2);
    // Half a frame after the last one, frames 120 ... 239 lie within the last 1000 ms.
    const now = 239.5 * dt;
    expect(t.snapshot(now).fps).toBe(120);
    expect(t.snapshot(now).frames).toBe(240);
  });

  test('medians use the last 60 frames', () => {
    const t = new FrameStatsTracker();
    for (let k = 1; k <= 100; k++) {
      t.frameSubmitted(k, 1000 + k);
      t.frameDone(k);
      t.gpuTime(2 * k);
    }
    const s = t.snapshot(100);
    // Window 41 ... 100: median (70 + 71) / 2.
    expect(s.frameMs).toBe(70.5);
    expect(s.cpuMs).toBe(1070.5);
    expect(s.gpuMs).toBe(141);
    expect(s.frames).toBe(100);
    expect(t.lastCpuMs).toBe(1100);
  });

  test('the GPU history for benchmarks is longer than the window and capped at 1000', () => {
    const t = new FrameStatsTracker();
    for (let k = 0; k < 1200; k++) t.gpuTime(k);
    expect(t.recentGpu(3)).toEqual([1197, 1198, 1199]);
    const all = t.recentGpu(5000);
    expect(all).toHaveLength(1000);
    expect(all[0]).toBe(200);
  });

  test('snapshot() defaults `now` to performance.now()', () => {
    const spy = vi.spyOn(performance, 'now').mockReturnValue(10_000);
    try {
      const t = new FrameStatsTracker();
      t.frameSubmitted(9_500, 1);
      t.frameSubmitted(8_000, 1);
      expect(t.snapshot().fps).toBe(1);
    } finally {
      spy.mockRestore();
    }
  });
});
