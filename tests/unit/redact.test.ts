import { describe, expect, test } from 'vitest';
import { redactSecrets } from '../../src/core/redact';

describe('redactSecrets', () => {
  test('masks key, token and session parameters, keeps the rest of the URL', () => {
    expect(redactSecrets('https://tile.googleapis.com/v1/3dtiles/root.json?key=AIzaSyABC-123_x&foo=1')).toBe(
      'https://tile.googleapis.com/v1/3dtiles/root.json?key=…&foo=1',
    );
    expect(redactSecrets('GET /a.glb?session=CLx9&key=k2 failed (403)')).toBe('GET /a.glb?session=…&key=… failed (403)');
    expect(redactSecrets('x?access_token=abc.def y')).toBe('x?access_token=… y');
    expect(redactSecrets('?API_KEY=zz')).toBe('?API_KEY=…');
  });
  test('leaves text without secrets alone', () => {
    expect(redactSecrets('tile http://127.0.0.1/a.b3dm: 404 Not Found')).toBe('tile http://127.0.0.1/a.b3dm: 404 Not Found');
    expect(redactSecrets('monkey=1&keyboard=2')).toBe('monkey=1&keyboard=2');
  });
});
