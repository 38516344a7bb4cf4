// Getting a GPUDevice: only through navigator.gpu (browser or Deno) or a device the caller
// gives, so the same engine runs in Chromium and headless in Deno on a GPU machine.

export class WebGPUUnavailableError extends Error {
  constructor(reason: string) {
    super(`WebGPU is not available: ${reason}`);
    this.name = 'WebGPUUnavailableError';
  }
}

export interface AdapterSummary {
  vendor: string;
  architecture: string;
  device: string;
  description: string;
}

export interface AcquiredDevice {
  device: GPUDevice;
  adapter: AdapterSummary;
  timestamps: boolean;
}

export function summarizeAdapter(info: GPUAdapterInfo | undefined): AdapterSummary {
  return {
    vendor: info?.vendor ?? '',
    architecture: info?.architecture ?? '',
    device: info?.device ?? '',
    description: info?.description ?? '',
  };
}

export function adapterLabel(a: AdapterSummary): string {
  return [a.vendor, a.architecture, a.device, a.description].filter(Boolean).join(' ') || 'unknown adapter';
}

/** Requests an adapter and a device, with timestamp queries where the adapter has them. */
export async function acquireDevice(opts: { powerPreference?: GPUPowerPreference } = {}): Promise<AcquiredDevice> {
  const gpu = (globalThis.navigator as Navigator | undefined)?.gpu;
  if (!gpu) throw new WebGPUUnavailableError('navigator.gpu is missing (this browser or runtime has no WebGPU)');
  const adapter = await gpu.requestAdapter({ powerPreference: opts.powerPreference ?? 'high-performance' });
  if (!adapter) throw new WebGPUUnavailableError('no GPU adapter was found');
  const timestamps = adapter.features.has('timestamp-query');
  const device = await adapter.requestDevice({
    requiredFeatures: timestamps ? ['timestamp-query'] : [],
    // Point clouds bind their own bytes as one storage buffer: ask for what the adapter has
    // (the defaults stop at 128 MiB, 8 M points of 16 bytes).
    requiredLimits: {
      maxStorageBufferBindingSize: adapter.limits.maxStorageBufferBindingSize,
      maxBufferSize: adapter.limits.maxBufferSize,
    },
    label: 'worldframe',
  });
  return { device, adapter: summarizeAdapter(adapter.info), timestamps };
}

/** Wraps a caller's device: its features decide whether GPU timing is available. */
export function adoptDevice(device: GPUDevice): AcquiredDevice {
  const info = (device as GPUDevice & { adapterInfo?: GPUAdapterInfo }).adapterInfo;
  return { device, adapter: summarizeAdapter(info), timestamps: device.features.has('timestamp-query') };
}
