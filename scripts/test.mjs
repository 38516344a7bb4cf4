// npm test: dependencies, Chromium, build, then unit tests and browser (render + e2e) tests.
// Stops at the first failing step and exits with its code.

import { existsSync, readFileSync, rmSync } from 'node:fs';
import path from 'node:path';
import { build, ensureChromium, ensureDeps, repoRoot, run, StepError } from './lib/setup.mjs';

const BROWSER_CONFIG = 'vitest.browser.config.ts';

/** @type {string[]} */
const done = [];
/** Test counts over all suites, from Vitest's JSON reports. */
const counts = { passed: 0, failed: 0, skipped: 0 };

/** @param {string} name @param {() => Promise<void>} fn */
async function step(name, fn) {
  const t0 = Date.now();
  try {
    await fn();
  } catch (err) {
    const code = err instanceof StepError ? err.exitCode : 1;
    console.error(`[worldframe] ${name}: ${err instanceof Error ? err.message : err}`);
    summary(`FAILED at ${name} (exit ${code})`);
    process.exit(code || 1);
  }
  done.push(`${name} ${((Date.now() - t0) / 1000).toFixed(1)}s`);
}

/** @param {string} verdict */
function summary(verdict) {
  console.log(`\nWorldframe tests: ${verdict}${done.length ? ` [${done.join(', ')}]` : ''}`);
  // The plain closing line CI reads: "N passed, N failed".
  console.log(`tests: ${counts.passed} passed, ${counts.failed} failed, ${counts.skipped} skipped`);
}

/** @param {string} name @param {string[]} args */
async function vitest(name, args) {
  const report = path.join(repoRoot, 'test-results', `vitest-${name}.json`);
  rmSync(report, { force: true });
  const code = await run('npx', ['vitest', 'run', ...args, '--reporter=default', '--reporter=json', `--outputFile.json=${report}`], {});
  if (existsSync(report)) {
    const r = JSON.parse(readFileSync(report, 'utf8'));
    counts.passed += r.numPassedTests ?? 0;
    counts.failed += r.numFailedTests ?? 0;
    counts.skipped += (r.numPendingTests ?? 0) + (r.numTodoTests ?? 0);
  }
  if (code !== 0) throw new StepError(`vitest ${name} failed (exit ${code})`, code);
}

await step('deps', ensureDeps);
await step('chromium', ensureChromium);
await step('build', build);
await step('unit', () => vitest('unit', []));
if (existsSync(path.join(repoRoot, BROWSER_CONFIG))) {
  await step('browser', () => vitest('browser', ['-c', BROWSER_CONFIG]));
} else {
  console.log(`[worldframe] note: ${BROWSER_CONFIG} not found, skipping render and e2e tests`);
  done.push('browser skipped');
}
summary('all passed');
