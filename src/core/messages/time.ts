// Times in canonical messages are bigint nanoseconds (since the Unix epoch for stamps, or a
// span for durations). Sensor stamps are u64 nanoseconds on the wire and exceed 2^53, so a
// double would silently lose the last digits that order messages.

export type Time = bigint;
export type Duration = bigint;

export const NS_PER_SECOND = 1_000_000_000n;

/** Seconds + nanoseconds (either may be a number or bigint) to nanoseconds. */
export function timeFromParts(sec: number | bigint, nsec: number | bigint): Time {
  return BigInt(sec) * NS_PER_SECOND + BigInt(nsec);
}

/** Nanoseconds to floating seconds, for display and animation maths only. */
export function timeToSeconds(t: Time): number {
  const s = t / NS_PER_SECOND;
  return Number(s) + Number(t - s * NS_PER_SECOND) / 1e9;
}

/** Splits nanoseconds into whole seconds and the nanosecond remainder (remainder >= 0). */
export function timeToParts(t: Time): { sec: number; nsec: number } {
  let s = t / NS_PER_SECOND;
  let r = t - s * NS_PER_SECOND;
  if (r < 0n) { s -= 1n; r += NS_PER_SECOND; }
  return { sec: Number(s), nsec: Number(r) };
}
