import { describe, expect, test } from 'vitest';
import { imageToPng } from '../../src/cli/harness-driver';
import { useHarness } from '../support/harness';
import { compareWithGolden } from '../support/golden';

const session = useHarness();

describe('camera flights', () => {
  test('flyTo lands on its target and a setCamera interrupts a flight', async () => {
    const target = { lat: 60.1712, lng: 24.9415, altitude: 20, range: 350, heading: 120, tilt: 40 };
    const r = await session().call('flyToCheck', target);
    expect(r.landed).toBe(true);
    expect(r.final!.lat).toBeCloseTo(target.lat, 9);
    expect(r.final!.lng).toBeCloseTo(target.lng, 9);
    expect(r.final!.range).toBeCloseTo(target.range, 6);
    expect(r.final!.heading).toBeCloseTo(target.heading, 6);
    expect(r.final!.tilt).toBeCloseTo(target.tilt, 6);
    expect(r.interruptedResult).toBe(false);
    expect(r.frames).toBeGreaterThan(3); // the flight was animated, not a jump
  });
});

describe('lifecycle', () => {
  test('creating and disposing 20 renderers leaves the live counts at their baseline', async () => {
    const r = await session().call('lifecycle', 20);
    // Sanity: the renderers really held resources and listeners while alive.
    expect(r.peak.buffer).toBeGreaterThan(r.afterShared.buffer + 20);
    expect(r.peak.texture).toBeGreaterThan(r.afterShared.texture + 20);
    expect(r.peak.listener).toBeGreaterThan(r.afterShared.listener);
    expect(r.afterDispose).toEqual(r.afterShared);
    expect(r.end).toEqual(r.baseline);
    expect(r.sharedDeviceStillUsable, 'a renderer destroyed a device it was lent').toBe(true);
  });

  test('after a forced device.destroy() the view recovers and matches its golden', async () => {
    const r = await session().call('deviceLoss', { scene: 'globe', width: 256, height: 160 });
    expect(r.events[0]).toMatch(/^lost:/);
    expect(r.events).toContain('restored');
    expect(r.generationAfter).toBe(r.generationBefore + 1);
    const before = compareWithGolden('globe', imageToPng(r.before));
    expect(before.ok, before.message).toBe(true);
    const after = compareWithGolden('globe', imageToPng(r.after));
    expect(after.ok, `after recovery: ${after.message}`).toBe(true);
  });
});
