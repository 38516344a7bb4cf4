// Reconnect delays: exponential from `initialMs`, capped at `maxMs`, with "equal jitter" (half
// the delay fixed, half random) so many viewers dropped by one server restart do not all come
// back in the same millisecond. `random` is injectable so tests get exact delays.

export interface BackoffOptions {
  /** First delay, ms (default 500). */
  initialMs?: number;
  /** Largest delay, ms (default 10 000). */
  maxMs?: number;
  /** In [0, 1]; 1 gives the full delay (default Math.random). */
  random?: () => number;
}

export function backoffDelayMs(attempt: number, options: BackoffOptions = {}): number {
  const initial = options.initialMs ?? 500;
  const max = options.maxMs ?? 10_000;
  const base = Math.min(max, initial * 2 ** Math.max(0, attempt));
  const r = Math.min(1, Math.max(0, (options.random ?? Math.random)()));
  return base / 2 + (base / 2) * r;
}
