import { describe, expect, test } from 'vitest';
import { TfStatusLog, type TfStatus } from '../../src/core/tf/status';

const loop = (child: string, parent: string, stampNs: bigint | null = 1n) =>
  ({ code: 'loop-rejected' as const, origin: 'data' as const, child, parent, stampNs });

describe('TfStatusLog', () => {
  test('repeats of one problem are one entry with a count and the stamp range', () => {
    const log = new TfStatusLog(10);
    log.report(loop('a', 'b', 50n));
    log.report(loop('a', 'b', 10n));
    log.report(loop('a', 'b', 70n));
    const [s] = log.list();
    expect(log.list()).toHaveLength(1);
    expect(s.count).toBe(3);
    expect(s.firstStampNs).toBe(10n);
    expect(s.lastStampNs).toBe(70n);
    expect(s.severity).toBe('error');
  });

  test('different codes, edges or origins are different entries', () => {
    const log = new TfStatusLog(10);
    log.report(loop('a', 'b'));
    log.report(loop('a', 'c'));
    log.report({ ...loop('a', 'b'), origin: 'bridge', sourceId: 'urdf', stampNs: null });
    log.report({ code: 'reparent-rejected', origin: 'data', child: 'a', parent: 'b', existingParent: 'x', stampNs: 1n });
    expect(log.list().map((s) => [s.code, s.origin, s.parent])).toEqual([
      ['loop-rejected', 'data', 'b'], ['loop-rejected', 'data', 'c'], ['loop-rejected', 'bridge', 'b'], ['reparent-rejected', 'data', 'b'],
    ]);
  });

  test('messages name the frames involved, both parents for a re-parent', () => {
    const log = new TfStatusLog(10);
    log.report({ code: 'reparent-rejected', origin: 'data', child: 'laser', parent: 'map', existingParent: 'base_link', stampNs: 1n });
    log.report(loop('map', 'base_link'));
    log.report(loop('x', 'x'));
    log.report({ code: 'invalid-transform', origin: 'data', child: 'c', parent: 'p', stampNs: 1n, detail: 'non-finite translation' });
    log.report({ code: 'static-and-dynamic', origin: 'data', child: 'c', parent: 'p', stampNs: 1n });
    const [re, lp, self, inv, sd] = log.list();
    expect(re.message).toContain('"laser"');
    expect(re.message).toContain('"base_link"');
    expect(re.message).toContain('"map"');
    expect(re.existingParent).toBe('base_link');
    expect(lp.message).toMatch(/"base_link".*"map"|"map".*"base_link"/);
    expect(self.message).toContain('its own parent');
    expect(inv.message).toContain('non-finite translation');
    expect(sd.severity).toBe('warning');
  });

  test('the number of entries is capped; overflow is counted', () => {
    const log = new TfStatusLog(3);
    for (let i = 0; i < 10; i++) log.report(loop(`c${i}`, 'p'));
    log.report(loop('c0', 'p')); // an existing entry still counts
    expect(log.list()).toHaveLength(3);
    expect(log.dropped).toBe(7);
    expect(log.list()[0].count).toBe(2);
    log.clear();
    expect(log.list()).toHaveLength(0);
    expect(log.dropped).toBe(0);
  });

  test('the callback fires once per new entry, not per repeat', () => {
    const seen: TfStatus[] = [];
    const log = new TfStatusLog(10, (s) => seen.push(s));
    log.report(loop('a', 'b'));
    log.report(loop('a', 'b'));
    log.report(loop('a', 'c'));
    expect(seen.map((s) => s.parent)).toEqual(['b', 'c']);
  });

  test('list() returns copies', () => {
    const log = new TfStatusLog(10);
    log.report(loop('a', 'b'));
    log.list()[0].count = 100;
    expect(log.list()[0].count).toBe(1);
  });
});
