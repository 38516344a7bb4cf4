// Errors a recording can raise. Both carry enough to show the user a precise status
// ("the file is cut short at byte 1,234,567") instead of a stack trace.

/** The bytes are not a valid MCAP at `offset` (truncated, corrupt, absurd length, ...). */
export class McapFormatError extends Error {
  override readonly name = 'McapFormatError';
  constructor(
    /** Byte offset in the file of the record (or read) that failed. */
    readonly offset: number,
    readonly reason: string,
    options?: { cause?: unknown },
  ) {
    super(`${reason} (at byte offset ${offset})`, options);
  }
}

/** The bytes could not be fetched (HTTP status, network failure, server without ranges). */
export class ByteSourceError extends Error {
  override readonly name = 'ByteSourceError';
  constructor(message: string, options?: { cause?: unknown }) {
    super(message, options);
  }
}

export function errorMessage(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}
