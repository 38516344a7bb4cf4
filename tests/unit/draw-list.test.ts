import { describe, expect, test, vi } from 'vitest';
import { DrawList } from '../../src/layers/common/draw-list';

describe('DrawList', () => {
  const setup = () => {
    const bound = { drawIndexed: vi.fn() };
    const pass = { drawIndexed: vi.fn() } as unknown as GPURenderPassEncoder & { drawIndexed: ReturnType<typeof vi.fn> };
    return { bound, pass };
  };

  test("'raw': the first draw goes through the bound pipeline (sets state), the rest straight to the pass", () => {
    const { bound, pass } = setup();
    const list = new DrawList(1); // grows past its capacity
    list.push(36, 0, 0, 0);
    list.push(36, 36, 24, 1);
    list.push(6, 72, 48, 2);
    list.record(bound, pass);
    expect(bound.drawIndexed.mock.calls).toEqual([[36, 1, 0, 0, 0]]);
    expect(pass.drawIndexed.mock.calls).toEqual([[36, 1, 36, 24, 1], [6, 1, 72, 48, 2]]);
  });

  test("'typegpu': every draw through the bound pipeline; clear() empties the list", () => {
    const { bound, pass } = setup();
    const list = new DrawList(4);
    list.push(3, 0, 0, 0);
    list.push(3, 3, 0, 1);
    list.record(bound, pass, 'typegpu');
    expect(bound.drawIndexed).toHaveBeenCalledTimes(2);
    expect(pass.drawIndexed).not.toHaveBeenCalled();
    list.clear();
    expect(list.length).toBe(0);
    list.record(bound, pass);
    expect(bound.drawIndexed).toHaveBeenCalledTimes(2);
  });
});
