import { describe, expect, test } from 'vitest';
import { SceneEntityStore } from '../../src/core/player/scene-entity-store';
import { LatestStateIndex } from '../../src/core/player/latest-state';
import { emptyEntity, type SceneEntity, type SceneEntityDeletion, type SceneUpdate } from '../../src/core/messages';
import type { CanonicalMessage } from '../../src/core/messages';

const S = 1_000_000_000n;
const MS = 1_000_000n;
// Entities are stamped on a sensor clock far from the player's ingest clock (0..10 s), as on a
// live stream: lifetimes must not be measured from these stamps.
const SENSOR = 1_700_000_000n * S;

function ent(id: string, lifetime: bigint, stampOffset = 0n, tag = ''): SceneEntity {
  const e = emptyEntity(SENSOR + stampOffset, 'map', id);
  e.lifetime = lifetime;
  if (tag) e.metadata = [{ key: 'tag', value: tag }];
  return e;
}
const update = (entities: SceneEntity[], deletions: SceneEntityDeletion[] = []): SceneUpdate =>
  ({ kind: 'scene-update', entities, deletions });
const delAll = (stampOffset = 10n * S): SceneEntityDeletion => ({ type: 'all', id: '', stamp: SENSOR + stampOffset });
const delId = (id: string, stampOffset = 10n * S): SceneEntityDeletion => ({ type: 'matching-id', id, stamp: SENSOR + stampOffset });
const ids = (s: SceneEntityStore, t: bigint) => s.entitiesAt(t).map((e) => e.id);

describe('SceneEntityStore lifetimes', () => {
  test('lifetime is anchored to ingest time: added at 1 s with 2 s lifetime lives on [1 s, 3 s)', () => {
    const s = new SceneEntityStore();
    s.ingest(1n * S, update([ent('car', 2n * S)]));
    expect(ids(s, 500n * MS)).toEqual([]);
    expect(ids(s, 1n * S)).toEqual(['car']);
    expect(ids(s, 2500n * MS)).toEqual(['car']);
    expect(ids(s, 3n * S - 1n)).toEqual(['car']);
    expect(ids(s, 3n * S)).toEqual([]);
    expect(ids(s, 3500n * MS)).toEqual([]);
    expect(s.seek(2n * S).get('car')).toMatchObject({ anchorNs: 1n * S, expiresNs: 3n * S });
  });

  test('backward seek rebuilds: gone at 3.5 s, alive again after seeking back to 2 s, gone again forward', () => {
    const s = new SceneEntityStore();
    s.ingest(1n * S, update([ent('car', 2n * S)]));
    s.ingest(1n * S + 1n, update([ent('sign', 0n)])); // lifetime 0: forever
    expect(ids(s, 3500n * MS)).toEqual(['sign']);
    expect(s.stats.rebuilds).toBe(0);
    expect(ids(s, 2n * S)).toEqual(['car', 'sign']);
    expect(s.stats.rebuilds).toBe(1);
    expect(ids(s, 3500n * MS)).toEqual(['sign']);
    expect(s.stats.rebuilds).toBe(1); // forward seek folds incrementally
    expect(s.stats.folded).toBe(4); // 2 updates, folded twice
  });

  test('deleteAll at 4 s removes everything; seeking back before it restores them', () => {
    const s = new SceneEntityStore();
    s.ingest(1n * S, update([ent('a', 0n), ent('b', 10n * S)]));
    s.ingest(4n * S, update([], [delAll()]));
    expect(ids(s, 3n * S)).toEqual(['a', 'b']);
    expect(ids(s, 4n * S)).toEqual([]);
    expect(ids(s, 9n * S)).toEqual([]);
    expect(ids(s, 3999n * MS)).toEqual(['a', 'b']);
  });

  test('deletion by id removes only that entity; deletions apply before the same update\'s entities', () => {
    const s = new SceneEntityStore();
    s.ingest(1n * S, update([ent('a', 0n), ent('b', 0n)]));
    s.ingest(2n * S, update([], [delId('a')]));
    s.ingest(3n * S, update([ent('c', 0n, 11n * S)], [delAll(11n * S)]));
    expect(ids(s, 2n * S)).toEqual(['b']);
    expect(ids(s, 3n * S)).toEqual(['c']);
  });

  test('deletions compare stamps on the entity clock: an entity newer than the deletion survives', () => {
    const s = new SceneEntityStore();
    s.ingest(1n * S, update([ent('old', 0n, 1n * S), ent('new', 0n, 5n * S)]));
    s.ingest(2n * S, update([], [delAll(3n * S)]));
    expect(ids(s, 2n * S)).toEqual(['new']);
    s.ingest(3n * S, update([], [delId('new', 4n * S)]));
    expect(ids(s, 3n * S)).toEqual(['new']);
  });

  test('replace by id swaps content and re-anchors the lifetime', () => {
    const s = new SceneEntityStore();
    s.ingest(1n * S, update([ent('car', 2n * S, 0n, 'v1')]));
    s.ingest(2n * S, update([ent('car', 2n * S, 1n * S, 'v2')]));
    const tag = (t: bigint) => s.entitiesAt(t).map((e) => e.metadata[0]?.value);
    expect(tag(1500n * MS)).toEqual(['v1']);
    expect(tag(2n * S)).toEqual(['v2']);
    expect(tag(3500n * MS)).toEqual(['v2']); // old anchor (1 s) would have expired it at 3 s
    expect(tag(4n * S)).toEqual([]);
    expect(s.entitiesAt(2n * S)).toHaveLength(1);
    expect(tag(1n * S)).toEqual(['v1']); // back again
  });

  test('an update ingested out of order is folded in after a rebuild', () => {
    const s = new SceneEntityStore();
    s.ingest(3n * S, update([ent('late', 0n)]));
    expect(ids(s, 5n * S)).toEqual(['late']);
    s.ingest(1n * S, update([ent('early', 0n)]));
    expect(ids(s, 5n * S)).toEqual(['early', 'late']);
    expect(s.stats.rebuilds).toBe(1);
  });

  test('changeTimes lists ingest times and finite expiries, sorted', () => {
    const s = new SceneEntityStore();
    s.ingest(1n * S, update([ent('car', 2n * S), ent('sign', 0n)]));
    s.ingest(2n * S, update([ent('x', 500n * MS)]));
    expect(s.changeTimes()).toEqual([1n * S, 2n * S, 2500n * MS, 3n * S]);
  });
});

describe('LatestStateIndex', () => {
  const grid = (n: number) => ({ kind: 'occupancy-grid', n }) as unknown as CanonicalMessage;
  test('latest at or before t, for backward and forward seeks alike', () => {
    const idx = new LatestStateIndex();
    idx.add({ topic: '/map', logTime: 2n * S, message: grid(2) });
    idx.add({ topic: '/map', logTime: 1n * S, message: grid(1) }); // out of order
    idx.add({ topic: '/map', logTime: 5n * S, message: grid(5) });
    idx.add({ topic: '/robot', logTime: 0n, message: grid(0) });
    const at = (t: bigint) => (idx.latestAt('/map', t)?.message as unknown as { n: number } | undefined)?.n;
    expect(at(500n * MS)).toBeUndefined();
    expect(at(1n * S)).toBe(1);
    expect(at(4999n * MS)).toBe(2);
    expect(at(9n * S)).toBe(5);
    expect(at(1500n * MS)).toBe(1); // backward
    expect(idx.indexAt('/map', 3n * S)).toBe(1);
    expect(idx.indexAt('/none', 3n * S)).toBe(-1);
    expect(idx.times('/map')).toEqual([1n * S, 2n * S, 5n * S]);
  });

  test('equal times: the later arrival wins', () => {
    const idx = new LatestStateIndex();
    idx.add({ topic: '/map', logTime: 1n * S, message: grid(1) });
    idx.add({ topic: '/map', logTime: 1n * S, message: grid(2) });
    expect((idx.latestAt('/map', 1n * S)?.message as unknown as { n: number }).n).toBe(2);
  });
});
