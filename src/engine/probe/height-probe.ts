import { createCameraMatrices, type CameraMatrices } from '../../core/camera';
import { enuToEcefMatrix } from '../../core/enu';
import { lookAt, multiply } from '../../core/mat4';
import { orthographicReversedZ } from '../../core/projection';
import { ecefToGeodetic } from '../../core/wgs84';
import type { ResourceRegistry } from '../gpu/resources';

// The camera's ground probe: a tiny top-down orthographic depth render of whatever layers
// call "ground" (the tiles), in a column under the eye, read back asynchronously. Its answer —
// the height of the highest surface below the eye — keeps the camera above buildings and the
// near plane honest. One frame late at worst; no answer (null) when nothing is under the eye.

export const PROBE_TEXELS = 8;
const ROW_BYTES = 256; // 8 texels × 4 bytes, padded to the copy alignment

export interface ProbePlan {
  camera: CameraMatrices;
  /** Ellipsoid height of the probe's top plane, and the depth range below it. */
  top: number;
  near: number;
  far: number;
}

/** Where the probe looks: a column of side `2·half` around the eye, from above it down to deep below. */
export function planProbe(eye: ArrayLike<number>, out: CameraMatrices = createCameraMatrices()): ProbePlan {
  const g = ecefToGeodetic(eye[0], eye[1], eye[2]);
  const half = Math.max(2, 0.01 * Math.max(g.height, 0));
  const top = g.height + 200;
  const near = 0;
  const far = Math.max(g.height + 11_000, 12_000) + 200;
  const enu = enuToEcefMatrix(g.lat, g.lon, top);
  const from = [enu[12], enu[13], enu[14]];
  const to = [enu[12] - enu[8], enu[13] - enu[9], enu[14] - enu[10]];
  lookAt(out.view, from, to, [enu[4], enu[5], enu[6]]);
  orthographicReversedZ(-half, half, -half, half, near, far, out.proj);
  multiply(out.viewProj, out.proj, out.view);
  out.eye.set(from);
  out.width = PROBE_TEXELS;
  out.height = PROBE_TEXELS;
  out.near = near;
  out.far = far;
  return { camera: out, top, near, far };
}

/** The height of the highest surface the probe saw, from its reversed-Z depths (0 = nothing). */
export function groundFromDepths(depths: ArrayLike<number>, plan: Pick<ProbePlan, 'top' | 'near' | 'far'>): number | null {
  let d = 0;
  for (let i = 0; i < depths.length; i++) d = Math.max(d, depths[i]);
  if (d <= 0) return null;
  // Orthographic reversed-Z: depth 1 at `near` below the top plane, 0 at `far`.
  const below = plan.far - d * (plan.far - plan.near);
  return plan.top - below;
}

export class HeightProbe {
  readonly #depth: GPUTexture;
  readonly #free: GPUBuffer[];
  #plan: ProbePlan | undefined;
  readonly #camera = createCameraMatrices();

  /** The probe's camera (one object, updated in place by begin()). */
  get camera(): CameraMatrices {
    return this.#camera;
  }
  /** Ellipsoid height of the ground under the eye, or null when unknown. */
  groundHeight: number | null = null;

  constructor(device: GPUDevice, reg: ResourceRegistry) {
    this.#depth = reg.texture(device, {
      label: 'height-probe',
      size: [PROBE_TEXELS, PROBE_TEXELS],
      format: 'depth32float',
      usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC,
    });
    const buffer = () => reg.buffer(device, { label: 'height-probe-read', size: ROW_BYTES * PROBE_TEXELS, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    this.#free = [buffer(), buffer()];
  }

  /** Starts the probe pass for this eye; returns the pass and the probe camera, or null if busy. */
  begin(encoder: GPUCommandEncoder, eye: ArrayLike<number>): { pass: GPURenderPassEncoder; camera: CameraMatrices } | null {
    if (this.#free.length === 0) return null; // both read-backs still in flight
    this.#plan = planProbe(eye, this.#camera);
    const pass = encoder.beginRenderPass({
      label: 'height-probe',
      colorAttachments: [],
      depthStencilAttachment: { view: this.#depth.createView(), depthClearValue: 0, depthLoadOp: 'clear', depthStoreOp: 'store' },
    });
    return { pass, camera: this.#plan.camera };
  }

  /** Ends the pass and queues the copy; call `read` after submit. */
  end(encoder: GPUCommandEncoder, pass: GPURenderPassEncoder): () => void {
    pass.end();
    const buffer = this.#free.pop()!;
    encoder.copyTextureToBuffer({ texture: this.#depth, aspect: 'depth-only' }, { buffer, bytesPerRow: ROW_BYTES }, [PROBE_TEXELS, PROBE_TEXELS]);
    const plan = { ...this.#plan! };
    return () => {
      buffer.mapAsync(GPUMapMode.READ).then(
        () => {
          const all = new Float32Array(buffer.getMappedRange().slice(0));
          buffer.unmap();
          this.#free.push(buffer);
          const depths: number[] = [];
          for (let y = 0; y < PROBE_TEXELS; y++) for (let x = 0; x < PROBE_TEXELS; x++) depths.push(all[(y * ROW_BYTES) / 4 + x]);
          this.groundHeight = groundFromDepths(depths, plan);
        },
        () => undefined, // device lost mid-read: the probe is rebuilt with the device
      );
    };
  }
}
