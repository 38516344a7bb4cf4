// The topics of the open recording: type, message count, mean rate, and how the player reads
// each one (preloaded, streamed) or why it is skipped.

import type { RecordingTopic } from '../../sources/mcap/recording-player';

export function formatRate(hz: number | undefined): string {
  if (hz === undefined || !Number.isFinite(hz)) return '–';
  return hz >= 10 ? `${Math.round(hz)} Hz` : hz >= 0.1 ? `${hz.toFixed(1)} Hz` : `${hz.toFixed(3)} Hz`;
}

export function renderTopicList(topics: readonly RecordingTopic[], parent: HTMLElement): HTMLElement {
  const details = document.createElement('details');
  details.id = 'topics';
  const summary = document.createElement('summary');
  summary.textContent = `Topics (${topics.length})`;
  const table = document.createElement('table');
  const head = table.createTHead().insertRow();
  for (const h of ['topic', 'type', 'messages', 'rate', 'read']) {
    const th = document.createElement('th');
    th.textContent = h;
    head.append(th);
  }
  const body = table.createTBody();
  for (const t of [...topics].sort((a, b) => a.topic.localeCompare(b.topic))) {
    const row = body.insertRow();
    row.dataset.topic = t.topic;
    const cells = [t.topic, t.schemaName || '(no schema)', t.messageCount?.toLocaleString() ?? '?', formatRate(t.rateHz), t.mode];
    for (const c of cells) row.insertCell().textContent = c;
    if (t.skipReason) {
      row.classList.add('skipped');
      row.title = t.skipReason;
    }
  }
  details.append(summary, table);
  parent.append(details);
  return details;
}
