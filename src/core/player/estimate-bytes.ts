// A rough, deterministic size of a decoded object, for byte-budgeting caches. Binary payloads
// (point clouds, images, embedded models) dominate and are counted exactly; everything else
// gets a fixed per-value overhead so small-but-numerous marker primitives still count.

const OBJECT_OVERHEAD = 32;
const SLOT = 8;

export function estimateBytes(value: unknown): number {
  const seen = new Set<object>();
  const walk = (v: unknown): number => {
    switch (typeof v) {
      case 'number': case 'boolean': return SLOT;
      case 'bigint': return 16;
      case 'string': return OBJECT_OVERHEAD / 2 + 2 * v.length;
      case 'object': break;
      default: return 0;
    }
    if (v === null) return 0;
    // Shared sub-objects (one view referenced twice, reused colours) count once.
    if (seen.has(v)) return SLOT;
    seen.add(v);
    if (ArrayBuffer.isView(v)) return OBJECT_OVERHEAD + v.byteLength;
    if (v instanceof ArrayBuffer) return OBJECT_OVERHEAD + v.byteLength;
    let n = OBJECT_OVERHEAD;
    if (Array.isArray(v)) { for (const x of v) n += SLOT + walk(x); return n; }
    if (v instanceof Map) { for (const [k, x] of v) n += SLOT * 2 + walk(k) + walk(x); return n; }
    for (const k of Object.keys(v)) n += SLOT + walk((v as Record<string, unknown>)[k]);
    return n;
  };
  return walk(value);
}
