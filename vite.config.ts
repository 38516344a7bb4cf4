import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import typegpu from 'unplugin-typegpu/vite';

// Two pages: the viewer (index.html) and the render harness (harness.html) that the render
// CLI, the render tests and the browser benchmarks drive through headless Chromium.
export default defineConfig({
  plugins: [typegpu({})],
  build: {
    target: 'es2022',
    sourcemap: true,
    rollupOptions: {
      input: { main: resolve(import.meta.dirname, 'index.html'), harness: resolve(import.meta.dirname, 'harness.html') },
    },
  },
  server: { host: '127.0.0.1' },
});
