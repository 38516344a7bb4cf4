// The one decode seam: channel + wire bytes in, canonical object out. Per channel, the raw
// decoder and the canonical mapper are built on first use and kept (a WeakMap keyed by the
// channel object, so they go when the recording or connection goes). Channels that cannot be
// decoded are listed with their reason and every message of them is skipped, never thrown.

import { canonicalMapperFor, type CanonicalMapper } from './canonical/index.js';
import { defaultDecoderRegistry, type DecoderRegistry } from './registry.js';
import type { ChannelDescription, DecodeResult, RawDecoder } from './types.js';

type Entry =
  | { ok: true; raw: RawDecoder; canonical: CanonicalMapper | { reason: string } }
  | { ok: false; reason: string };

export interface SkippedChannel {
  topic: string;
  schemaName: string;
  reason: string;
}

const EMPTY = new Uint8Array(0);

function describe(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

export class MessageDecoder {
  private readonly entries = new WeakMap<ChannelDescription, Entry>();
  private readonly skippedByTopic = new Map<string, SkippedChannel>();

  constructor(private readonly registry: DecoderRegistry = defaultDecoderRegistry()) {}

  private entry(channel: ChannelDescription): Entry {
    let e = this.entries.get(channel);
    if (!e) {
      const raw = this.registry.build(channel.messageEncoding, channel.schemaEncoding, channel.schemaName, channel.schema?.data ?? EMPTY);
      e = typeof raw === 'function'
        ? { ok: true, raw, canonical: canonicalMapperFor(channel.schemaName, channel.topic) }
        : { ok: false, reason: raw.reason };
      this.entries.set(channel, e);
      const reason = !e.ok ? e.reason : typeof e.canonical === 'function' ? undefined : e.canonical.reason;
      if (reason) this.skippedByTopic.set(channel.topic, { topic: channel.topic, schemaName: channel.schemaName, reason });
    }
    return e;
  }

  /** Why the channel yields no canonical objects, or undefined when it does. */
  unsupportedReason(channel: ChannelDescription): string | undefined {
    const e = this.entry(channel);
    if (!e.ok) return e.reason;
    return typeof e.canonical === 'function' ? undefined : e.canonical.reason;
  }

  /** The library's decoded object, for inspection panels and channels without a canonical form. */
  decodeRaw(channel: ChannelDescription, data: Uint8Array): { status: 'ok'; value: unknown } | { status: 'skipped' | 'error'; reason: string } {
    const e = this.entry(channel);
    if (!e.ok) return { status: 'skipped', reason: e.reason };
    try {
      return { status: 'ok', value: e.raw(data) };
    } catch (err) {
      return { status: 'error', reason: `${channel.topic}: the message could not be decoded: ${describe(err)}` };
    }
  }

  decode(channel: ChannelDescription, data: Uint8Array): DecodeResult {
    const e = this.entry(channel);
    if (!e.ok) return { status: 'skipped', reason: e.reason };
    if (typeof e.canonical !== 'function') return { status: 'skipped', reason: e.canonical.reason };
    let value: unknown;
    try {
      value = e.raw(data);
    } catch (err) {
      return { status: 'error', reason: `${channel.topic}: the message could not be decoded: ${describe(err)}` };
    }
    try {
      return { status: 'ok', message: e.canonical(value) };
    } catch (err) {
      return { status: 'error', reason: `${channel.topic} (${channel.schemaName}): ${describe(err)}` };
    }
  }

  /** Channels seen so far that yield no canonical objects, one per topic, with the reason. */
  skipped(): SkippedChannel[] {
    return [...this.skippedByTopic.values()];
  }
}
