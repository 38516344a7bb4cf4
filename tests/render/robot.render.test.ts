import { describe, expect, test } from 'vitest';
import { imageToPng } from '../../src/cli/harness-driver';
import type { HarnessRenderRequest } from '../../src/app/harness';
import { colormapNames } from '../../src/layers/points/colormaps';
import { useHarness } from '../support/harness';
import { compareWithGolden } from '../support/golden';
import { fractionDifferentFromFirstPixel } from '../support/png';

// The robotics layers in headless Chromium (WebGPU on SwiftShader): the real 16-ring scan
// under every colormap and as rgb, the demo drive's lidar over Helsinki with decay (both
// encodings must draw the same picture), and the look chain (EDL, SSAO) on and off.

const session = useHarness();

async function render(req: HarnessRenderRequest) {
  const img = await session().call('render', req);
  expect(img.errors, 'the renderer reported errors').toEqual([]);
  return imageToPng(img);
}

async function expectGolden(name: string, req: HarnessRenderRequest) {
  const result = compareWithGolden(name, await render(req));
  expect(result.ok, result.message).toBe(true);
}

describe('point clouds', () => {
  test.each([...colormapNames])('the shared PCD scan coloured by height through %s', async (colormap) => {
    await expectGolden(`pcd-${colormap}`, { scene: 'pointcloud-file', params: { colormap, color: 'axis' }, width: 200, height: 130 });
  });

  test('the shared PCD scan in its own packed rgb', async () => {
    await expectGolden('pcd-rgb', { scene: 'pointcloud-file', params: { color: 'rgb' }, width: 200, height: 130 });
  });

  test('the demo drive over Helsinki: the last second of lidar sweeps, each where it was measured', async () => {
    await expectGolden('helsinki-drive-decay', { scene: 'helsinki-drive', params: { t: 20, decay: 1, size: 1 }, width: 320, height: 200, settleMs: 60_000 });
  });

  test('the depth camera back-projected on the GPU: points ahead of the robot, coloured by depth', async () => {
    const req = (depth: number): HarnessRenderRequest => ({ scene: 'helsinki-drive', params: { t: 20, size: 2, depth }, width: 240, height: 150, settleMs: 60_000 });
    const on = await render(req(1));
    const off = await render(req(0));
    let ahead = 0, behind = 0;
    for (let i = 0; i < on.data.length; i += 4) {
      const d = Math.abs(on.data[i] - off.data[i]) + Math.abs(on.data[i + 1] - off.data[i + 1]) + Math.abs(on.data[i + 2] - off.data[i + 2]);
      if (d > 30) { if ((i / 4 / on.width) < on.height / 2) ahead++; else behind++; }
    }
    // The camera looks up the street from behind the robot: the depth camera looks forward.
    expect(ahead).toBeGreaterThan(150);
    expect(behind).toBeLessThan(ahead / 10);
    const result = compareWithGolden('helsinki-drive-depth', on);
    expect(result.ok, result.message).toBe(true);
  });

  test('the protobuf recording draws what the ROS 2 one draws', async () => {
    const req = (encoding: string): HarnessRenderRequest => ({ scene: 'helsinki-drive', params: { t: 20, decay: 1, size: 1, encoding }, width: 320, height: 200, settleMs: 60_000 });
    const cdr = await render(req('cdr'));
    const pb = await render(req('protobuf'));
    let differ = 0;
    for (let i = 0; i < cdr.data.length; i += 4) if (Math.abs(cdr.data[i] - pb.data[i]) > 8 || Math.abs(cdr.data[i + 1] - pb.data[i + 1]) > 8) differ++;
    expect(differ / (cdr.width * cdr.height)).toBeLessThan(0.002);
  });
});

describe('the look chain', () => {
  const boxes: HarnessRenderRequest = { scene: 'draw-calls', width: 240, height: 150 };

  test('eye-dome lighting outlines silhouettes and leaves the background alone', async () => {
    const off = await render(boxes);
    const on = await render({ ...boxes, look: { edl: { enabled: true } } });
    await expectGolden('look-edl', { ...boxes, look: { edl: { enabled: true } } });
    let darker = 0, lighter = 0;
    for (let i = 0; i < on.data.length; i += 4) {
      const d = on.data[i] + on.data[i + 1] + on.data[i + 2] - (off.data[i] + off.data[i + 1] + off.data[i + 2]);
      if (d < -30) darker++;
      if (d > 3) lighter++;
    }
    expect(darker / (on.width * on.height)).toBeGreaterThan(0.01);
    expect(lighter).toBe(0); // EDL only darkens
    expect([...on.data.subarray(0, 4)]).toEqual([...off.data.subarray(0, 4)]); // a background corner
  });

  test('SSAO darkens creases at street level and nothing in the sky', async () => {
    const street: HarnessRenderRequest = { scene: 'helsinki', params: { view: 'street' }, width: 240, height: 150 };
    const off = await render(street);
    const on = await render({ ...street, look: { ssao: { enabled: true, radius: 1.5 } } });
    await expectGolden('look-ssao', { ...street, look: { ssao: { enabled: true, radius: 1.5 } } });
    let darker = 0;
    for (let i = 0; i < on.data.length; i += 4) if (on.data[i] + on.data[i + 1] + on.data[i + 2] < off.data[i] + off.data[i + 1] + off.data[i + 2] - 6) darker++;
    expect(darker / (on.width * on.height)).toBeGreaterThan(0.005);
    expect([...on.data.subarray(0, 4)]).toEqual([...off.data.subarray(0, 4)]); // sky: top-left corner
    expect(fractionDifferentFromFirstPixel(await render({ ...street, look: 'robot' }))).toBeGreaterThan(0.3);
  });
});
