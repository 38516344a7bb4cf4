import type { GlobeView } from '../../core/camera';
import { orbitView, panView, zoomView } from '../../core/camera-motion';
import type { ResourceRegistry } from '../gpu/resources';

// Mouse and touch-pad controls over a canvas: drag pans, right/ctrl-drag orbits, wheel zooms.
// Listeners are owned by the renderer's registry, so dispose() removes them.

export interface ControlTarget {
  getGlobeView(): GlobeView | undefined;
  setGlobeView(v: GlobeView): void;
  /** Ground metres per CSS pixel at the looked-at point. */
  metresPerPixel(): number;
}

export function attachPointerControls(canvas: HTMLCanvasElement, reg: ResourceRegistry, target: ControlTarget): void {
  let drag: { x: number; y: number; orbit: boolean } | undefined;
  reg.listen<PointerEvent>(canvas, 'pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, orbit: e.button === 2 || e.ctrlKey || e.shiftKey };
    canvas.setPointerCapture?.(e.pointerId);
  });
  reg.listen<PointerEvent>(canvas, 'pointermove', (e) => {
    const v = target.getGlobeView();
    if (!drag || !v) return;
    const dx = e.clientX - drag.x;
    const dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    target.setGlobeView(drag.orbit ? orbitView(v, dx * 0.3, -dy * 0.3) : panView(v, dx, dy, target.metresPerPixel()));
  });
  const end = () => (drag = undefined);
  reg.listen(canvas, 'pointerup', end);
  reg.listen(canvas, 'pointercancel', end);
  reg.listen(canvas, 'contextmenu', (e) => e.preventDefault());
  reg.listen<WheelEvent>(
    canvas,
    'wheel',
    (e) => {
      const v = target.getGlobeView();
      if (!v) return;
      e.preventDefault();
      target.setGlobeView(zoomView(v, Math.exp(e.deltaY * 0.0015)));
    },
    { passive: false },
  );
}
