import { describe, expect, test } from 'vitest';
import { formatStats } from '../../src/app/stats-text';
import type { FrameStats } from '../../src/engine/frame/frame-stats';

const stats = (over: Partial<FrameStats> = {}): FrameStats => ({ frames: 1234, frameMs: 16.66, cpuMs: 1.234, gpuMs: null, fps: 60, ...over });
const size = { width: 1920, height: 1080 };

describe('formatStats', () => {
  test('without GPU timestamps: gpu n/a, the full four-line readout', () => {
    expect(formatStats(stats(), 'Fake Adapter (test)', size)).toBe(
      ['60 fps · frame 16.7 ms', 'cpu encode 1.23 ms · gpu n/a', '1234 frames · 1920×1080', 'Fake Adapter (test)'].join('\n'),
    );
  });

  test('with a GPU time: a millisecond figure, two decimals under 10 ms, one above', () => {
    const small = formatStats(stats({ gpuMs: 3.14159 }), 'a', size).split('\n')[1];
    expect(small).toBe('cpu encode 1.23 ms · gpu 3.14 ms');
    const large = formatStats(stats({ gpuMs: 12.345 }), 'a', size).split('\n')[1];
    expect(large).toBe('cpu encode 1.23 ms · gpu 12.3 ms');
    expect(formatStats(stats({ gpuMs: 12.345 }), 'a', size)).not.toContain('n/a');
  });

  test('a GPU time of 0 is a time, not missing', () => {
    expect(formatStats(stats({ gpuMs: 0 }), 'a', size).split('\n')[1]).toBe('cpu encode 1.23 ms · gpu 0.00 ms');
  });

  test('fps and frame counts are shown as given (idle: 0 fps)', () => {
    const lines = formatStats(stats({ fps: 0, frames: 0, frameMs: 0, cpuMs: 0 }), 'gpu', { width: 300, height: 150 }).split('\n');
    expect(lines[0]).toBe('0 fps · frame 0.00 ms');
    expect(lines[2]).toBe('0 frames · 300×150');
    expect(formatStats(stats({ fps: 144 }), 'gpu', size).split('\n')[0]).toMatch(/^144 fps · /);
  });
});
