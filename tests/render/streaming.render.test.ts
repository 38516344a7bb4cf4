import { describe, expect, test } from 'vitest';
import { useHarness } from '../support/harness';
import { HELSINKI_FLIGHT } from '../../src/scenes/helsinki';

// A scripted flight over Helsinki with a tight tile budget: eviction must happen, the cached
// bytes must stay inside the budget, every request must end (completed, cancelled or failed),
// and nothing may be drawn from a freed buffer (WebGPU would report a destroyed buffer).

const BUDGET = 6 * 2 ** 20;
const session = useHarness();

describe('streaming Helsinki along a scripted flight', () => {
  test('budget kept, requests accounted for, no freed buffer drawn', async () => {
    const r = await session().call('fly', {
      scene: 'helsinki', params: { budget: BUDGET }, width: 240, height: 150, path: HELSINKI_FLIGHT, framesPerLeg: 4, settleMs: 60_000,
    });
    expect(r.errors, r.errors.join('\n')).toEqual([]);
    expect(r.firstSettled && r.endSettled).toBe(true);
    expect(r.maxBytes).toBeLessThanOrEqual(BUDGET);
    expect(r.peakBytes).toBeLessThanOrEqual(BUDGET);
    const c = r.counts;
    expect(c.inFlight).toBe(0);
    expect(c.requested).toBe(c.completed + c.cancelled + c.failed);
    expect(c.completed).toBeGreaterThan(10);
    // The flight needs more than the budget holds: tiles were evicted (and their GPU copies freed).
    expect(c.unloaded).toBeGreaterThan(0);
  });
});
