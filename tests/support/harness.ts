import { afterAll, beforeAll } from 'vitest';
import { ensureBuilt } from '../../src/cli/ensure-build';
import { openHarness, type HarnessSession } from '../../src/cli/harness-driver';

/** One render-harness page for a test file: opened before its tests, closed after them. */
export function useHarness(opts: Parameters<typeof openHarness>[0] = {}): () => HarnessSession {
  let session: HarnessSession | undefined;
  beforeAll(async () => {
    session = await openHarness({ dist: ensureBuilt(), ...opts });
  });
  afterAll(async () => {
    await session?.close();
  });
  return () => {
    if (!session) throw new Error('the harness is not open (used outside a test?)');
    return session;
  };
}
