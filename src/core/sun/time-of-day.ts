// The panel's two sun controls — a calendar date and a UTC time of day — to and from an instant.
// User input is validated here and never throws: bad text comes back as an error string the
// panel can show next to the field.

import { instantMs, type Instant } from './sun-position.js';

export type Result<T> = { ok: true; value: T } | { ok: false; error: string };

export interface CalendarDate {
  year: number;
  month: number; // 1–12
  day: number; // 1–31
}

/** Years the solar model is documented for (see sun-position.ts; ≤ 0.06° at the ends). */
export const MIN_YEAR = 1000;
export const MAX_YEAR = 3000;

const MS_PER_HOUR = 3_600_000;
const MS_PER_DAY = 86_400_000;

const pad = (n: number, w = 2) => String(n).padStart(w, '0');

/** The UTC calendar date of an instant as YYYY-MM-DD (the date the UTC clock belongs to). */
export function formatUtcDate(t: Instant): string {
  const d = new Date(instantMs(t));
  return `${pad(d.getUTCFullYear(), 4)}-${pad(d.getUTCMonth() + 1)}-${pad(d.getUTCDate())}`;
}

/** UTC hours since that day's midnight, [0, 24). */
export function utcHoursOf(t: Instant): number {
  const ms = instantMs(t);
  return (((ms % MS_PER_DAY) + MS_PER_DAY) % MS_PER_DAY) / MS_PER_HOUR;
}

/** Parses YYYY-MM-DD into a real calendar date within [MIN_YEAR, MAX_YEAR]. */
export function parseDate(text: string): Result<CalendarDate> {
  const m = /^\s*(\d{4})-(\d{1,2})-(\d{1,2})\s*$/.exec(String(text));
  if (!m) return { ok: false, error: `date "${text}" is not YYYY-MM-DD` };
  const year = Number(m[1]), month = Number(m[2]), day = Number(m[3]);
  if (year < MIN_YEAR || year > MAX_YEAR) {
    return { ok: false, error: `year ${year} is outside ${MIN_YEAR}–${MAX_YEAR}` };
  }
  if (month < 1 || month > 12) return { ok: false, error: `month ${month} is not 1–12` };
  const d = new Date(Date.UTC(year, month - 1, day));
  if (day < 1 || d.getUTCDate() !== day) {
    return { ok: false, error: `${year}-${pad(month)} has no day ${day}` };
  }
  return { ok: true, value: { year, month, day } };
}

/**
 * Parses a UTC time of day: a number of hours, or text "13.5", "13:30" or "13:30:15".
 * Finite values outside 0–24 are clamped (24 = the next midnight, the end of the slider).
 */
export function parseUtcHours(input: number | string): Result<number> {
  let h: number;
  if (typeof input === 'number') {
    h = input;
  } else {
    const s = String(input).trim();
    const m = /^(\d{1,2}):(\d{1,2})(?::(\d{1,2}(?:\.\d*)?))?$/.exec(s);
    if (m) {
      const min = Number(m[2]), sec = Number(m[3] ?? 0);
      if (min >= 60 || sec >= 60) return { ok: false, error: `time "${s}" has minutes or seconds ≥ 60` };
      h = Number(m[1]) + min / 60 + sec / 3600;
    } else {
      h = /^[+-]?(\d+\.?\d*|\.\d+)$/.test(s) ? Number(s) : NaN; // plain decimals only, no 0x/1e3
    }
  }
  if (!Number.isFinite(h)) return { ok: false, error: `time "${input}" is not hours or HH:MM` };
  return { ok: true, value: Math.min(24, Math.max(0, h)) };
}

/**
 * The instant (ms since epoch) of a UTC date + time of day. A missing or empty date means today
 * (UTC), a missing time means the current UTC time; `now` is injectable for tests.
 */
export function instantFromDateAndHours(
  date?: string,
  utcHours?: number | string,
  now: Instant = Date.now(),
): Result<number> {
  const dateText = date === undefined || date.trim() === '' ? formatUtcDate(now) : date;
  const d = parseDate(dateText);
  if (!d.ok) return d;
  const h = utcHours === undefined ? { ok: true as const, value: utcHoursOf(now) } : parseUtcHours(utcHours);
  if (!h.ok) return h;
  const midnight = Date.UTC(d.value.year, d.value.month - 1, d.value.day);
  return { ok: true, value: midnight + Math.round(h.value * MS_PER_HOUR) };
}

/** The inverse: the UTC date and hours of an instant, as the panel shows them. */
export function dateAndHoursFromInstant(t: Instant): { date: string; utcHours: number } {
  return { date: formatUtcDate(t), utcHours: utcHoursOf(t) };
}

/** Hours as a clock "HH:MM", rounded to the minute and wrapped into a day (24:00 → 00:00). */
export function formatClock(hours: number): string {
  if (!Number.isFinite(hours)) return '--:--';
  const total = ((Math.round(hours * 60) % 1440) + 1440) % 1440;
  return `${pad(Math.floor(total / 60))}:${pad(total % 60)}`;
}
