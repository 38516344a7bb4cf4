import { describe, expect, test } from 'vitest';
import {
  dateAndHoursFromInstant, formatClock, formatUtcDate, instantFromDateAndHours, parseDate, parseUtcHours,
  utcHoursOf,
} from '../../src/core/sun/time-of-day';

const NOW = Date.UTC(2025, 2, 14, 9, 45, 36); // 2025-03-14 09:45:36Z

const ok = <T>(r: { ok: true; value: T } | { ok: false; error: string }): T => {
  if (!r.ok) throw new Error(r.error);
  return r.value;
};
const err = (r: { ok: boolean; error?: string }) => (r.ok ? undefined : r.error);

describe('dates', () => {
  test('parses YYYY-MM-DD, tolerating spaces and one-digit month/day', () => {
    expect(ok(parseDate('2024-06-20'))).toEqual({ year: 2024, month: 6, day: 20 });
    expect(ok(parseDate(' 2024-2-9 '))).toEqual({ year: 2024, month: 2, day: 9 });
    expect(ok(parseDate('2024-02-29'))).toEqual({ year: 2024, month: 2, day: 29 });
  });

  test('rejects what is not a real date, with a reason, never throwing', () => {
    expect(err(parseDate('2023-02-29'))).toMatch(/no day 29/);
    expect(err(parseDate('2024-13-01'))).toMatch(/month 13/);
    expect(err(parseDate('2024-04-00'))).toMatch(/no day 0/);
    expect(err(parseDate('20-01-01'))).toMatch(/YYYY-MM-DD/);
    expect(err(parseDate('yesterday'))).toMatch(/YYYY-MM-DD/);
    expect(err(parseDate('0999-01-01'))).toMatch(/outside 1000–3000/);
    expect(err(parseDate(undefined as unknown as string))).toBeTruthy();
  });

  test('formats the UTC date, zero-padded', () => {
    expect(formatUtcDate(NOW)).toBe('2025-03-14');
    expect(formatUtcDate(new Date(Date.UTC(1999, 11, 31, 23, 59, 59, 999)))).toBe('1999-12-31');
  });
});

describe('time of day', () => {
  test('numbers and H, H.h, HH:MM, HH:MM:SS text', () => {
    expect(ok(parseUtcHours(13.25))).toBe(13.25);
    expect(ok(parseUtcHours('7'))).toBe(7);
    expect(ok(parseUtcHours('13.5'))).toBe(13.5);
    expect(ok(parseUtcHours('.5'))).toBe(0.5);
    expect(ok(parseUtcHours('13:30'))).toBe(13.5);
    expect(ok(parseUtcHours(' 06:00:36 '))).toBeCloseTo(6.01, 12);
  });

  test('clamps finite values into 0–24', () => {
    expect(ok(parseUtcHours(-3))).toBe(0);
    expect(ok(parseUtcHours(25))).toBe(24);
    expect(ok(parseUtcHours('30:00'))).toBe(24);
    expect(ok(parseUtcHours('-1'))).toBe(0);
  });

  test('rejects garbage with a reason', () => {
    for (const bad of ['', 'noon', '12:60', '12:30:60', '1e3', '0x10', '12:']) {
      expect(err(parseUtcHours(bad)), bad).toBeTruthy();
    }
    expect(err(parseUtcHours(NaN))).toMatch(/not hours/);
    expect(err(parseUtcHours(Infinity))).toBeTruthy();
  });

  test('utcHoursOf is in [0, 24), also before 1970', () => {
    expect(utcHoursOf(NOW)).toBeCloseTo(9.76, 12);
    expect(utcHoursOf(Date.UTC(1969, 6, 20, 20, 17))).toBeCloseTo(20 + 17 / 60, 9);
  });

  test('formatClock rounds to the minute and wraps', () => {
    expect(formatClock(0)).toBe('00:00');
    expect(formatClock(13.5)).toBe('13:30');
    expect(formatClock(23.9999)).toBe('00:00');
    expect(formatClock(24)).toBe('00:00');
    expect(formatClock(-0.5)).toBe('23:30');
    expect(formatClock(NaN)).toBe('--:--');
  });
});

describe('date + time ↔ instant', () => {
  test('combines a date and UTC hours', () => {
    expect(ok(instantFromDateAndHours('2024-06-20', 20.85, NOW))).toBe(Date.UTC(2024, 5, 20, 20, 51));
    expect(ok(instantFromDateAndHours('2024-06-20', '20:51', NOW))).toBe(Date.UTC(2024, 5, 20, 20, 51));
    expect(ok(instantFromDateAndHours('2024-12-31', 24, NOW))).toBe(Date.UTC(2025, 0, 1));
  });

  test('defaults: today (UTC) and now', () => {
    expect(ok(instantFromDateAndHours(undefined, undefined, NOW))).toBe(NOW);
    expect(ok(instantFromDateAndHours('', 12, NOW))).toBe(Date.UTC(2025, 2, 14, 12));
    expect(ok(instantFromDateAndHours('2000-01-01', undefined, new Date(NOW)))).toBe(Date.UTC(2000, 0, 1, 9, 45, 36));
    const live = ok(instantFromDateAndHours());
    expect(Math.abs(live - Date.now())).toBeLessThan(5_000);
  });

  test('passes the first error through', () => {
    expect(err(instantFromDateAndHours('2024-02-30', 'noon', NOW))).toMatch(/no day 30/);
    expect(err(instantFromDateAndHours('2024-02-03', 'noon', NOW))).toMatch(/"noon"/);
  });

  test('round-trips through dateAndHoursFromInstant', () => {
    for (const ms of [NOW, Date.UTC(2024, 1, 29, 0, 0, 0, 1), Date.UTC(1969, 11, 31, 23, 59)]) {
      const { date, utcHours } = dateAndHoursFromInstant(ms);
      expect(ok(instantFromDateAndHours(date, utcHours))).toBe(ms);
    }
    expect(dateAndHoursFromInstant(NOW)).toEqual({ date: '2025-03-14', utcHours: utcHoursOf(NOW) });
  });
});
