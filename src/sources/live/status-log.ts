// What the server said (status ops) and what went wrong on our side, as a short list the UI
// shows. Bounded: the oldest entry goes first; a status with an id replaces the earlier one of
// that id, and removeStatus takes entries away by id.

import { redactSecrets } from '../../core/redact.js';

export type LiveStatusLevel = 'info' | 'warning' | 'error';

export interface LiveStatus {
  level: LiveStatusLevel;
  message: string;
  /** 'server': a status op; 'client': connection, decode and subscription problems. */
  source: 'server' | 'client';
  id?: string;
  /** Wall-clock ms when it arrived. */
  atMs: number;
}

export class StatusLog {
  private entries: LiveStatus[] = [];

  constructor(private readonly capacity = 100) {}

  add(status: LiveStatus): LiveStatus {
    const s = { ...status, message: redactSecrets(status.message) };
    if (s.id !== undefined) this.entries = this.entries.filter((e) => e.source !== s.source || e.id !== s.id);
    this.entries.push(s);
    if (this.entries.length > this.capacity) this.entries.splice(0, this.entries.length - this.capacity);
    return s;
  }

  remove(ids: readonly string[]): void {
    const gone = new Set(ids);
    this.entries = this.entries.filter((e) => e.source !== 'server' || e.id === undefined || !gone.has(e.id));
  }

  list(): readonly LiveStatus[] { return this.entries; }
}
