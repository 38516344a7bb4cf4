import { describe, expect, test } from 'vitest';
import * as d from 'typegpu/data';
import { CloudParams, pointBoundsShaderCode, pointShaderCode } from '../../src/layers/points/point-shader';

// The layer writes CloudParams by hand at fixed word offsets: the struct must keep that layout.
describe('point shader parameters', () => {
  test('CloudParams is 192 bytes: 40 words of cloud params, then the 8-word depth block', () => {
    expect(d.sizeOf(CloudParams)).toBe(192);
  });

  test('both shaders resolve with the depth back-projection and the float keys folded in', () => {
    const render = pointShaderCode();
    expect(render).toMatch(/fn pointVertex\(/);
    expect(render).toMatch(/fn pointVertexList\(/);
    expect(render).toMatch(/backProjectPixel|fn \w*backProject/i);
    const bounds = pointBoundsShaderCode();
    expect(bounds).toMatch(/fn boundsMain\(/);
    expect(bounds).not.toMatch(/@vertex/);
  });
});
