// Bundles the Deno benchmark into one ES module, .gpu/bench.js, with the TypeGPU esbuild plugin
// (a Vite library bundle was seen to drop a TypeGPU side effect; esbuild's keeps it).
import { build } from 'esbuild';
import typegpu from 'unplugin-typegpu/esbuild';

await build({
  entryPoints: ['src/cli/bench-deno.ts'],
  outfile: '.gpu/bench.js',
  bundle: true,
  format: 'esm',
  platform: 'browser',
  target: 'es2022',
  plugins: [typegpu({})],
  logLevel: 'warning',
});
console.log('wrote .gpu/bench.js');
