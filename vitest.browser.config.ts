// Browser suites (render goldens + end to end): Debian's Chromium driven from Node by
// playwright-core. One file at a time, one worker: each launches a browser on a small machine.

import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/render/**/*.test.ts', 'tests/e2e/**/*.test.ts'],
    environment: 'node',
    fileParallelism: false,
    testTimeout: 180_000,
    hookTimeout: 180_000,
    pool: 'forks',
    maxWorkers: 1,
  },
});
