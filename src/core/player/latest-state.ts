// Plain stateful topics (occupancy grids, robot descriptions, voxel grids, ...) draw whatever
// was last published at or before the playhead. Keeping their messages time-indexed makes a
// backward seek an O(log n) lookup instead of a replay; the set is small because these
// topics publish rarely.

import type { Time } from '../messages/index.js';
import type { TimedMessage } from './source.js';
import { lastIndexAtOrBefore } from './time-search.js';

const byLogTime = (m: TimedMessage) => m.logTime;

export class LatestStateIndex {
  private readonly topics = new Map<string, TimedMessage[]>();

  /** Adds in any order; equal times keep arrival order so the later arrival wins. */
  add(m: TimedMessage): void {
    let list = this.topics.get(m.topic);
    if (!list) { list = []; this.topics.set(m.topic, list); }
    const at = lastIndexAtOrBefore(list, m.logTime, byLogTime) + 1;
    if (at === list.length) list.push(m); else list.splice(at, 0, m);
  }

  /** Index of the message current at t (last with logTime <= t), -1 before the first. */
  indexAt(topic: string, t: Time): number {
    const list = this.topics.get(topic);
    return list ? lastIndexAtOrBefore(list, t, byLogTime) : -1;
  }

  /** The latest message at or before t, undefined before the first one. */
  latestAt(topic: string, t: Time): TimedMessage | undefined {
    const i = this.indexAt(topic, t);
    return i < 0 ? undefined : this.topics.get(topic)![i];
  }

  /** Messages with s <= logTime <= e, in time order. */
  between(topic: string, s: Time, e: Time): TimedMessage[] {
    const list = this.topics.get(topic);
    if (!list) return [];
    return list.slice(lastIndexAtOrBefore(list, s - 1n, byLogTime) + 1, lastIndexAtOrBefore(list, e, byLogTime) + 1);
  }

  /** Log times of the topic, sorted (for render keys). */
  times(topic: string): Time[] { return (this.topics.get(topic) ?? []).map(byLogTime); }

  topicNames(): string[] { return [...this.topics.keys()]; }

  count(topic: string): number { return this.topics.get(topic)?.length ?? 0; }
  clear(): void { this.topics.clear(); }
}
