// An MCAP behind a URL, read lazily with HTTP range requests: opening fetches the header, the
// footer and the summary; chunks are fetched only when messages in them are read.

import type { ByteSource } from './byte-source.js';
import { checkRange, memorySource } from './byte-source.js';
import { ByteSourceError, errorMessage } from './errors.js';

export interface UrlSourceOptions {
  /** Extra request headers (e.g. Authorization). */
  headers?: Record<string, string>;
  /**
   * What to do when the server ignores `Range` and answers 200 with the whole body:
   * 'error' (default) refuses with a readable message and stops the download;
   * 'download' keeps the full body in memory and reads from it.
   */
  ifRangesUnsupported?: 'error' | 'download';
  /** Replaces the global fetch (tests, custom transports). */
  fetch?: typeof fetch;
}

export function urlSource(url: string | URL, options: UrlSourceOptions = {}): ByteSource {
  const href = String(url);
  const doFetch = options.fetch ?? globalThis.fetch.bind(globalThis);
  let opened: Promise<ByteSource | number> | undefined;

  async function request(start: number, endInclusive: number): Promise<Response> {
    let res: Response;
    try {
      res = await doFetch(href, { headers: { ...options.headers, Range: `bytes=${start}-${endInclusive}` } });
    } catch (e) {
      throw new ByteSourceError(`could not fetch ${href}: ${errorMessage(e)}`, { cause: e });
    }
    if (res.status !== 200 && res.status !== 206) {
      await res.body?.cancel().catch(() => {});
      throw new ByteSourceError(`HTTP ${res.status} ${res.statusText} for ${href}`);
    }
    return res;
  }

  // The first request both learns the size and checks that ranges are honoured.
  async function open(): Promise<ByteSource | number> {
    const res = await request(0, 0);
    if (res.status === 200) {
      if (options.ifRangesUnsupported === 'download') {
        return memorySource(await res.arrayBuffer(), href);
      }
      await res.body?.cancel().catch(() => {});
      throw new ByteSourceError(
        `the server for ${href} ignored the Range header (HTTP 200 instead of 206), so the file cannot be read lazily; ` +
        `serve it with byte-range support, or open it with { ifRangesUnsupported: 'download' } to fetch it whole`,
      );
    }
    await res.arrayBuffer();
    const total = /\/(\d+)\s*$/.exec(res.headers.get('Content-Range') ?? '')?.[1];
    if (total === undefined) {
      throw new ByteSourceError(
        `the server for ${href} answered 206 without a readable Content-Range total ` +
        `(cross-origin servers must list Content-Range in Access-Control-Expose-Headers)`,
      );
    }
    return Number(total);
  }

  const ready = () => (opened ??= open());

  return {
    description: href,
    async size() {
      const r = await ready();
      return typeof r === 'number' ? r : r.size();
    },
    async read(offset, length) {
      const r = await ready();
      if (typeof r !== 'number') return r.read(offset, length);
      checkRange(offset, length, r, href);
      if (length === 0) return new Uint8Array(0);
      const res = await request(offset, offset + length - 1);
      if (res.status !== 206) {
        await res.body?.cancel().catch(() => {});
        throw new ByteSourceError(`the server for ${href} stopped honouring Range requests (HTTP ${res.status})`);
      }
      const startAt = /bytes\s+(\d+)-/.exec(res.headers.get('Content-Range') ?? '')?.[1];
      const bytes = new Uint8Array(await res.arrayBuffer());
      if ((startAt !== undefined && Number(startAt) !== offset) || bytes.byteLength !== length) {
        throw new ByteSourceError(
          `the server for ${href} returned ${bytes.byteLength} bytes from ${startAt ?? '?'} for a request of ${length} bytes at ${offset}`,
        );
      }
      return bytes;
    },
  };
}
