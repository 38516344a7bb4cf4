// The channels one connection advertises, and which of them we subscribe to: the wanted
// topics (all by default) that decode to something canonical. Channels that cannot be decoded
// are kept with their reason and never subscribed, so they cost no bandwidth.

import type { Channel } from '@foxglove/ws-protocol';
import type { MessageDecoder } from '../decode/message-decoder.js';
import type { ChannelDescription } from '../decode/types.js';
import { describeChannel } from './channel.js';

export interface AdvertisedChannel {
  id: number;
  topic: string;
  schemaName: string;
  messageEncoding: string;
  description: ChannelDescription;
  subscriptionId?: number;
  /** Why the channel is not subscribed although wanted (no decoder, no canonical form, ...). */
  skippedReason?: string;
}

/** The two protocol calls the table makes (FoxgloveClient has both). */
export interface SubscribeApi {
  subscribe(channelId: number): number;
  unsubscribe(subscriptionId: number): void;
}

export class ChannelTable {
  private readonly channels = new Map<number, AdvertisedChannel>();
  private readonly subscriptions = new Map<number, AdvertisedChannel>();

  constructor(
    private readonly decoder: MessageDecoder,
    private wanted: ReadonlySet<string> | undefined,
    private readonly api: SubscribeApi,
  ) {}

  advertise(list: readonly Channel[]): void {
    for (const ch of list) {
      if (this.channels.has(ch.id)) this.unadvertise([ch.id]);
      const { description, problem } = describeChannel(ch);
      const c: AdvertisedChannel = {
        id: ch.id, topic: ch.topic, schemaName: ch.schemaName, messageEncoding: ch.encoding, description,
        skippedReason: problem ?? this.decoder.unsupportedReason(description),
      };
      this.channels.set(ch.id, c);
      this.update(c);
    }
  }

  /** The server already dropped the subscriptions of removed channels; only our maps change. */
  unadvertise(ids: readonly number[]): void {
    for (const id of ids) {
      const c = this.channels.get(id);
      if (!c) continue;
      if (c.subscriptionId !== undefined) this.subscriptions.delete(c.subscriptionId);
      this.channels.delete(id);
    }
  }

  setWanted(wanted: ReadonlySet<string> | undefined): void {
    this.wanted = wanted;
    for (const c of this.channels.values()) this.update(c);
  }

  bySubscription(subscriptionId: number): AdvertisedChannel | undefined {
    return this.subscriptions.get(subscriptionId);
  }

  list(): AdvertisedChannel[] { return [...this.channels.values()]; }

  private update(c: AdvertisedChannel): void {
    const want = c.skippedReason === undefined && (this.wanted === undefined || this.wanted.has(c.topic));
    if (want && c.subscriptionId === undefined) {
      c.subscriptionId = this.api.subscribe(c.id);
      this.subscriptions.set(c.subscriptionId, c);
    } else if (!want && c.subscriptionId !== undefined) {
      this.api.unsubscribe(c.subscriptionId);
      this.subscriptions.delete(c.subscriptionId);
      c.subscriptionId = undefined;
    }
  }
}
