import { describe, expect, test, vi } from 'vitest';
import { FrameGraph, PASS_NAMES } from '../../src/engine/frame/frame-graph';
import type { FrameInfo } from '../../src/engine/frame/frame-info';

const frame = { index: 7 } as unknown as FrameInfo;
const encoder = { label: 'enc' } as unknown as GPUCommandEncoder;
const noError = (owner: string, err: unknown) => {
  throw new Error(`unexpected hook error from ${owner}: ${String(err)}`);
};

describe('FrameGraph', () => {
  test('the pass order is fixed', () => {
    expect(PASS_NAMES).toEqual(['prepare', 'compute', 'shadow', 'scene', 'screen', 'composite', 'overlay', 'probe']);
  });

  test('hooks run by order, ties in insertion order, and get the pass arguments', () => {
    const g = new FrameGraph();
    const log: string[] = [];
    g.hook('prepare', 'a', () => log.push('a0'));
    g.hook('prepare', 'b', () => log.push('b5'), 5);
    g.hook('prepare', 'c', () => log.push('c-3'), -3);
    g.hook('prepare', 'd', () => log.push('d0'));
    g.hook('prepare', 'e', () => log.push('e5'), 5);
    g.hook('prepare', 'f', (f) => log.push(`f0:${f.index}`), 0);
    g.run('prepare', noError, frame);
    expect(log).toEqual(['c-3', 'a0', 'd0', 'f0:7', 'b5', 'e5']);
    expect(g.owners('prepare')).toEqual(['c', 'a', 'd', 'f', 'b', 'e']);
  });

  test('encoder passes forward every argument', () => {
    const g = new FrameGraph();
    const fn = vi.fn();
    g.hook('compute', 'x', fn);
    g.run('compute', noError, encoder, frame);
    expect(fn).toHaveBeenCalledExactlyOnceWith(encoder, frame);
  });

  test('passes are independent', () => {
    const g = new FrameGraph();
    const scene = vi.fn();
    const overlay = vi.fn();
    g.hook('scene', 'x', scene);
    g.hook('overlay', 'x', overlay);
    g.run('scene', noError, {} as GPURenderPassEncoder, frame);
    expect(scene).toHaveBeenCalledTimes(1);
    expect(overlay).not.toHaveBeenCalled();
    g.run('shadow', noError, encoder, frame); // a pass with no hooks is fine
  });

  test('the returned function removes exactly that hook, and only once', () => {
    const g = new FrameGraph();
    const log: string[] = [];
    const f = () => log.push('f');
    const offA = g.hook('prepare', 'same', f);
    g.hook('prepare', 'same', f); // the same function again: a separate registration
    g.hook('prepare', 'other', () => log.push('o'));
    offA();
    g.run('prepare', noError, frame);
    expect(log).toEqual(['f', 'o']);
    offA(); // second call: no-op, must not remove the other registration
    log.length = 0;
    g.run('prepare', noError, frame);
    expect(log).toEqual(['f', 'o']);
    expect(g.owners('prepare')).toEqual(['same', 'other']);
  });

  test('removeOwner drops that owner from every pass and nobody else', () => {
    const g = new FrameGraph();
    const mine = vi.fn();
    const theirs = vi.fn();
    g.hook('prepare', 'layer-1', mine);
    g.hook('scene', 'layer-1', mine);
    g.hook('scene', 'layer-2', theirs);
    g.hook('overlay', 'layer-1', mine);
    g.removeOwner('layer-1');
    for (const p of ['prepare', 'scene', 'overlay'] as const) g.run(p, noError, ...([{}, frame] as [never, never]));
    expect(mine).not.toHaveBeenCalled();
    expect(theirs).toHaveBeenCalledTimes(1);
    expect(g.has('prepare')).toBe(false);
    expect(g.has('scene')).toBe(true);
    expect(g.has('overlay')).toBe(false);
    expect(g.owners('scene')).toEqual(['layer-2']);
  });

  test('a throwing hook is reported with its owner; later hooks still run', () => {
    const g = new FrameGraph();
    const log: string[] = [];
    const boom = new Error('boom');
    g.hook('prepare', 'first', () => log.push('first'));
    g.hook('prepare', 'bad', () => {
      throw boom;
    });
    g.hook('prepare', 'last', () => log.push('last'), 1);
    g.hook('prepare', 'bad-too', () => {
      throw 'string thrown';
    }, 2);
    const onError = vi.fn();
    expect(() => g.run('prepare', onError, frame)).not.toThrow();
    expect(log).toEqual(['first', 'last']);
    expect(onError.mock.calls).toEqual([['bad', boom], ['bad-too', 'string thrown']]);
    // The failing hook stays registered: it is reported again next frame.
    g.run('prepare', onError, frame);
    expect(onError).toHaveBeenCalledTimes(4);
  });

  test('has() follows adding and removing', () => {
    const g = new FrameGraph();
    for (const p of PASS_NAMES) expect(g.has(p)).toBe(false);
    const off = g.hook('screen', 'x', () => {});
    expect(g.has('screen')).toBe(true);
    expect(g.has('composite')).toBe(false);
    off();
    expect(g.has('screen')).toBe(false);
    g.hook('composite', 'y', () => {});
    g.clear();
    expect(g.has('composite')).toBe(false);
    expect(g.owners('composite')).toEqual([]);
  });

  test('a hook that removes itself while running does not make the next hook skip the frame', () => {
    const g = new FrameGraph();
    const log: string[] = [];
    const off = g.hook('overlay', 'once', () => {
      log.push('once');
      off();
    });
    g.hook('overlay', 'next', () => log.push('next'));
    g.hook('overlay', 'last', () => log.push('last'));
    g.run('overlay', noError, {} as GPURenderPassEncoder, frame);
    expect(log).toEqual(['once', 'next', 'last']);
    log.length = 0;
    g.run('overlay', noError, {} as GPURenderPassEncoder, frame);
    expect(log).toEqual(['next', 'last']);
  });

  test('a hook that adds an earlier-ordered hook mid-run is not run twice', () => {
    const g = new FrameGraph();
    const log: string[] = [];
    let added = false;
    g.hook('prepare', 'adder', () => {
      log.push('adder');
      if (!added) {
        added = true;
        g.hook('prepare', 'early', () => log.push('early'), -10);
      }
    });
    g.hook('prepare', 'tail', () => log.push('tail'));
    g.run('prepare', noError, frame);
    expect(log.filter((x) => x === 'adder')).toHaveLength(1);
    expect(log).toContain('tail');
    log.length = 0;
    g.run('prepare', noError, frame);
    expect(log).toEqual(['early', 'adder', 'tail']);
  });

  test('hooks added after a removeOwner still register', () => {
    const g = new FrameGraph();
    g.hook('prepare', 'a', () => {});
    g.removeOwner('a');
    const fn = vi.fn();
    g.hook('prepare', 'a', fn);
    g.run('prepare', noError, frame);
    expect(fn).toHaveBeenCalledTimes(1);
  });
});
