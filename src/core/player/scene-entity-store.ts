// Scene entities at a playhead, built by replaying scene updates in ingest-time order
// (deletions, then replace-by-id adds). Lifetimes are anchored to the ingest time of the update
// that added the entity, not to entity.stamp: live streams stamp entities on the sensor's
// clock, a different epoch from the player's, and comparing across epochs would expire
// everything on arrival (or never). Deletions compare stamps on the entity clock, as the
// scene-update schema defines them. A forward seek folds only the new updates; a backward
// seek rebuilds from the start, because a lifetime-0 entity from any earlier update may still
// be alive.

import type { SceneEntity, SceneUpdate, Time } from '../messages/index.js';
import { lastIndexAtOrBefore } from './time-search.js';

export interface IngestedSceneUpdate { ingestNs: Time; update: SceneUpdate }

export interface LiveEntity {
  entity: SceneEntity;
  /** Ingest time of the update that added it: the lifetime anchor. */
  anchorNs: Time;
  /** anchorNs + lifetime; undefined for lifetime 0 (lives until replaced or deleted). */
  expiresNs: Time | undefined;
}

export interface SceneEntityStoreStats {
  /** Backward seeks (or out-of-order ingests) that replayed from the start. */
  rebuilds: number;
  /** Updates folded in total, across rebuilds. */
  folded: number;
}

const byIngest = (u: IngestedSceneUpdate) => u.ingestNs;

export class SceneEntityStore {
  private readonly updates: IngestedSceneUpdate[] = [];
  private readonly live = new Map<string, LiveEntity>();
  /** Updates [0, cursor) are folded into `live`. */
  private cursor = 0;
  private timeNs: Time | undefined;
  private readonly counters: SceneEntityStoreStats = { rebuilds: 0, folded: 0 };

  get stats(): SceneEntityStoreStats { return { ...this.counters }; }
  get updateCount(): number { return this.updates.length; }

  /** Appends an update; one earlier than what is already folded forces a rebuild on next seek. */
  ingest(ingestNs: Time, update: SceneUpdate): void {
    const at = lastIndexAtOrBefore(this.updates, ingestNs, byIngest) + 1;
    if (at === this.updates.length) this.updates.push({ ingestNs, update });
    else this.updates.splice(at, 0, { ingestNs, update });
    if (at < this.cursor) { this.reset(); this.counters.rebuilds++; }
  }

  clear(): void { this.updates.length = 0; this.reset(); }

  /** Moves the playhead to t and returns the entities alive there, keyed by id. */
  seek(t: Time): ReadonlyMap<string, LiveEntity> {
    if (this.timeNs !== undefined && t < this.timeNs) { this.reset(); this.counters.rebuilds++; }
    while (this.cursor < this.updates.length && this.updates[this.cursor].ingestNs <= t) {
      this.fold(this.updates[this.cursor++]);
    }
    // Expired entities can be dropped for good: going back past their expiry rebuilds anyway.
    for (const [id, e] of this.live) if (e.expiresNs !== undefined && t >= e.expiresNs) this.live.delete(id);
    this.timeNs = t;
    return this.live;
  }

  /** Entities alive at t (alive while anchor <= t < anchor + lifetime), in id order. */
  entitiesAt(t: Time): SceneEntity[] {
    return [...this.seek(t).values()].map((e) => e.entity).sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));
  }

  /**
   * Every time at which what is drawn may change: each update's ingest time and each finite
   * lifetime's expiry. A superset (an entity deleted before it expires still lists its expiry),
   * which costs at most an extra repaint, never a missed one.
   */
  changeTimes(): Time[] {
    const out: Time[] = [];
    for (const u of this.updates) {
      out.push(u.ingestNs);
      for (const e of u.update.entities) if (e.lifetime > 0n) out.push(u.ingestNs + e.lifetime);
    }
    return out.sort((a, b) => (a < b ? -1 : a > b ? 1 : 0));
  }

  private reset(): void { this.live.clear(); this.cursor = 0; this.timeNs = undefined; }

  private fold({ ingestNs, update }: IngestedSceneUpdate): void {
    this.counters.folded++;
    for (const d of update.deletions) {
      if (d.type === 'all') {
        for (const [id, e] of this.live) if (e.entity.stamp <= d.stamp) this.live.delete(id);
      } else {
        const e = this.live.get(d.id);
        if (e && e.entity.stamp <= d.stamp) this.live.delete(d.id);
      }
    }
    for (const entity of update.entities) {
      // Replace by id: the new entity and its new anchor supersede the old one entirely.
      this.live.delete(entity.id);
      this.live.set(entity.id, {
        entity, anchorNs: ingestNs,
        expiresNs: entity.lifetime > 0n ? ingestNs + entity.lifetime : undefined,
      });
    }
  }
}
