// Which frame is "the world" of a recording, and where it sits on the globe. The order:
// an origin the user set, else GNSS fixes in the data (fitted against TF), else an origin the
// recording states in its metadata. Without any of them robot content cannot be placed, and
// the caller says so rather than guessing.

import { anchorFromGnss, anchorFromOrigin, type GnssSample, type MapAnchor, type MapOrigin } from '../tf/anchor.js';
import type { TfBuffer } from '../tf/buffer.js';
import { createTransform } from '../tf/transform.js';
import type { GnssFix } from '../messages/index.js';

/** What anchoring needs of a player, recorded or live. */
export interface AnchorInputs {
  readonly tf: TfBuffer;
  /** Up to `max` GNSS fixes spread over the data seen so far. */
  gnssFixes(max: number): GnssFix[];
}

/** The fixed frame: the one asked for, else "map", else the root of the biggest TF tree. */
export function chooseFixedFrame(player: AnchorInputs, preferred?: string): string | undefined {
  const frames = player.tf.frames();
  if (preferred && frames.some((f) => f.name === preferred)) return preferred;
  if (frames.some((f) => f.name === 'map')) return 'map';
  const size = new Map<string, number>();
  for (const f of frames) {
    let root = f.name;
    for (let guard = 0, p = player.tf.parentOf(root); p && guard < 10_000; p = player.tf.parentOf(root), guard++) root = p;
    size.set(root, (size.get(root) ?? 0) + 1);
  }
  return [...size].sort((a, b) => b[1] - a[1])[0]?.[0];
}

/** Parses "lat,lng[,alt[,heading]]" (degrees, metres, degrees); undefined when malformed. */
export function parseMapOrigin(text: string | undefined | null): MapOrigin | undefined {
  if (!text) return undefined;
  const v = text.split(',').map((s) => Number(s.trim()));
  if (v.length < 2 || v.length > 4 || v.some((x) => !Number.isFinite(x))) return undefined;
  if (Math.abs(v[0]) > 90 || Math.abs(v[1]) > 180) return undefined;
  return { lat: v[0], lng: v[1], altitude: v[2] ?? 0, ...(v[3] !== undefined ? { headingDeg: v[3] } : {}) };
}

/**
 * Metadata `{lat|latitude, lng|lon|longitude, altitude|alt, heading | yaw}` as a recorder might
 * write it: `heading` is the compass bearing of +x, `yaw` the ROS angle counter-clockwise from
 * east (yaw 0 = heading 90 = an ENU map).
 */
export function mapOriginFromMetadata(m: ReadonlyMap<string, string> | undefined): MapOrigin | undefined {
  if (!m) return undefined;
  const n = (k: string) => (m.has(k) ? Number(m.get(k)) : undefined);
  const lat = n('lat') ?? n('latitude'), lng = n('lng') ?? n('lon') ?? n('longitude');
  const yaw = n('yaw') ?? n('yaw_deg');
  const altitude = n('altitude') ?? n('alt') ?? 0, heading = n('heading') ?? n('heading_deg') ?? (yaw !== undefined ? 90 - yaw : undefined);
  if (lat === undefined || lng === undefined || !Number.isFinite(lat) || !Number.isFinite(lng) || !Number.isFinite(altitude)) return undefined;
  return { lat, lng, altitude, ...(heading !== undefined && Number.isFinite(heading) ? { headingDeg: heading } : {}) };
}

/** Fixes paired with where TF puts their antenna frame at the fix's stamp. */
export function gnssSamples(player: AnchorInputs, fixedFrame: string, max = 200): GnssSample[] {
  const out: GnssSample[] = [];
  const tr = createTransform();
  for (const m of player.gnssFixes(max)) {
    if (m.status === 'no-fix' || !Number.isFinite(m.latitude) || !Number.isFinite(m.longitude)) continue;
    if (player.tf.lookupInto(tr, fixedFrame, m.frameId, m.stamp) !== 'ok') continue;
    out.push({ mapPosition: [tr.translation[0], tr.translation[1], tr.translation[2]], lat: m.latitude, lng: m.longitude, altitude: m.altitude });
  }
  return out;
}

export interface WorldAnchorResult { fixedFrame: string; anchor: MapAnchor; from: 'user' | 'gnss' | 'metadata' }

export function resolveWorldAnchor(
  player: AnchorInputs,
  opts: { userOrigin?: MapOrigin; metadataOrigin?: MapOrigin; fixedFrame?: string },
): WorldAnchorResult | { reason: string } {
  const fixedFrame = chooseFixedFrame(player, opts.fixedFrame);
  if (!fixedFrame) return { reason: 'the recording has no TF frames to place' };
  if (opts.userOrigin) return { fixedFrame, anchor: anchorFromOrigin(opts.userOrigin), from: 'user' };
  const gnss = anchorFromGnss(gnssSamples(player, fixedFrame));
  if (gnss) return { fixedFrame, anchor: gnss, from: 'gnss' };
  if (opts.metadataOrigin) return { fixedFrame, anchor: anchorFromOrigin(opts.metadataOrigin), from: 'metadata' };
  return { reason: `no GNSS fix and no origin for frame '${fixedFrame}': set one (?origin=lat,lng,alt,heading)` };
}
