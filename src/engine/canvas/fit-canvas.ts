import type { ResourceRegistry } from '../gpu/resources';

// Keeps a canvas's drawing buffer at its CSS size × the pixel ratio, through a ResizeObserver
// owned by the registry (so dispose() disconnects it).

export function fitCanvas(
  canvas: HTMLCanvasElement,
  reg: ResourceRegistry,
  resize: (cssWidth: number, cssHeight: number, pixelRatio: number) => void,
  pixelRatio: () => number,
): void {
  const fit = () => {
    const rect = canvas.getBoundingClientRect();
    if (rect.width > 0 && rect.height > 0) resize(rect.width, rect.height, pixelRatio());
  };
  if (typeof ResizeObserver !== 'undefined') {
    const ro = new ResizeObserver(fit);
    ro.observe(canvas);
    reg.track({ destroy: () => ro.disconnect() }, 'listener');
  }
  fit();
}
