// The frame table: one record per frame name, its edge to its parent, and a
// cached path to the root.
//
// Each frame has at most one parent (a tree, as in ROS TF). The edge comes
// from the data (a static value and/or a dynamic timeline, same parent) or,
// only when the data publishes no parent for that child, from a fixed-joint
// bridge. Lookups walk root paths, so those are cached per frame and
// invalidated all at once by a version counter bumped on any parent change —
// structure changes are rare (a new frame), samples are not.

import type { Transform } from './transform.js';
import type { TfTimeline } from './timeline.js';

export const NO_FRAME = -1;

/**
 * ROS 1 data often spells frames "/base_link" and ROS 2 "base_link"; TF treats
 * them as one frame, so a single leading slash is dropped everywhere a frame
 * name enters the buffer (transforms, bridges and lookups alike).
 */
export function normalizeFrameName(name: string): string {
  return name.charCodeAt(0) === 47 ? name.slice(1) : name;
}

export class TfFrame {
  /** Parent from the data (static and/or dynamic), or NO_FRAME. */
  parent = NO_FRAME;
  staticValue: Transform | null = null;
  staticStampNs: bigint | null = null;
  timeline: TfTimeline | null = null;
  /** Parent from an active fixed-joint bridge; used only while `parent` is NO_FRAME. */
  bridgeParent = NO_FRAME;
  bridgeValue: Transform | null = null;
  /** Named by published data (as parent or child). */
  published = false;
  /** Named by a registered bridge (active or not). */
  inBridge = false;
  // Root path cache: [this, parent, grandparent, ..., root].
  path: number[] = [];
  pathVersion = -1;

  constructor(readonly id: number, readonly name: string) {}

  get effectiveParent(): number {
    return this.parent !== NO_FRAME ? this.parent : this.bridgeParent;
  }

  get known(): boolean {
    return this.published || this.inBridge;
  }
}

export class TfFrameTable {
  private readonly byName = new Map<string, TfFrame>();
  readonly all: TfFrame[] = [];
  /** Bumped whenever any frame's effective parent changes; invalidates paths. */
  version = 0;

  get size(): number {
    return this.all.length;
  }

  get(name: string): TfFrame | undefined {
    return this.byName.get(name);
  }

  create(name: string): TfFrame {
    const f = new TfFrame(this.all.length, name);
    this.byName.set(name, f);
    this.all.push(f);
    return f;
  }

  byId(id: number): TfFrame {
    return this.all[id];
  }

  /**
   * Would giving `child` the parent `parent` close a cycle? True when `parent`
   * is `child` or already descends from it. `publishedOnly` walks data edges
   * only (bridges yield to data, so they must not veto it).
   */
  wouldCycle(child: number, parent: number, publishedOnly: boolean): boolean {
    let id = parent;
    for (let guard = 0; id !== NO_FRAME && guard <= this.all.length; guard++) {
      if (id === child) return true;
      const f = this.all[id];
      id = publishedOnly ? f.parent : f.effectiveParent;
    }
    return false;
  }

  /** [frame, parent, ..., root] as ids; cached until the tree changes. */
  pathToRoot(f: TfFrame): number[] {
    if (f.pathVersion === this.version) return f.path;
    const path = f.path;
    path.length = 0;
    let id = f.id;
    // The guard only matters if a bug ever let a cycle in: fail closed, not forever.
    while (id !== NO_FRAME && path.length <= this.all.length) {
      path.push(id);
      id = this.all[id].effectiveParent;
    }
    f.pathVersion = this.version;
    return path;
  }

  clear(): void {
    this.byName.clear();
    this.all.length = 0;
    this.version++;
  }
}
