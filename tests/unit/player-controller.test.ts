import { describe, expect, test } from 'vitest';
import { Player } from '../../src/core/player/player';
import type { MessageRangeQuery, MessageSource, TimedMessage } from '../../src/core/player/source';
import type { CanonicalMessage, FrameTransforms, SceneUpdate } from '../../src/core/messages';

const MS = 1_000_000n;
const S = 1_000_000_000n;

/** A robot driving along +x at 1 m/s from t = 0 to 10 s, TF at 10 Hz; a "cloud" at 5 Hz. */
function recording(): TimedMessage[] {
  const out: TimedMessage[] = [];
  out.push({
    topic: '/tf_static', logTime: 0n,
    message: { kind: 'frame-transforms', isStatic: true, transforms: [{ stamp: 0n, parentFrameId: 'base_link', childFrameId: 'lidar', translation: { x: 0, y: 0, z: 2 }, rotation: { x: 0, y: 0, z: 0, w: 1 } }] } satisfies FrameTransforms,
  });
  for (let ms = 0; ms <= 10_000; ms += 100) {
    const t = BigInt(ms) * MS;
    out.push({
      topic: '/tf', logTime: t,
      message: { kind: 'frame-transforms', isStatic: false, transforms: [{ stamp: t, parentFrameId: 'map', childFrameId: 'base_link', translation: { x: ms / 1000, y: 0, z: 0 }, rotation: { x: 0, y: 0, z: 0, w: 1 } }] } satisfies FrameTransforms,
    });
    if (ms % 200 === 0) out.push({ topic: '/cloud', logTime: t, message: { kind: 'joint-states', stamp: t, joints: [] } as unknown as CanonicalMessage });
  }
  const cube = (id: string, lifetime: bigint) => ({ id, frameId: 'map', stamp: 0n, lifetime, frameLocked: false, metadata: [], arrows: [], cubes: [], spheres: [], cylinders: [], lines: [], triangles: [], texts: [], models: [] });
  out.push({ topic: '/markers', logTime: 2n * S, message: { kind: 'scene-update', deletions: [], entities: [cube('a', 1n * S), cube('b', 0n)] } as unknown as SceneUpdate });
  return out.sort((a, b) => (a.logTime < b.logTime ? -1 : a.logTime > b.logTime ? 1 : 0));
}

function source(all: TimedMessage[]): MessageSource & { queries: MessageRangeQuery[] } {
  const queries: MessageRangeQuery[] = [];
  return {
    queries, timeRange: { startNs: 0n, endNs: 10n * S },
    async *readMessages(q) {
      queries.push(q);
      for (const m of all) if (q.topics.includes(m.topic) && m.logTime >= q.startNs && m.logTime <= q.endNs) yield m;
    },
  };
}

const topics = [
  { topic: '/tf', mode: 'preload' as const }, { topic: '/tf_static', mode: 'preload' as const },
  { topic: '/markers', mode: 'preload' as const }, { topic: '/cloud', mode: 'stream' as const },
];

describe('Player', () => {
  test('preload fills the TF buffer: the lidar sits 2 m above the robot at any header stamp', async () => {
    const p = new Player({ source: source(recording()), topics });
    await p.preload();
    const r = p.tf.lookup('map', 'lidar', 3_450n * MS);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    // zero-order hold: the 3.4 s sample (x = 3.4), plus the static 2 m mast
    expect(r.transform.translation[0]).toBeCloseTo(3.4, 12);
    expect(r.transform.translation[2]).toBeCloseTo(2, 12);
    const ri = p.tf.lookup('map', 'lidar', 3_450n * MS, { interpolate: true });
    expect(ri.ok && ri.transform.translation[0]).toBeCloseTo(3.45, 12);
  });

  test('playing streams the cloud around the playhead; seeking back re-uses decoded buckets', async () => {
    const src = source(recording());
    const p = new Player({ source: src, topics });
    await p.preload();
    p.seek(5n * S);
    await p.settled();
    expect(p.latest('/cloud')?.logTime).toBe(5n * S);
    p.clock.play();
    p.tick(330); // 5.33 s: the 5.2 s cloud is current
    await p.settled();
    expect(p.latest('/cloud')?.logTime).toBe(5_200n * MS);
    const queriesBefore = src.queries.length;
    p.clock.pause();
    p.seek(5_100n * MS); // back inside what 5 s already needed (its 1 s lookback)
    await p.settled();
    expect(p.latest('/cloud')?.logTime).toBe(5_000n * MS);
    expect(src.queries.length).toBe(queriesBefore); // all from the cache
    // streamed queries are one bucket (250 ms) each
    const streamed = src.queries.filter((q) => q.topics.includes('/cloud'));
    expect(streamed.every((q) => q.endNs - q.startNs === 250n * MS - 1n)).toBe(true);
  });

  test('decay window: the clouds of the last second, oldest first', async () => {
    const p = new Player({ source: source(recording()), topics, decayNs: 1n * S });
    await p.preload();
    p.seek(3n * S);
    await p.settled();
    expect(p.window('/cloud').map((m) => Number(m.logTime / MS))).toEqual([2200, 2400, 2600, 2800, 3000]);
  });

  test('scene entities follow their ingest-anchored lifetimes across backward seeks', async () => {
    const p = new Player({ source: source(recording()), topics });
    await p.preload();
    expect(p.entities.entitiesAt(2_500n * MS).map((e) => e.id)).toEqual(['a', 'b']);
    expect(p.entities.entitiesAt(3_500n * MS).map((e) => e.id)).toEqual(['b']);
    expect(p.entities.entitiesAt(2_100n * MS).map((e) => e.id)).toEqual(['a', 'b']); // back again
    expect(p.entities.entitiesAt(1_000n * MS)).toEqual([]);
  });

  test('render keys: a paused view needs no frames; a new TF sample or cloud does', async () => {
    const p = new Player({ source: source(recording()), topics });
    await p.preload();
    p.keys.register('tf', p.fingerprint('/tf'));
    p.keys.register('cloud', p.fingerprint('/cloud'));
    p.seek(1n * S);
    await p.settled();
    expect(p.keys.update(p.timeNs).changed).toBe(true);
    expect(p.keys.update(p.timeNs).changed).toBe(false); // paused: nothing moves
    p.clock.play();
    p.tick(50); // 1.05 s: no new TF (10 Hz) nor cloud (5 Hz)
    await p.settled();
    expect(p.keys.update(p.timeNs).changed).toBe(false);
    p.tick(60); // 1.11 s: TF 1.1 s arrives; the cloud is still 1.0 s
    await p.settled();
    expect(p.keys.update(p.timeNs).changedLayers).toEqual(['tf']);
  });

  test('a source that breaks mid-read reports the error and keeps what came before', async () => {
    const all = recording();
    const broken: MessageSource = {
      timeRange: { startNs: 0n, endNs: 10n * S },
      async *readMessages(q) {
        for (const m of all) {
          if (m.logTime > 6n * S) throw new Error('truncated record at byte 4242');
          if (q.topics.includes(m.topic) && m.logTime >= q.startNs && m.logTime <= q.endNs) yield m;
        }
      },
    };
    const errors: string[] = [];
    const p = new Player({ source: broken, topics, onError: (e) => errors.push(e) });
    await p.preload();
    expect(errors[0]).toMatch(/byte 4242/);
    expect(p.tf.lookup('map', 'base_link', 5n * S).ok).toBe(true);
    p.seek(9n * S);
    await p.settled();
    expect(p.latest('/cloud')).toBeUndefined();
    expect(p.stats.errors.length).toBeGreaterThan(0);
  });
});

describe('densityBins', () => {
  test('counts per equal slice, the end time in the last bin, outside times ignored', async () => {
    const { densityBins } = await import('../../src/core/player/density');
    expect([...densityBins([0n, 1n, 5n, 9n, 10n, 11n, -1n], 0n, 10n, 2)]).toEqual([2, 3]);
    expect([...densityBins([3n, 3n], 3n, 3n, 4)]).toEqual([2, 0, 0, 0]);
  });
});
