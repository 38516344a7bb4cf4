import { describe, expect, test } from 'vitest';
import { NO_FRAME, TfFrameTable, normalizeFrameName } from '../../src/core/tf/frames';

/** a chain root <- a <- b <- c, plus a bridged d under c. */
function table() {
  const t = new TfFrameTable();
  const [root, a, b, c, d] = ['root', 'a', 'b', 'c', 'd'].map((n) => t.create(n));
  a.parent = root.id; b.parent = a.id; c.parent = b.id;
  d.bridgeParent = c.id;
  t.version++;
  return { t, root, a, b, c, d };
}

describe('normalizeFrameName', () => {
  test('drops exactly one leading slash', () => {
    expect(normalizeFrameName('/base_link')).toBe('base_link');
    expect(normalizeFrameName('base_link')).toBe('base_link');
    expect(normalizeFrameName('//x')).toBe('/x');
    expect(normalizeFrameName('a/b')).toBe('a/b');
    expect(normalizeFrameName('')).toBe('');
  });
});

describe('TfFrameTable', () => {
  test('paths run from the frame to the root, through bridges', () => {
    const { t, root, a, b, c, d } = table();
    expect(t.pathToRoot(d)).toEqual([d.id, c.id, b.id, a.id, root.id]);
    expect(t.pathToRoot(root)).toEqual([root.id]);
    expect(d.effectiveParent).toBe(c.id);
    expect(root.effectiveParent).toBe(NO_FRAME);
  });

  test('a data parent takes precedence over a bridge parent', () => {
    const { t, a, d } = table();
    d.parent = a.id;
    t.version++;
    expect(t.pathToRoot(d)[1]).toBe(a.id);
  });

  test('paths are cached until the version changes', () => {
    const { t, root, a, c } = table();
    const first = t.pathToRoot(c);
    expect(t.pathToRoot(c)).toBe(first);
    const other = t.create('other');
    a.parent = other.id; // changed without bumping: the stale cache is still served
    expect(t.pathToRoot(c)).toEqual([c.id, c.id - 1, a.id, root.id]);
    t.version++;
    expect(t.pathToRoot(c)).toEqual([c.id, c.id - 1, a.id, other.id]);
  });

  test('wouldCycle sees loops through data edges, and through bridges unless told not to', () => {
    const { t, root, a, c, d } = table();
    expect(t.wouldCycle(root.id, c.id, true)).toBe(true); // root under c
    expect(t.wouldCycle(a.id, a.id, true)).toBe(true); // self
    expect(t.wouldCycle(c.id, root.id, true)).toBe(false);
    // root under d: d reaches root only through its bridge.
    expect(t.wouldCycle(root.id, d.id, false)).toBe(true);
    expect(t.wouldCycle(root.id, d.id, true)).toBe(false);
  });

  test('get/create/clear', () => {
    const { t } = table();
    expect(t.get('b')?.name).toBe('b');
    expect(t.get('nope')).toBeUndefined();
    expect(t.size).toBe(5);
    const v = t.version;
    t.clear();
    expect(t.size).toBe(0);
    expect(t.get('b')).toBeUndefined();
    expect(t.version).toBeGreaterThan(v);
  });

  test('a frame is known once data or a bridge names it', () => {
    const t = new TfFrameTable();
    const f = t.create('x');
    expect(f.known).toBe(false);
    f.inBridge = true;
    expect(f.known).toBe(true);
    f.inBridge = false; f.published = true;
    expect(f.known).toBe(true);
  });
});
