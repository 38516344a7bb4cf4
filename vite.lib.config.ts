import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import typegpu from 'unplugin-typegpu/vite';

// The library build: one ES module with typegpu and math.gl kept as dependencies of the
// package. The render tests load this bundle in Chromium, since a library bundle is where a
// dropped TypeGPU side effect would show.
export default defineConfig({
  plugins: [typegpu({})],
  publicDir: false,
  build: {
    outDir: 'dist-lib',
    emptyOutDir: true,
    sourcemap: true,
    target: 'es2022',
    lib: { entry: resolve(import.meta.dirname, 'src/index.ts'), formats: ['es'], fileName: () => 'worldframe.js' },
    rollupOptions: { external: [/^typegpu/, /^@math\.gl\//] },
  },
});
