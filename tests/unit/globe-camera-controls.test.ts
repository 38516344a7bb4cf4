import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import { attachPointerControls, type ControlTarget } from '../../src/engine/canvas/pointer-controls';
import { ResourceRegistry } from '../../src/engine/gpu/resources';
import { type OrbitState, eyeOf, globeViewFromOrbit, orbitFromGlobeView } from '../../src/core/globe-camera/index';
import { DEG, ELL } from '../support/reference-geometry';

// The pointer controls over a stand-in canvas (no DOM): the events are plain objects, and the
// effects are checked with math.gl references (projection of the grabbed point, eye heights).

const W = 800, H = 600, FOV = 45;
const LEFT = 20, TOP = 10; // the canvas is not at the page origin

type Handler = (e: unknown) => void;
function fakeCanvas() {
  const handlers = new Map<string, Set<Handler>>();
  const canvas = {
    addEventListener: (t: string, f: Handler) => (handlers.get(t) ?? handlers.set(t, new Set()).get(t)!).add(f),
    removeEventListener: (t: string, f: Handler) => handlers.get(t)?.delete(f),
    getBoundingClientRect: () => ({ left: LEFT, top: TOP, width: W, height: H }),
    setPointerCapture: () => {},
  };
  const fire = (type: string, e: Record<string, unknown>) => {
    let prevented = false;
    const ev = { pointerId: 1, button: 0, shiftKey: false, ctrlKey: false, deltaMode: 0, ...e, preventDefault: () => (prevented = true) };
    for (const f of handlers.get(type) ?? []) f(ev);
    return prevented;
  };
  return { canvas: canvas as unknown as HTMLCanvasElement, fire, count: () => [...handlers.values()].reduce((n, s) => n + s.size, 0) };
}

function setup(initial: OrbitState | undefined, ground?: () => number | null) {
  const { canvas, fire, count } = fakeCanvas();
  const reg = new ResourceRegistry();
  const box = { state: initial, sets: 0 };
  const target: ControlTarget = {
    getOrbit: () => box.state,
    setOrbit: (s) => { box.state = s; box.sets++; },
    fovY: () => FOV,
    groundUnderEye: ground,
  };
  attachPointerControls(canvas, reg, target);
  return { box, fire, reg, count };
}

function projectRef(s: OrbitState, p: ArrayLike<number>) {
  const e = eyeOf(s);
  const v = new Matrix4().lookAt({ eye: [e[0], e[1], e[2]], center: [s.center[0], s.center[1], s.center[2]], up: [s.up[0], s.up[1], s.up[2]] });
  const q = [0, 1, 2].map((r) => v[r] * p[0] + v[4 + r] * p[1] + v[8 + r] * p[2] + v[12 + r]);
  const tan = Math.tan((FOV * DEG) / 2);
  return { x: ((q[0] / (-q[2] * tan * (W / H)) + 1) / 2) * W, y: ((1 - q[1] / (-q[2] * tan)) / 2) * H };
}

/** The ground point (ellipsoid, height 0) under a canvas pixel, by bisection along the reference ray. */
function groundUnder(s: OrbitState, x: number, y: number): number[] {
  const e = eyeOf(s);
  const v = new Matrix4().lookAt({ eye: [e[0], e[1], e[2]], center: [s.center[0], s.center[1], s.center[2]], up: [s.up[0], s.up[1], s.up[2]] });
  const tan = Math.tan((FOV * DEG) / 2);
  const cx = ((2 * x) / W - 1) * tan * (W / H), cy = (1 - (2 * y) / H) * tan;
  const d = [0, 1, 2].map((i) => cx * v[i * 4] + cy * v[i * 4 + 1] - v[i * 4 + 2]);
  const at = (t: number) => [e[0] + t * d[0], e[1] + t * d[1], e[2] + t * d[2]];
  let lo = 0, hi = 1e5;
  for (let k = 0; k < 200; k++) {
    const m = (lo + hi) / 2;
    if (ELL.cartesianToCartographic(at(m))[2] > 0) lo = m; else hi = m;
  }
  return at((lo + hi) / 2);
}

const street = orbitFromGlobeView({ lat: 60.1699, lng: 24.9384, altitude: 0, range: 400, heading: 0, tilt: 50 });
const angleDiff = (a: number, b: number) => Math.abs(((a - b + 540) % 360) - 180);

describe('pointer controls', () => {
  test('left-drag grabs the surface: the point under the press follows the pointer', () => {
    const { box, fire } = setup(street);
    const grabbed = groundUnder(street, 300, 400);
    fire('pointerdown', { clientX: LEFT + 300, clientY: TOP + 400 });
    for (const [x, y] of [[320, 410], [360, 430], [420, 460], [500, 380]]) {
      fire('pointermove', { clientX: LEFT + x, clientY: TOP + y });
      const p = projectRef(box.state!, grabbed);
      expect(Math.hypot(p.x - x, p.y - y)).toBeLessThan(0.05);
    }
    fire('pointerup', {});
    const before = box.state;
    fire('pointermove', { clientX: LEFT + 10, clientY: TOP + 10 });
    expect(box.state).toBe(before); // released: moves do nothing
  });

  test.each<[string, Record<string, unknown>]>([['right-drag', { button: 2 }], ['shift-drag', { shiftKey: true }]])(
    '%s orbits: horizontal turns the heading, vertical the tilt; the centre stays',
    (_n, mods) => {
      const { box, fire } = setup(street);
      fire('pointerdown', { clientX: LEFT + 400, clientY: TOP + 300, ...mods });
      fire('pointermove', { clientX: LEFT + 500, clientY: TOP + 300, ...mods });
      const g = globeViewFromOrbit(box.state!);
      expect(angleDiff(g.heading, 30)).toBeLessThan(1e-9); // 100 px · 0.3°/px
      expect(g.tilt).toBeCloseTo(50, 9);
      fire('pointermove', { clientX: LEFT + 500, clientY: TOP + 200, ...mods });
      expect(globeViewFromOrbit(box.state!).tilt).toBeCloseTo(80, 9); // drag up tilts toward the horizon
      fire('pointermove', { clientX: LEFT + 500, clientY: TOP + 100, ...mods });
      expect(globeViewFromOrbit(box.state!).tilt).toBeCloseTo(85, 9); // clamped
      expect(box.state!.center).toEqual(street.center);
    },
  );

  test('ctrl-left-drag is a pan, not an orbit (Ctrl-click is left for selection)', () => {
    const { box, fire } = setup(street);
    fire('pointerdown', { clientX: LEFT + 400, clientY: TOP + 300, ctrlKey: true });
    fire('pointermove', { clientX: LEFT + 500, clientY: TOP + 300, ctrlKey: true });
    expect(box.state!.center).not.toEqual(street.center);
    // An orbit would have turned 30°; a pan east only turns "north" by the meridians converging.
    expect(angleDiff(globeViewFromOrbit(box.state!).heading, 0)).toBeLessThan(0.01);
  });

  test('the wheel zooms toward the cursor and prevents page scrolling', () => {
    const { box, fire } = setup(street);
    const grabbed = groundUnder(street, 650, 450);
    const prevented = fire('wheel', { clientX: LEFT + 650, clientY: TOP + 450, deltaY: -200 });
    expect(prevented).toBe(true);
    expect(box.state!.range).toBeCloseTo(400 * Math.exp(-0.3), 6);
    const p = projectRef(box.state!, grabbed);
    expect(Math.hypot(p.x - 650, p.y - 450)).toBeLessThan(0.05);
    fire('wheel', { clientX: LEFT + 650, clientY: TOP + 450, deltaY: 3, deltaMode: 1 }); // 3 lines
    expect(box.state!.range).toBeCloseTo(400 * Math.exp(-0.3 + 48 * 0.0015), 6);
  });

  test('with a probe, zooming in stops above the ground under the eye', () => {
    const roof = 120;
    const { box, fire } = setup(street, () => roof);
    for (let i = 0; i < 30; i++) fire('wheel', { clientX: LEFT + 400, clientY: TOP + 300, deltaY: -300 });
    const h = ELL.cartesianToCartographic([...eyeOf(box.state!)])[2];
    expect(h).toBeGreaterThanOrEqual(roof + 8 - 1e-6);
    expect(h).toBeLessThan(roof + 8 + 1e-3);
  });

  test('a look-at camera (no orbit) disables the controls; dispose removes the listeners', () => {
    const { box, fire, reg, count } = setup(undefined);
    fire('pointerdown', { clientX: LEFT + 400, clientY: TOP + 300 });
    fire('pointermove', { clientX: LEFT + 450, clientY: TOP + 300 });
    expect(fire('wheel', { clientX: LEFT + 400, clientY: TOP + 300, deltaY: -100 })).toBe(false);
    expect(box.sets).toBe(0);
    expect(count()).toBeGreaterThan(0);
    reg.releaseAll();
    expect(count()).toBe(0);
  });
});
