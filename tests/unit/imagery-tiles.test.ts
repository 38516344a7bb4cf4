import { describe, expect, test } from 'vitest';
import { geodeticTmsLevel } from '../../src/layers/globe/imagery-tiles';

describe('geodeticTmsLevel', () => {
  test('level 0 is two tiles side by side; level 2 is 8 × 4', () => {
    const l0 = geodeticTmsLevel('/img/', 0);
    expect([l0.width, l0.height]).toEqual([512, 256]);
    expect(l0.tiles.map((t) => t.url)).toEqual(['/img/0/0/0.jpg', '/img/0/1/0.jpg']);
    const l2 = geodeticTmsLevel('/img', 2);
    expect([l2.width, l2.height, l2.tiles.length]).toEqual([2048, 1024, 32]);
  });

  test('TMS row 0 is the south: it lands at the bottom of the texture', () => {
    const l2 = geodeticTmsLevel('/img', 2);
    const south = l2.tiles.find((t) => t.url === '/img/2/0/0.jpg')!;
    const north = l2.tiles.find((t) => t.url === '/img/2/7/3.jpg')!;
    expect([south.x, south.y]).toEqual([0, 768]);
    expect([north.x, north.y]).toEqual([1792, 0]);
  });
});
