import type { CameraMatrices } from '../../core/camera';
import {
  type OrbitState, DEFAULT_CLEARANCE, cameraFromOrbit, clampToGround, orbit, panBySurfaceGrab, rayFromPixel, zoomTowardCursor,
} from '../../core/globe-camera/index';
import type { ResourceRegistry } from '../gpu/resources';

// Mouse and touch-pad controls over a canvas, on the globe camera of core/globe-camera:
//   left-drag           pan: the surface point grabbed under the cursor follows it
//   right- / shift-drag orbit: horizontal turns the heading, vertical the tilt (0°–85°)
//   wheel               zoom toward the point under the cursor (~30 m … ~25,000 km)
// Each input is followed by the ground-collision clamp on the lever it moves (range for pan and
// zoom, tilt for orbit), when the target can say how high the ground under the eye is.
// Ctrl-click is left alone (multi-select). Listeners are owned by the renderer's registry, so
// dispose() removes them.

export interface ControlTarget {
  /** The current camera as an orbit state; undefined (a free look-at camera) disables the controls. */
  getOrbit(): OrbitState | undefined;
  setOrbit(s: OrbitState): void;
  /** Vertical field of view, degrees: rays are cast with the camera the user sees. */
  fovY(): number;
  /**
   * Ground height above the ellipsoid directly under the eye, from the camera height probe
   * (metres; null/undefined while it has no data). Without it the collision clamp is off.
   */
  groundUnderEye?(): number | null | undefined;
  /** Minimum clearance of the eye above that ground, metres (default 8). */
  minClearance?(): number;
}

/** Degrees of heading / tilt per CSS pixel of an orbit drag. */
const ORBIT_DEG_PER_PX = 0.3;
/** Wheel: the range is multiplied by exp(deltaY · this) per CSS pixel of scroll. */
const ZOOM_PER_PX = 0.0015;

export function attachPointerControls(canvas: HTMLCanvasElement, reg: ResourceRegistry, target: ControlTarget): void {
  let drag: { x: number; y: number; orbit: boolean; id: number } | undefined;
  const local = (e: { clientX: number; clientY: number }) => {
    const r = canvas.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top, width: Math.max(r.width, 1), height: Math.max(r.height, 1) };
  };
  // Rays need the camera of the state being edited, not the renderer's last drawn frame (several
  // pointer events can arrive between two frames), so the matrices are built here, in CSS pixels.
  let cam: CameraMatrices | undefined;
  const cameraOf = (s: OrbitState, width: number, height: number) => (cam = cameraFromOrbit(s, width, height, target.fovY(), cam));
  const commit = (next: OrbitState, lever: 'range' | 'tilt') => {
    const ground = target.groundUnderEye?.();
    target.setOrbit(clampToGround(next, ground, target.minClearance?.() ?? DEFAULT_CLEARANCE, { lever }));
  };

  reg.listen<PointerEvent>(canvas, 'pointerdown', (e) => {
    if (drag || (e.button !== 0 && e.button !== 2)) return;
    const p = local(e);
    drag = { x: p.x, y: p.y, orbit: e.button === 2 || e.shiftKey, id: e.pointerId };
    canvas.setPointerCapture?.(e.pointerId);
  });
  reg.listen<PointerEvent>(canvas, 'pointermove', (e) => {
    const s = target.getOrbit();
    if (!drag || !s || e.pointerId !== drag.id) return;
    const p = local(e);
    const dx = p.x - drag.x, dy = p.y - drag.y;
    if (dx === 0 && dy === 0) return;
    if (drag.orbit) {
      commit(orbit(s, dx * ORBIT_DEG_PER_PX, -dy * ORBIT_DEG_PER_PX), 'tilt');
    } else {
      const c = cameraOf(s, p.width, p.height);
      commit(panBySurfaceGrab(s, rayFromPixel(c, drag.x, drag.y), rayFromPixel(c, p.x, p.y)), 'range');
    }
    drag.x = p.x;
    drag.y = p.y;
  });
  const end = (e: PointerEvent) => {
    if (drag && e.pointerId === drag.id) drag = undefined;
  };
  reg.listen(canvas, 'pointerup', end);
  reg.listen(canvas, 'pointercancel', end);
  reg.listen(canvas, 'contextmenu', (e) => e.preventDefault());
  reg.listen<WheelEvent>(
    canvas,
    'wheel',
    (e) => {
      const s = target.getOrbit();
      if (!s) return;
      e.preventDefault();
      const p = local(e);
      // deltaMode 1 = lines, 2 = pages; normalise to pixels.
      const px = e.deltaY * (e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? p.height : 1);
      const ray = rayFromPixel(cameraOf(s, p.width, p.height), p.x, p.y);
      commit(zoomTowardCursor(s, Math.exp(px * ZOOM_PER_PX), ray), 'range');
    },
    { passive: false },
  );
}
