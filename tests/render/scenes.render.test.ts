import { describe, expect, test } from 'vitest';
import { imageToPng } from '../../src/cli/harness-driver';
import { useHarness } from '../support/harness';
import { TONEMAPS } from '../../src/engine/present/tonemap';
import type { HarnessRenderRequest } from '../../src/app/harness';
import { compareWithGolden } from '../support/golden';

// Named scenes rendered at small sizes in headless Chromium (WebGPU on SwiftShader) and
// compared with goldens that a person has looked at.

const W = 256;
const H = 160;

const session = useHarness();

async function expectGolden(name: string, req: HarnessRenderRequest) {
  const img = await session().call('render', req);
  expect(img.errors, 'the renderer reported errors').toEqual([]);
  const result = compareWithGolden(name, imageToPng(img));
  expect(result.ok, result.message).toBe(true);
}

describe('render goldens', () => {
  test('the globe from orbit', async () => {
    await expectGolden('globe', { scene: 'globe', width: W, height: H });
  });

  test('street level in Helsinki: ENU grid and axis triad', async () => {
    await expectGolden('street', { scene: 'street', width: W, height: H });
  });

  test.each(TONEMAPS)('tonemap %s on the HDR swatches', async (tonemap) => {
    await expectGolden(`tonemap-${tonemap}`, { scene: 'tonemap-swatches', width: W, height: H, tonemap });
  });

  test('the background is presented exactly, whatever the tonemap and exposure', async () => {
    // tonemap-swatches clears to display grey 0.25 → 64 in 8 bits; corners are background.
    for (const tonemap of TONEMAPS) {
      const img = imageToPng(await session().call('render', { scene: 'tonemap-swatches', width: 64, height: 40, tonemap, exposure: 3 }));
      for (const [x, y] of [[0, 0], [63, 0], [0, 39], [63, 39]]) {
        const i = (y * 64 + x) * 4;
        expect([img.data[i], img.data[i + 1], img.data[i + 2]], `${tonemap} corner ${x},${y}`).toEqual([64, 64, 64]);
      }
    }
  });

  test('tonemaps differ where they should: a radiance-16 white swatch', async () => {
    // Column 5 of row 1 (white × 16): None clips to 255; ACES and Neutral approach but stay
    // below or at white; AgX desaturates to near white. Mid grey (column 3, radiance 1) must
    // be darker than white under every curve except None.
    const probe = async (tonemap: string) => {
      const png = imageToPng(await session().call('render', { scene: 'tonemap-swatches', width: W, height: H, tonemap: tonemap as never }));
      const at = (x: number, y: number) => png.data[(y * W + x) * 4];
      return { bright: at(173, 40), mid: at(128, 40) };
    };
    const none = await probe('none');
    const aces = await probe('aces');
    expect(none.bright).toBe(255);
    expect(none.mid).toBe(255); // radiance 1.0 → encoded 1.0 without a curve
    expect(aces.mid).toBeLessThan(230);
    expect(aces.bright).toBeGreaterThan(aces.mid);
  });
});
