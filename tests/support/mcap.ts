import type { McapMessage, McapRecording } from '../../src/sources/mcap/index';

/** Reads every message until the end or the first error; returns what came before and the error. */
export async function readUntilError(rec: McapRecording): Promise<{ messages: McapMessage[]; error: unknown }> {
  const messages: McapMessage[] = [];
  try {
    for await (const m of rec.readMessages()) messages.push(m);
  } catch (error) {
    return { messages, error };
  }
  return { messages, error: undefined };
}
