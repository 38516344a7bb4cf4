// Fixed-joint bridges: rigid parent→child transforms taken from a robot
// description (URDF fixed joints) for frames the data never publishes — e.g.
// a gripper bolted to an arm flange whose mount exists only in the URDF.
//
// Bridges live in their own registry, not in the data: they are time-
// independent, survive TfBuffer.clear() (a seek or reload must not lose the
// robot's rigid mounts), and are re-resolved against the data's tree whenever
// its structure changes. The data always wins: a bridge is used for a child
// only while no published transform names a parent for that child, whether the
// data arrived before or after the bridge was registered.

import { NO_FRAME, normalizeFrameName, type TfFrame, type TfFrameTable } from './frames.js';
import { createTransform, quatNormalize, type Transform } from './transform.js';
import type { TfStatusLog } from './status.js';

export interface FixedJointBridge {
  parent: string;
  child: string;
  translation: ArrayLike<number>;
  /** Quaternion [x, y, z, w]; normalised on registration. */
  rotation: ArrayLike<number>;
}

/**
 * - active: connects child to parent now.
 * - shadowed: the data publishes a parent for this child; the bridge is unused.
 * - duplicate: an earlier bridge already connects the same child to the same parent.
 * - conflict: an earlier bridge connects the same child to a different parent.
 * - loop: using it would make a frame its own ancestor.
 * - invalid: empty names or unusable numbers.
 * - frame-limit: the frame table is full.
 */
export type TfBridgeState = 'active' | 'shadowed' | 'duplicate' | 'conflict' | 'loop' | 'invalid' | 'frame-limit';

export interface TfBridgeInfo {
  readonly sourceId: string;
  readonly parent: string;
  readonly child: string;
  readonly state: TfBridgeState;
}

interface StoredBridge {
  readonly sourceId: string;
  readonly parent: string;
  readonly child: string;
  readonly value: Transform;
  state: TfBridgeState;
}

function isValid(b: FixedJointBridge, q: Float64Array): boolean {
  if (typeof b.parent !== 'string' || typeof b.child !== 'string') return false;
  if (normalizeFrameName(b.parent) === '' || normalizeFrameName(b.child) === '') return false;
  const t = b.translation;
  if (!t || !Number.isFinite(t[0]) || !Number.isFinite(t[1]) || !Number.isFinite(t[2])) return false;
  return !!b.rotation && quatNormalize(q, b.rotation);
}

export class TfBridgeRegistry {
  // Map iteration order = registration order, which decides who wins a conflict.
  private readonly sources = new Map<string, StoredBridge[]>();

  get isEmpty(): boolean {
    return this.sources.size === 0;
  }

  /**
   * Register (or re-register, replacing) the bridges of one source. Invalid
   * entries are kept as 'invalid' so the listing explains them.
   */
  set(sourceId: string, bridges: readonly FixedJointBridge[], log: TfStatusLog): void {
    const stored: StoredBridge[] = [];
    for (const b of bridges) {
      const value = createTransform(b.translation, [0, 0, 0, 1]);
      const ok = isValid(b, value.rotation);
      const entry: StoredBridge = {
        sourceId,
        parent: typeof b.parent === 'string' ? normalizeFrameName(b.parent) : String(b.parent),
        child: typeof b.child === 'string' ? normalizeFrameName(b.child) : String(b.child),
        value,
        // 'active' is a placeholder until resolve(); it makes the first real state a transition.
        state: ok ? 'active' : 'invalid',
      };
      if (!ok) {
        log.report({
          code: 'invalid-transform', origin: 'bridge', sourceId, child: entry.child, parent: entry.parent,
          stampNs: null, detail: 'empty frame name, non-finite translation or unusable quaternion',
        });
      }
      stored.push(entry);
    }
    // Re-registering moves the source to the end of the priority order, like a new one.
    this.sources.delete(sourceId);
    this.sources.set(sourceId, stored);
  }

  remove(sourceId: string): boolean {
    return this.sources.delete(sourceId);
  }

  clear(): void {
    this.sources.clear();
  }

  list(sourceId?: string): TfBridgeInfo[] {
    const out: TfBridgeInfo[] = [];
    for (const group of this.sources.values()) {
      for (const b of group) if (sourceId === undefined || b.sourceId === sourceId) out.push({ sourceId: b.sourceId, parent: b.parent, child: b.child, state: b.state });
    }
    return out;
  }

  /**
   * Re-derive every bridge edge from scratch against the current data edges.
   * Greedy in registration order, each accepted bridge checked for cycles
   * against data + earlier bridges, so the resulting tree is always acyclic.
   * Problems are reported once, when a bridge first enters that state.
   */
  resolve(table: TfFrameTable, log: TfStatusLog, maxFrames: number): void {
    for (const f of table.all) {
      f.bridgeParent = NO_FRAME;
      f.bridgeValue = null;
      f.inBridge = false;
    }
    for (const group of this.sources.values()) {
      for (const b of group) {
        const before = b.state;
        if (before === 'invalid') continue;
        const child = this.frame(table, b.child, maxFrames);
        const parent = child && this.frame(table, b.parent, maxFrames);
        if (!child || !parent) {
          if (before !== 'frame-limit') {
            log.report({ code: 'frame-limit', origin: 'bridge', sourceId: b.sourceId, child: b.child, parent: b.parent, stampNs: null });
          }
          b.state = 'frame-limit';
          continue;
        }
        child.inBridge = parent.inBridge = true;
        if (child.parent !== NO_FRAME) {
          b.state = 'shadowed';
        } else if (child.bridgeParent !== NO_FRAME) {
          b.state = child.bridgeParent === parent.id ? 'duplicate' : 'conflict';
          if (b.state === 'conflict' && before !== 'conflict') {
            log.report({
              code: 'reparent-rejected', origin: 'bridge', sourceId: b.sourceId, child: b.child, parent: b.parent,
              existingParent: table.byId(child.bridgeParent).name, stampNs: null,
            });
          }
        } else if (table.wouldCycle(child.id, parent.id, false)) {
          b.state = 'loop';
          if (before !== 'loop') {
            log.report({ code: 'loop-rejected', origin: 'bridge', sourceId: b.sourceId, child: b.child, parent: b.parent, stampNs: null });
          }
        } else {
          b.state = 'active';
          child.bridgeParent = parent.id;
          child.bridgeValue = b.value;
        }
      }
    }
    table.version++;
  }

  private frame(table: TfFrameTable, name: string, maxFrames: number): TfFrame | null {
    return table.get(name) ?? (table.size < maxFrames ? table.create(name) : null);
  }
}
