import { defineConfig } from 'vitest/config';
import typegpu from 'unplugin-typegpu/vite';

// Unit tests: core/ and the pure halves of layers and sources, in plain Node.
// The TypeGPU plugin lets TGSL functions run on the CPU too, so shader maths is tested here.
export default defineConfig({
  plugins: [typegpu({})],
  test: { include: ['tests/unit/**/*.test.ts'], environment: 'node' },
});
