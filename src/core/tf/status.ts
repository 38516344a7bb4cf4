// Why a transform was refused or is suspicious, kept for the viewer to show.
//
// The TF hot path never throws: a bad transform is dropped and reported here
// instead, and everything else keeps working ("never silent"). Reports are
// de-duplicated by (code, origin, edge, detail) with a count, so a stream that
// repeats the same bad transform at 100 Hz costs one entry, and the number of
// distinct entries is capped so a hostile stream cannot grow memory forever.

export type TfStatusCode =
  /** The transform would make a frame its own ancestor. */
  | 'loop-rejected'
  /** The child already hangs under a different parent. */
  | 'reparent-rejected'
  /** Empty frame name, non-finite numbers, a zero quaternion, a non-bigint stamp. */
  | 'invalid-transform'
  /** The frame table is full (see TfBufferOptions.maxFrames). */
  | 'frame-limit'
  /** Accepted, but the same child arrives both as static and as dynamic. */
  | 'static-and-dynamic';

/** What setTransform returns: 'ok' or the reason the transform was dropped. */
export type TfSetResult = 'ok' | 'loop-rejected' | 'reparent-rejected' | 'invalid-transform' | 'frame-limit';

export type TfStatusSeverity = 'error' | 'warning';

export interface TfStatus {
  readonly code: TfStatusCode;
  readonly severity: TfStatusSeverity;
  /** 'data' for published transforms, 'bridge' for fixed-joint bridges. */
  readonly origin: 'data' | 'bridge';
  /** For bridges: the sourceId they were registered under. */
  readonly sourceId?: string;
  readonly child: string;
  readonly parent: string;
  /** For re-parent conflicts: the parent the child already has. */
  readonly existingParent?: string;
  readonly message: string;
  /** How many times this exact problem occurred. */
  count: number;
  /** Stamps of the first and latest offending transform (null for bridges). */
  firstStampNs: bigint | null;
  lastStampNs: bigint | null;
}

export interface TfStatusReport {
  code: TfStatusCode;
  origin: 'data' | 'bridge';
  sourceId?: string;
  child: string;
  parent: string;
  existingParent?: string;
  stampNs: bigint | null;
  detail?: string;
}

const SEVERITY: Record<TfStatusCode, TfStatusSeverity> = {
  'loop-rejected': 'error',
  'reparent-rejected': 'error',
  'invalid-transform': 'error',
  'frame-limit': 'error',
  'static-and-dynamic': 'warning',
};

function describe(r: TfStatusReport): string {
  const who = r.origin === 'bridge' ? `fixed-joint bridge (${r.sourceId ?? '?'})` : 'transform';
  const edge = `"${r.parent}" → "${r.child}"`;
  switch (r.code) {
    case 'loop-rejected':
      return r.parent === r.child
        ? `TF loop: ${who} makes "${r.child}" its own parent; rejected`
        : `TF loop: ${who} ${edge} rejected — "${r.parent}" already lies below "${r.child}"`;
    case 'reparent-rejected':
      return `TF re-parent: "${r.child}" already has parent "${r.existingParent ?? '?'}"; ${who} from "${r.parent}" rejected`;
    case 'invalid-transform':
      return `TF invalid ${who} ${edge}: ${r.detail ?? 'bad values'}; rejected`;
    case 'frame-limit':
      return `TF frame limit reached; ${who} ${edge} rejected`;
    case 'static-and-dynamic':
      return `TF "${r.child}" is published both as static and as dynamic; dynamic samples answer where they exist, the static value before them`;
  }
}

export class TfStatusLog {
  private readonly entries = new Map<string, TfStatus>();
  private droppedCount = 0;

  constructor(
    private readonly maxEntries: number,
    private readonly onStatus?: (status: TfStatus) => void,
  ) {}

  /** Record one occurrence. The callback fires only for a new entry, not for repeats. */
  report(r: TfStatusReport): TfStatus | null {
    const key = `${r.code}\u0000${r.origin}\u0000${r.sourceId ?? ''}\u0000${r.child}\u0000${r.parent}\u0000${r.detail ?? ''}`;
    const existing = this.entries.get(key);
    if (existing) {
      existing.count++;
      if (r.stampNs !== null) {
        existing.lastStampNs = r.stampNs;
        if (existing.firstStampNs === null || r.stampNs < existing.firstStampNs) existing.firstStampNs = r.stampNs;
      }
      return existing;
    }
    if (this.entries.size >= this.maxEntries) {
      this.droppedCount++;
      return null;
    }
    const status: TfStatus = {
      code: r.code,
      severity: SEVERITY[r.code],
      origin: r.origin,
      ...(r.sourceId !== undefined ? { sourceId: r.sourceId } : {}),
      child: r.child,
      parent: r.parent,
      ...(r.existingParent !== undefined ? { existingParent: r.existingParent } : {}),
      message: describe(r),
      count: 1,
      firstStampNs: r.stampNs,
      lastStampNs: r.stampNs,
    };
    this.entries.set(key, status);
    if (this.onStatus) {
      // A throwing listener must not break ingestion: surface its error on
      // its own turn instead of unwinding through setTransform.
      try { this.onStatus(status); } catch (err) { queueMicrotask(() => { throw err; }); }
    }
    return status;
  }

  /** Entries in first-seen order (copies, so callers can't bump the counts). */
  list(): TfStatus[] {
    return Array.from(this.entries.values(), (s) => ({ ...s }));
  }

  /** Distinct problems not recorded because the log was full. */
  get dropped(): number {
    return this.droppedCount;
  }

  clear(): void {
    this.entries.clear();
    this.droppedCount = 0;
  }
}
