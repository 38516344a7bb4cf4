import { describe, expect, test } from 'vitest';
import { TfBuffer } from '../../src/core/tf/buffer';
import { tfFrameLines } from '../../src/layers/tf/tf-frame-lines';

const yaw90 = [0, 0, Math.SQRT1_2, Math.SQRT1_2];

describe('tfFrameLines', () => {
  test('triads sit at the frames and point along their rotated axes; links join child to parent', () => {
    const tf = TfBuffer.forFile();
    tf.setTransform({ parent: 'map', child: 'base_link', stampNs: 0n, translation: [1, 2, 0], rotation: yaw90 });
    tf.setTransform({ parent: 'base_link', child: 'lidar', stampNs: 0n, translation: [1, 0, 1], rotation: [0, 0, 0, 1] }, { isStatic: true });
    const r = tfFrameLines(tf, 'map', 0n, { axisLength: 0.5 });
    const at = (f: string) => r.placed.find((p) => p.frame === f)!.position;
    expect(at('map')).toEqual([0, 0, 0]);
    expect(at('base_link')).toEqual([1, 2, 0]);
    // base_link is turned 90° left: its +x (1 m forward) is map +y
    const lidar = at('lidar');
    expect(lidar[0]).toBeCloseTo(1, 12);
    expect(lidar[1]).toBeCloseTo(3, 12);
    expect(lidar[2]).toBeCloseTo(1, 12);
    // segment list: 3 frames × 3 axes + 2 links = 11 segments = 22 vertices
    expect(r.lines.positions.length).toBe(22 * 3);
    // base_link's x axis (segments come 3 per placed frame, x first) ends 0.5 m along map +y
    const k = r.placed.findIndex((p) => p.frame === 'base_link') * 3;
    const s = r.lines.positions.subarray(k * 6, k * 6 + 6);
    expect([...s].map((v) => Math.round(v * 1e6) / 1e6 + 0)).toEqual([1, 2, 0, 1, 2.5, 0]);
    expect([...r.lines.colors.subarray(k * 6, k * 6 + 3)].map((c) => c > 0.5)).toEqual([true, false, false]);
  });

  test('a frame TF cannot place at the time is listed with the reason, the rest still drawn', () => {
    const tf = TfBuffer.forFile();
    tf.setTransform({ parent: 'map', child: 'base_link', stampNs: 5n, translation: [0, 0, 0], rotation: [0, 0, 0, 1] });
    tf.setTransform({ parent: 'other_root', child: 'cam', stampNs: 0n, translation: [0, 0, 0], rotation: [0, 0, 0, 1] }, { isStatic: true });
    const r = tfFrameLines(tf, 'map', 1n);
    expect(r.placed.map((p) => p.frame)).toEqual(['map']);
    expect(r.unplaced.map((u) => u.frame).sort()).toEqual(['base_link', 'cam', 'other_root']);
    expect(r.unplaced.every((u) => u.reason.length > 0)).toBe(true);
  });
});
