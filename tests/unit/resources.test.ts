import { describe, expect, test, vi } from 'vitest';
import { ResourceRegistry, type ResourceKind, liveResourceCounts } from '../../src/engine/gpu/resources';

// liveResourceCounts() is engine-wide (all registries together), so every check below is a
// difference against a count taken at the start of the test.

const fake = () => ({ destroy: vi.fn() });

function delta(before: Readonly<Record<ResourceKind, number>>): Record<ResourceKind, number> {
  const now = liveResourceCounts();
  return {
    buffer: now.buffer - before.buffer,
    texture: now.texture - before.texture,
    querySet: now.querySet - before.querySet,
    listener: now.listener - before.listener,
  };
}

function fakeTarget() {
  return { addEventListener: vi.fn(), removeEventListener: vi.fn() };
}

describe('ResourceRegistry', () => {
  test('track raises the live counts, release lowers them and destroys exactly once', () => {
    const before = liveResourceCounts();
    const reg = new ResourceRegistry();
    const b1 = fake(), b2 = fake(), t1 = fake();
    expect(reg.track(b1, 'buffer')).toBe(b1);
    reg.track(b2, 'buffer');
    reg.track(t1, 'texture');
    expect(delta(before)).toEqual({ buffer: 2, texture: 1, querySet: 0, listener: 0 });
    expect(reg.count('buffer')).toBe(2);
    expect(reg.count('texture')).toBe(1);
    expect(b1.destroy).not.toHaveBeenCalled();

    reg.release(b1);
    expect(b1.destroy).toHaveBeenCalledTimes(1);
    expect(b2.destroy).not.toHaveBeenCalled();
    expect(delta(before)).toEqual({ buffer: 1, texture: 1, querySet: 0, listener: 0 });
    reg.release(b1); // already released: nothing happens
    expect(b1.destroy).toHaveBeenCalledTimes(1);
    expect(delta(before).buffer).toBe(1);
    expect(reg.count('buffer')).toBe(1);

    reg.releaseAll();
    expect(b2.destroy).toHaveBeenCalledTimes(1);
    expect(t1.destroy).toHaveBeenCalledTimes(1);
    expect(delta(before)).toEqual({ buffer: 0, texture: 0, querySet: 0, listener: 0 });
    reg.releaseAll(); // idempotent
    expect(b2.destroy).toHaveBeenCalledTimes(1);
  });

  test('tracking the same object twice counts it once and destroys it once', () => {
    const before = liveResourceCounts();
    const reg = new ResourceRegistry();
    const b = fake();
    reg.track(b, 'buffer');
    reg.track(b, 'buffer');
    expect(delta(before).buffer).toBe(1);
    expect(reg.count('buffer')).toBe(1);
    reg.releaseAll();
    expect(b.destroy).toHaveBeenCalledTimes(1);
    expect(delta(before).buffer).toBe(0);
  });

  test('release ignores undefined and objects it does not own', () => {
    const before = liveResourceCounts();
    const mine = new ResourceRegistry();
    const other = new ResourceRegistry();
    const b = fake();
    other.track(b, 'buffer');
    mine.release(undefined);
    mine.release(b);
    expect(b.destroy).not.toHaveBeenCalled();
    expect(delta(before).buffer).toBe(1);
    other.release(b);
    expect(b.destroy).toHaveBeenCalledTimes(1);
    expect(delta(before).buffer).toBe(0);
  });

  test('releaseAll(kinds) only releases those kinds', () => {
    const before = liveResourceCounts();
    const reg = new ResourceRegistry();
    const items = { buffer: fake(), texture: fake(), querySet: fake(), listener: fake() };
    for (const [k, v] of Object.entries(items)) reg.track(v, k as ResourceKind);
    expect(delta(before)).toEqual({ buffer: 1, texture: 1, querySet: 1, listener: 1 });
    reg.releaseAll(['texture', 'querySet']);
    expect(items.texture.destroy).toHaveBeenCalledTimes(1);
    expect(items.querySet.destroy).toHaveBeenCalledTimes(1);
    expect(items.buffer.destroy).not.toHaveBeenCalled();
    expect(items.listener.destroy).not.toHaveBeenCalled();
    expect(delta(before)).toEqual({ buffer: 1, texture: 0, querySet: 0, listener: 1 });
    expect([reg.count('buffer'), reg.count('texture'), reg.count('querySet'), reg.count('listener')]).toEqual([1, 0, 0, 1]);
    reg.releaseAll([]);
    expect(items.buffer.destroy).not.toHaveBeenCalled();
    reg.releaseAll();
    expect(delta(before)).toEqual({ buffer: 0, texture: 0, querySet: 0, listener: 0 });
  });

  test('counts are shared by all registries', () => {
    const before = liveResourceCounts();
    const a = new ResourceRegistry(), b = new ResourceRegistry();
    a.track(fake(), 'texture');
    b.track(fake(), 'texture');
    expect(delta(before).texture).toBe(2);
    expect(a.count('texture')).toBe(1);
    a.releaseAll();
    expect(delta(before).texture).toBe(1);
    b.releaseAll();
    expect(delta(before).texture).toBe(0);
  });

  test('liveResourceCounts returns a copy', () => {
    const c = liveResourceCounts() as Record<ResourceKind, number>;
    const buffers = c.buffer;
    c.buffer += 100;
    expect(liveResourceCounts().buffer).toBe(buffers);
  });

  test('listen() adds the listener and removes that same listener on release', () => {
    const before = liveResourceCounts();
    const reg = new ResourceRegistry();
    const target = fakeTarget();
    const fn = vi.fn();
    const opts = { passive: false };
    reg.listen(target, 'wheel', fn, opts);
    expect(target.addEventListener).toHaveBeenCalledExactlyOnceWith('wheel', fn, opts);
    expect(target.removeEventListener).not.toHaveBeenCalled();
    expect(delta(before).listener).toBe(1);
    expect(reg.count('listener')).toBe(1);
    reg.releaseAll(['buffer']);
    expect(target.removeEventListener).not.toHaveBeenCalled();
    reg.releaseAll(['listener']);
    expect(target.removeEventListener).toHaveBeenCalledExactlyOnceWith('wheel', fn);
    expect(delta(before).listener).toBe(0);
  });

  test('listen() on a real EventTarget: events arrive until the registry is released', () => {
    const reg = new ResourceRegistry();
    const target = new EventTarget();
    const a = vi.fn(), b = vi.fn();
    reg.listen(target, 'ping', a);
    reg.listen(target, 'ping', b);
    target.dispatchEvent(new Event('ping'));
    expect([a.mock.calls.length, b.mock.calls.length]).toEqual([1, 1]);
    reg.releaseAll();
    target.dispatchEvent(new Event('ping'));
    expect([a.mock.calls.length, b.mock.calls.length]).toEqual([1, 1]);
  });

  test('buffer / texture / querySet create through the device and track by kind', () => {
    const before = liveResourceCounts();
    const made: { destroy: ReturnType<typeof vi.fn> }[] = [];
    const create = () => {
      const o = fake();
      made.push(o);
      return o;
    };
    const device = { createBuffer: vi.fn(create), createTexture: vi.fn(create), createQuerySet: vi.fn(create) };
    const dev = device as unknown as GPUDevice;
    const reg = new ResourceRegistry();
    const bd = { size: 16, usage: 8 } as GPUBufferDescriptor;
    const td = { size: [4, 4], format: 'rgba8unorm', usage: 16 } as GPUTextureDescriptor;
    const qd = { type: 'timestamp', count: 2 } as GPUQuerySetDescriptor;
    const buf = reg.buffer(dev, bd);
    const tex = reg.texture(dev, td);
    const qs = reg.querySet(dev, qd);
    expect(device.createBuffer).toHaveBeenCalledExactlyOnceWith(bd);
    expect(device.createTexture).toHaveBeenCalledExactlyOnceWith(td);
    expect(device.createQuerySet).toHaveBeenCalledExactlyOnceWith(qd);
    expect([buf, tex, qs]).toEqual(made);
    expect(delta(before)).toEqual({ buffer: 1, texture: 1, querySet: 1, listener: 0 });
    reg.releaseAll(['buffer']);
    expect(made[0].destroy).toHaveBeenCalledTimes(1);
    expect(made[1].destroy).not.toHaveBeenCalled();
    reg.releaseAll();
    for (const m of made) expect(m.destroy).toHaveBeenCalledTimes(1);
    expect(delta(before)).toEqual({ buffer: 0, texture: 0, querySet: 0, listener: 0 });
  });
});
