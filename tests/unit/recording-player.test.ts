import { describe, expect, test } from 'vitest';
import { McapBuilder } from '../../src/sources/mcap/write';
import { openRecordingPlayer } from '../../src/sources/mcap/recording-player';
import { mapOriginFromMetadata, parseMapOrigin, resolveWorldAnchor } from '../../src/core/player/world-anchor';
import { geodeticToEcef, ecefToGeodetic } from '../../src/core/wgs84';
import { enuToEcefMatrix } from '../../src/core/enu';

const S = 1_000_000_000n;
const T0 = 1_800_000_000n * S;
const stamp = (t: bigint) => ({ sec: Number(t / S), nanosec: Number(t % S) });
const ORIGIN = { lat: 60.1699, lng: 24.9469, altitude: 25.7 };

/** The true antenna position (ENU metres at ORIGIN) at second i: driving north-east. */
const antenna = (i: number) => [3 * i, 2 * i, 1.2];

/** A robot driving for 10 s: TF map→base_link (cdr), a static antenna, fixes, a cloud, a string. */
async function drive(): Promise<Uint8Array> {
  const b = await McapBuilder.create({ compression: 'lz4' });
  const tf = await b.addChannel({ topic: '/tf', encoding: 'cdr', schemaName: 'tf2_msgs/msg/TFMessage' });
  const tfs = await b.addChannel({ topic: '/tf_static', encoding: 'cdr', schemaName: 'tf2_msgs/msg/TFMessage' });
  const fix = await b.addChannel({ topic: '/gnss', encoding: 'cdr', schemaName: 'sensor_msgs/msg/NavSatFix' });
  const cloud = await b.addChannel({ topic: '/points', encoding: 'cdr', schemaName: 'sensor_msgs/msg/PointCloud2' });
  const chatter = await b.addChannel({ topic: '/chatter', encoding: 'cdr', schemaName: 'std_msgs/msg/String' });
  await b.addMetadata('worldframe.map_origin', { latitude: '60.1699', longitude: '24.9469', altitude: '25.7', yaw: '0' });
  const tr = (parent: string, child: string, t: bigint, x: number, y: number, z: number) => ({
    header: { stamp: stamp(t), frame_id: parent }, child_frame_id: child,
    transform: { translation: { x, y, z }, rotation: { x: 0, y: 0, z: 0, w: 1 } },
  });
  await b.write(tfs, T0, { transforms: [tr('base_link', 'gnss_link', T0, 0, 0, 1.2)] });
  const enu = enuToEcefMatrix(ORIGIN.lat, ORIGIN.lng, ORIGIN.altitude);
  for (let i = 0; i <= 10; i++) {
    const t = T0 + BigInt(i) * S;
    await b.write(tf, t, { transforms: [tr('map', 'base_link', t, 3 * i, 2 * i, 0)] });
    const a = antenna(i);
    const e = [0, 1, 2].map((r) => enu[r] * a[0] + enu[4 + r] * a[1] + enu[8 + r] * a[2] + enu[12 + r]);
    const g = ecefToGeodetic(e[0], e[1], e[2]);
    await b.write(fix, t, {
      header: { stamp: stamp(t), frame_id: 'gnss_link' }, status: { status: 0, service: 1 },
      latitude: g.lat, longitude: g.lon, altitude: g.height, position_covariance: new Array(9).fill(0), position_covariance_type: 0,
    });
    await b.write(cloud, t, {
      header: { stamp: stamp(t), frame_id: 'base_link' }, height: 1, width: 1,
      fields: [{ name: 'x', offset: 0, datatype: 7, count: 1 }, { name: 'y', offset: 4, datatype: 7, count: 1 }, { name: 'z', offset: 8, datatype: 7, count: 1 }],
      is_bigendian: false, point_step: 12, row_step: 12, data: new Uint8Array(new Float32Array([i, 0, 0]).buffer), is_dense: true,
    });
    await b.write(chatter, t, { data: 'hello' });
  }
  return b.finish();
}

describe('openRecordingPlayer', () => {
  test('topics are listed with type, count, rate and how they are read; a non-canonical one is skipped with its reason', async () => {
    const { topics, recording } = await openRecordingPlayer(await drive());
    const by = Object.fromEntries(topics.map((t) => [t.topic, t]));
    expect(by['/tf'].mode).toBe('preload');
    expect(by['/points'].mode).toBe('stream');
    expect(by['/points'].messageCount).toBe(11);
    expect(by['/points'].rateHz).toBeCloseTo(1, 9);
    expect(by['/chatter'].mode).toBe('skipped');
    expect(by['/chatter'].skipReason).toMatch(/robot_description/);
    expect(mapOriginFromMetadata(recording.metadata.get('worldframe.map_origin'))).toEqual({ ...ORIGIN, headingDeg: 90 });
  });

  test('GNSS anchoring puts the antenna frame on every fix; the cloud streams at the playhead', async () => {
    const { player } = await openRecordingPlayer(await drive());
    await player.preload();
    const w = resolveWorldAnchor(player, {});
    expect('reason' in w).toBe(false);
    if ('reason' in w) return;
    expect(w.from).toBe('gnss');
    expect(w.fixedFrame).toBe('map');
    expect(w.anchor.headingFitted).toBe(true);
    // map is ENU at ORIGIN by construction: the anchor must find exactly that
    const want = geodeticToEcef(ORIGIN.lat, ORIGIN.lng, ORIGIN.altitude);
    for (let i = 0; i < 3; i++) expect(w.anchor.ecefFromMap[12 + i]).toBeCloseTo(want[i], 2);
    expect(w.anchor.origin.headingDeg).toBeCloseTo(90, 3);
    player.seek(T0 + 4n * S + 500_000_000n);
    await player.settled();
    const m = player.latest('/points')?.message;
    expect(m?.kind).toBe('point-cloud');
    expect(player.latest('/points')?.logTime).toBe(T0 + 4n * S);
  });

  test('a user origin wins over GNSS; a metadata origin is used when there is no GNSS', async () => {
    const { player } = await openRecordingPlayer(await drive());
    await player.preload();
    const user = parseMapOrigin('10,20,30,0')!;
    const w = resolveWorldAnchor(player, { userOrigin: user });
    expect(!('reason' in w) && w.from).toBe('user');
    const noGnss = { tf: player.tf, gnssFixes: () => [] };
    const m = resolveWorldAnchor(noGnss, { metadataOrigin: { ...ORIGIN } });
    expect(!('reason' in m) && m.from).toBe('metadata');
    const none = resolveWorldAnchor(noGnss, {});
    expect('reason' in none && none.reason).toMatch(/no GNSS fix and no origin for frame 'map'/);
  });

  test('parseMapOrigin refuses malformed text', () => {
    expect(parseMapOrigin('60.1,24.9')).toEqual({ lat: 60.1, lng: 24.9, altitude: 0 });
    expect(parseMapOrigin('91,0')).toBeUndefined();
    expect(parseMapOrigin('a,b')).toBeUndefined();
    expect(parseMapOrigin('1,2,3,4,5')).toBeUndefined();
  });
});
