// TfBuffer: the TF tree of parent_from_child transforms over time, and
// target_from_source lookups through the nearest common ancestor.
//
// Behaviour (decisions are documented where they are made):
// - Static transforms are time-independent and stored apart from the dynamic
//   timelines. A child has one parent; a transform naming a different parent
//   for an existing child is rejected (the tree never silently re-parents), as
//   is one that would close a loop. Rejections are statuses, never throws.
// - Lookups default to zero-order hold (newest sample at or before t); linear
//   interpolation (lerp + slerp) is an option. Past the newest sample both
//   hold it, optionally for at most maxHoldNs; before the oldest there is no
//   answer. A static value also answers before a frame's first dynamic sample.
// - Live streams keep a bounded time window (10 s default) of dynamic samples,
//   measured back from the newest stamp seen on any frame; each frame keeps its
//   latest sample and the one a hold at the window start needs. Files keep
//   everything (windowNs = Infinity). The buffer does not guess when time went
//   backwards: the source compares against latestStampNs and calls clear().
// - Fixed-joint bridges (bridges.ts) fill in frames the data never publishes.

import { TfBridgeRegistry, type FixedJointBridge, type TfBridgeInfo } from './bridges.js';
import { NO_FRAME, TfFrameTable, normalizeFrameName, type TfFrame } from './frames.js';
import { TfStatusLog, type TfSetResult, type TfStatus, type TfStatusCode } from './status.js';
import { TfTimeline, type TimelineRead } from './timeline.js';
import {
  composeTransforms, copyTransform, createTransform, invertTransform, quatNormalize, setIdentityTransform,
  type Transform,
} from './transform.js';

export const DEFAULT_TF_WINDOW_NS = 10_000_000_000n;

export interface TfBufferOptions {
  /**
   * How much dynamic history to keep, measured back from the newest stamp
   * seen. Default 10 s (live streams). `Infinity` or null keeps everything
   * (files: the whole recording is retained and seeks need no re-feeding).
   */
  windowNs?: bigint | number | null;
  /** Default for lookups: how long past a frame's newest sample it still holds. Null = forever. */
  maxHoldNs?: bigint | null;
  /** Cap on distinct frame names (a bounded table even for hostile streams). Default 10 000. */
  maxFrames?: number;
  /** Cap on distinct status entries. Default 256. */
  maxStatuses?: number;
  /** Called once per new status entry (repeats only bump its count). */
  onStatus?: (status: TfStatus) => void;
}

export interface TfTransformInput {
  parent: string;
  child: string;
  /** Nanoseconds (u64 MCAP / ROS time) as bigint; ignored for lookups of static transforms. */
  stampNs: bigint;
  translation: ArrayLike<number>;
  /** Quaternion [x, y, z, w]; normalised on the way in. */
  rotation: ArrayLike<number>;
}

export interface TfSetOptions {
  /** A /tf_static-style transform: one value, valid at all times. */
  isStatic?: boolean;
}

export interface TfLookupOptions {
  /** Lerp + slerp between the samples around t instead of zero-order hold. */
  interpolate?: boolean;
  /** Overrides TfBufferOptions.maxHoldNs for this lookup. */
  maxHoldNs?: bigint | null;
}

/** A time in ns, or 'latest': every edge at its newest sample. */
export type TfLookupTime = bigint | 'latest';

export type TfLookupFailureReason = 'unknown-frame' | 'not-connected' | 'no-data-at-time';
export type TfLookupCode = 'ok' | TfLookupFailureReason;

export interface TfLookupFailure {
  readonly ok: false;
  readonly reason: TfLookupFailureReason;
  /** The frame the failure is about (the unknown one, or the edge child with no data). */
  readonly frame: string;
  readonly message: string;
}

export type TfLookupResult = { readonly ok: true; readonly transform: Transform } | TfLookupFailure;

export interface TfFrameInfo {
  readonly name: string;
  /** Effective parent (from data, else from an active bridge); null for a root. */
  readonly parent: string | null;
  /** The edge to the parent is time-independent (static data or a bridge). */
  readonly isStatic: boolean;
  /** The edge to the parent comes from a fixed-joint bridge. */
  readonly isBridged: boolean;
  /** Newest dynamic sample, null when the frame has none. */
  readonly latestStampNs: bigint | null;
  /** Dynamic samples held for this frame. */
  readonly sampleCount: number;
}

export interface TfBufferStats {
  frames: number;
  dynamicSamples: number;
  staticTransforms: number;
  activeBridges: number;
  approxBytes: number;
}

const LEADING_SLASH = 47;

function toWindow(w: bigint | number | null | undefined): bigint | null {
  if (w === undefined) return DEFAULT_TF_WINDOW_NS;
  if (w === null) return null;
  if (typeof w === 'bigint') return w < 0n ? 0n : w;
  if (w === Infinity) return null;
  if (!Number.isFinite(w) || w < 0) return 0n;
  return BigInt(Math.round(w));
}

export class TfBuffer {
  private readonly table = new TfFrameTable();
  private readonly bridgeRegistry = new TfBridgeRegistry();
  private readonly log: TfStatusLog;
  private windowNs: bigint | null;
  private readonly maxHoldNs: bigint | null;
  private readonly maxFrames: number;
  private newestNs: bigint | null = null;
  private cutoffNs: bigint | null = null;
  private lastSweepNs: bigint | null = null;
  private sweepEveryNs: bigint | null = null;
  // Lookup scratch: reused by every lookup, so the steady state allocates nothing.
  private readonly edge = createTransform();
  private readonly accSource = createTransform();
  private readonly accTarget = createTransform();
  private readonly normQ = new Float64Array(4);
  private failReason: TfLookupFailureReason = 'unknown-frame';
  private failFrame = '';
  private failRead: TimelineRead = 'empty';
  private failTime: TfLookupTime = 0n;

  constructor(options: TfBufferOptions = {}) {
    this.windowNs = toWindow(options.windowNs);
    this.sweepEveryNs = this.windowNs === null ? null : this.windowNs / 4n;
    this.maxHoldNs = options.maxHoldNs ?? null;
    this.maxFrames = options.maxFrames ?? 10_000;
    this.log = new TfStatusLog(options.maxStatuses ?? 256, options.onStatus);
  }

  /** Convenience: a buffer for a recording (no eviction). */
  static forFile(options: Omit<TfBufferOptions, 'windowNs'> = {}): TfBuffer {
    return new TfBuffer({ ...options, windowNs: null });
  }

  /** The dynamic history kept, or null for unbounded. */
  get window(): bigint | null {
    return this.windowNs;
  }

  /** Change the window; a smaller one evicts at once. */
  setWindow(windowNs: bigint | number | null): void {
    this.windowNs = toWindow(windowNs);
    this.sweepEveryNs = this.windowNs === null ? null : this.windowNs / 4n;
    this.cutoffNs = this.windowNs === null || this.newestNs === null ? null : this.newestNs - this.windowNs;
    this.sweep();
  }

  /** Newest dynamic stamp seen since the last clear(); a live client compares against it to spot time going back. */
  get latestStampNs(): bigint | null {
    return this.newestNs;
  }

  /** Bumped on every structural change (a new edge, a bridge change, clear). */
  get structureVersion(): number {
    return this.table.version;
  }

  // ---- Ingest ---------------------------------------------------------------

  /**
   * Add one parent_from_child transform. Returns 'ok' or why it was dropped;
   * every rejection is also recorded in statusList(). Never throws.
   */
  setTransform(input: TfTransformInput, options?: TfSetOptions): TfSetResult {
    const isStatic = options?.isStatic === true;
    const parentName = typeof input.parent === 'string' ? normalizeFrameName(input.parent) : '';
    const childName = typeof input.child === 'string' ? normalizeFrameName(input.child) : '';
    const stamp = input.stampNs;
    const invalid = this.validate(input, parentName, childName);
    if (invalid !== null) {
      return this.report('invalid-transform', childName, parentName, typeof stamp === 'bigint' ? stamp : null, undefined, invalid);
    }
    if (parentName === childName) return this.report('loop-rejected', childName, parentName, stamp);

    let child = this.table.get(childName);
    let parent = this.table.get(parentName);
    const needed = (child ? 0 : 1) + (parent ? 0 : 1);
    if (needed > 0 && this.table.size + needed > this.maxFrames) {
      return this.report('frame-limit', childName, parentName, stamp);
    }
    child ??= this.table.create(childName);
    parent ??= this.table.create(parentName);

    if (child.parent === NO_FRAME) {
      // A new data edge. Only data edges can veto it: bridges yield to data.
      if (this.table.wouldCycle(child.id, parent.id, true)) return this.report('loop-rejected', childName, parentName, stamp);
      child.parent = parent.id;
      child.published = parent.published = true;
      this.table.version++;
      if (!this.bridgeRegistry.isEmpty || child.bridgeParent !== NO_FRAME) {
        this.bridgeRegistry.resolve(this.table, this.log, this.maxFrames);
      }
    } else if (child.parent !== parent.id) {
      return this.report('reparent-rejected', childName, parentName, stamp, this.table.byId(child.parent).name);
    }

    if (isStatic) {
      if (child.staticValue === null) {
        child.staticValue = createTransform(input.translation, this.normQ);
        if (child.timeline !== null) this.report('static-and-dynamic', childName, parentName, stamp);
      } else {
        // A re-sent or updated /tf_static value replaces the old one.
        copyTransform(child.staticValue, { translation: input.translation, rotation: this.normQ });
      }
      child.staticStampNs = stamp;
      return 'ok';
    }

    if (child.timeline === null) {
      child.timeline = new TfTimeline();
      if (child.staticValue !== null) this.report('static-and-dynamic', childName, parentName, stamp);
    }
    child.timeline.insert(stamp, input.translation, this.normQ);
    this.advance(stamp, child);
    return 'ok';
  }

  /**
   * Register a robot description's fixed joints under `sourceId` (replacing
   * any registered before under the same id). They connect frames the data
   * never publishes and never override a published parent. Returns each
   * bridge's state after resolution.
   */
  addFixedJointBridges(bridges: readonly FixedJointBridge[], sourceId: string): TfBridgeInfo[] {
    this.bridgeRegistry.set(sourceId, bridges, this.log);
    this.bridgeRegistry.resolve(this.table, this.log, this.maxFrames);
    return this.bridgeRegistry.list(sourceId);
  }

  /** Drop the bridges of one source; false if none were registered under it. */
  removeFixedJointBridges(sourceId: string): boolean {
    const removed = this.bridgeRegistry.remove(sourceId);
    if (removed) this.bridgeRegistry.resolve(this.table, this.log, this.maxFrames);
    return removed;
  }

  /**
   * Forget the data (for a seek in a live buffer, or time going backwards).
   * Bridges stay registered and reconnect at once, since they come from the
   * robot description, not from the stream. `keepStatic` keeps static
   * transforms (a latched /tf_static that will not be re-sent). Statuses are
   * kept; see clearStatuses().
   */
  clear(options?: { keepStatic?: boolean }): void {
    const kept: { parent: string; child: string; value: Transform; stamp: bigint | null }[] = [];
    if (options?.keepStatic) {
      for (const f of this.table.all) {
        if (f.staticValue !== null && f.parent !== NO_FRAME) {
          kept.push({ parent: this.table.byId(f.parent).name, child: f.name, value: f.staticValue, stamp: f.staticStampNs });
        }
      }
    }
    this.table.clear();
    this.newestNs = this.cutoffNs = this.lastSweepNs = null;
    // Re-adding in the old order keeps the tree as it was (no loops can appear).
    for (const k of kept) {
      const child = this.table.get(k.child) ?? this.table.create(k.child);
      const parent = this.table.get(k.parent) ?? this.table.create(k.parent);
      child.parent = parent.id;
      child.published = parent.published = true;
      child.staticValue = k.value;
      child.staticStampNs = k.stamp;
    }
    this.bridgeRegistry.resolve(this.table, this.log, this.maxFrames);
  }

  clearStatuses(): void {
    this.log.clear();
  }

  // ---- Lookup ---------------------------------------------------------------

  /**
   * target_from_source at `time`: maps coordinates in `source` into `target`.
   * Allocates the result; per-frame code should prefer lookupInto.
   */
  lookup(target: string, source: string, time: TfLookupTime, options?: TfLookupOptions): TfLookupResult {
    const out = createTransform();
    const code = this.lookupInto(out, target, source, time, options);
    return code === 'ok' ? { ok: true, transform: out } : this.lastFailure();
  }

  /**
   * Allocation-free lookup into `out`. Returns 'ok' or the failure reason;
   * lastFailure() then describes it. `out` is untouched on failure.
   */
  lookupInto(out: Transform, target: string, source: string, time: TfLookupTime, options?: TfLookupOptions): TfLookupCode {
    const tName = target.charCodeAt(0) === LEADING_SLASH ? target.slice(1) : target;
    const sName = source.charCodeAt(0) === LEADING_SLASH ? source.slice(1) : source;
    // A frame is always itself, even before any TF arrives (a cloud in the fixed frame draws).
    if (tName === sName) { setIdentityTransform(out); return 'ok'; }
    const tf = this.table.get(tName);
    if (tf === undefined || !tf.known) return this.fail('unknown-frame', tName);
    const sf = this.table.get(sName);
    if (sf === undefined || !sf.known) return this.fail('unknown-frame', sName);

    const ps = this.table.pathToRoot(sf);
    const pt = this.table.pathToRoot(tf);
    if (ps[ps.length - 1] !== pt[pt.length - 1]) return this.fail('not-connected', sName);
    // Strip the shared tail [nearest common ancestor .. root].
    let i = ps.length - 1, j = pt.length - 1;
    while (i >= 0 && j >= 0 && ps[i] === pt[j]) { i--; j--; }

    const interpolate = options?.interpolate === true;
    const maxHold = options?.maxHoldNs !== undefined ? options.maxHoldNs : this.maxHoldNs;
    const accS = setIdentityTransform(this.accSource);
    for (let k = 0; k <= i; k++) {
      if (!this.edgeAt(this.table.byId(ps[k]), time, interpolate, maxHold)) return 'no-data-at-time';
      composeTransforms(accS, this.edge, accS); // ancestor_from_source, built upwards
    }
    const accT = setIdentityTransform(this.accTarget);
    for (let k = 0; k <= j; k++) {
      if (!this.edgeAt(this.table.byId(pt[k]), time, interpolate, maxHold)) return 'no-data-at-time';
      composeTransforms(accT, this.edge, accT);
    }
    // target_from_source = (ancestor_from_target)⁻¹ ∘ ancestor_from_source
    invertTransform(accT, accT);
    composeTransforms(out, accT, accS);
    return 'ok';
  }

  /** Details of the last failed lookupInto (the message is built only here). */
  lastFailure(): TfLookupFailure {
    const frame = this.failFrame;
    let message: string;
    switch (this.failReason) {
      case 'unknown-frame':
        message = `TF frame "${frame}" is unknown (no transform names it)`;
        break;
      case 'not-connected':
        message = `TF frame "${frame}" is not connected to the target frame (no common ancestor)`;
        break;
      default: {
        const at = this.failTime === 'latest' ? 'latest' : `${this.failTime} ns`;
        const why = this.failRead === 'stale' ? 'its newest sample is older than the hold limit'
          : this.failRead === 'before-first' ? 'the time is before its first sample'
            : 'it has no samples';
        message = `TF has no data for "${frame}" at ${at}: ${why}`;
      }
    }
    return { ok: false, reason: this.failReason, frame, message };
  }

  // ---- Introspection --------------------------------------------------------

  /** Every known frame, time-independent (the whole buffer), sorted by name. */
  frames(): TfFrameInfo[] {
    const out: TfFrameInfo[] = [];
    for (const f of this.table.all) {
      if (!f.known) continue;
      const p = f.effectiveParent;
      const bridged = f.parent === NO_FRAME && f.bridgeParent !== NO_FRAME;
      const samples = f.timeline?.size ?? 0;
      out.push({
        name: f.name,
        parent: p === NO_FRAME ? null : this.table.byId(p).name,
        isStatic: bridged || (f.parent !== NO_FRAME && f.staticValue !== null && samples === 0),
        isBridged: bridged,
        latestStampNs: f.timeline?.latestStamp ?? null,
        sampleCount: samples,
      });
    }
    return out.sort((a, b) => (a.name < b.name ? -1 : a.name > b.name ? 1 : 0));
  }

  hasFrame(name: string): boolean {
    return this.table.get(normalizeFrameName(name))?.known === true;
  }

  /** Effective parent of a frame, or null (root or unknown). */
  parentOf(name: string): string | null {
    const f = this.table.get(normalizeFrameName(name));
    if (!f || f.effectiveParent === NO_FRAME) return null;
    return this.table.byId(f.effectiveParent).name;
  }

  bridges(): TfBridgeInfo[] {
    return this.bridgeRegistry.list();
  }

  statusList(): TfStatus[] {
    return this.log.list();
  }

  /** Distinct statuses not kept because the status list was full. */
  get droppedStatuses(): number {
    return this.log.dropped;
  }

  stats(): TfBufferStats {
    let dynamicSamples = 0, staticTransforms = 0, activeBridges = 0, approxBytes = 0;
    for (const f of this.table.all) {
      if (f.timeline) { dynamicSamples += f.timeline.size; approxBytes += f.timeline.approxBytes; }
      if (f.staticValue) staticTransforms++;
      if (f.parent === NO_FRAME && f.bridgeParent !== NO_FRAME) activeBridges++;
      approxBytes += 200 + f.name.length * 2; // record + name, roughly
    }
    return { frames: this.table.size, dynamicSamples, staticTransforms, activeBridges, approxBytes };
  }

  // ---- Internals ------------------------------------------------------------

  // Fills this.edge with parent_from_child of `f` at `time`; false on no data.
  private edgeAt(f: TfFrame, time: TfLookupTime, interpolate: boolean, maxHold: bigint | null): boolean {
    if (f.parent === NO_FRAME) {
      // Only reachable through an active bridge (pathToRoot follows effective parents).
      copyTransform(this.edge, f.bridgeValue!);
      return true;
    }
    const tl = f.timeline;
    if (tl !== null && tl.size > 0) {
      const r = time === 'latest' ? (tl.readLatest(this.edge) ? 'ok' : 'empty') : tl.read(this.edge, time, interpolate, maxHold);
      if (r === 'ok') return true;
      // Before the first dynamic sample a static value (if any) still answers.
      if (r === 'before-first' && f.staticValue !== null) { copyTransform(this.edge, f.staticValue); return true; }
      this.fail('no-data-at-time', f.name, r, time);
      return false;
    }
    if (f.staticValue !== null) { copyTransform(this.edge, f.staticValue); return true; }
    this.fail('no-data-at-time', f.name, 'empty', time);
    return false;
  }

  private fail(reason: TfLookupFailureReason, frame: string, read: TimelineRead = 'empty', time: TfLookupTime = 0n): TfLookupFailureReason {
    this.failReason = reason;
    this.failFrame = frame;
    this.failRead = read;
    this.failTime = time;
    return reason;
  }

  // Track the stream's clock and trim history to the window.
  private advance(stamp: bigint, child: TfFrame): void {
    if (this.newestNs === null || stamp > this.newestNs) {
      this.newestNs = stamp;
      if (this.windowNs !== null) this.cutoffNs = stamp - this.windowNs;
    }
    const cutoff = this.cutoffNs;
    if (cutoff === null) return;
    const tl = child.timeline!;
    // Cheap test first: only trim when the second-oldest sample is already
    // at/before the cutoff, i.e. the oldest is no longer needed.
    if (tl.size >= 2 && tl.stampAt(1) <= cutoff) tl.evictBefore(cutoff);
    // Frames that stopped publishing never get an insert; sweep them now and then.
    if (this.lastSweepNs === null) this.lastSweepNs = this.newestNs;
    else if (this.newestNs - this.lastSweepNs >= this.sweepEveryNs!) this.sweep();
  }

  private sweep(): void {
    this.lastSweepNs = this.newestNs;
    const cutoff = this.cutoffNs;
    if (cutoff === null) return;
    for (const f of this.table.all) f.timeline?.evictBefore(cutoff);
  }

  // Returns an error string for unusable input, else null (and leaves the
  // normalised rotation in this.normQ).
  private validate(input: TfTransformInput, parent: string, child: string): string | null {
    if (parent === '' || child === '') return 'empty frame name';
    if (typeof input.stampNs !== 'bigint') return 'stamp is not a bigint of nanoseconds';
    const t = input.translation;
    if (!t || !Number.isFinite(t[0]) || !Number.isFinite(t[1]) || !Number.isFinite(t[2])) return 'non-finite translation';
    if (!input.rotation || !quatNormalize(this.normQ, input.rotation)) return 'zero or non-finite quaternion';
    return null;
  }

  // Record a status; for rejections, the code is also setTransform's result.
  private report(
    code: TfStatusCode, child: string, parent: string, stamp: bigint | null, existingParent?: string, detail?: string,
  ): TfSetResult {
    this.log.report({
      code, origin: 'data', child, parent, stampNs: stamp,
      ...(existingParent !== undefined ? { existingParent } : {}),
      ...(detail !== undefined ? { detail } : {}),
    });
    return code === 'static-and-dynamic' ? 'ok' : (code as TfSetResult);
  }
}
