// fetchAsset requests in flight: each gets a request id, a timeout and one settlement. The
// error names the asset (a URDF resolver shows it next to the magenta cube), never the URL
// of the connection.

import { FetchAssetStatus, type FetchAssetResponse } from '@foxglove/ws-protocol';
import { redactSecrets } from '../../core/redact.js';

interface Pending {
  uri: string;
  resolve: (bytes: Uint8Array) => void;
  reject: (err: Error) => void;
  timer: ReturnType<typeof setTimeout>;
}

export class AssetFetchError extends Error {
  constructor(readonly uri: string, reason: string) {
    super(redactSecrets(`asset ${uri} could not be fetched: ${reason}`));
    this.name = 'AssetFetchError';
  }
}

export class AssetRequests {
  private readonly pending = new Map<number, Pending>();
  private nextId = 1;

  /** Sends the request through `send(requestId)`; settles on the response or the timeout. */
  request(uri: string, timeoutMs: number, send: (requestId: number) => void): Promise<Uint8Array> {
    const id = this.nextId++;
    return new Promise<Uint8Array>((resolve, reject) => {
      const timer = setTimeout(() => this.settle(id, new AssetFetchError(uri, `no answer within ${timeoutMs} ms`)), timeoutMs);
      this.pending.set(id, { uri, resolve, reject, timer });
      try {
        send(id);
      } catch (e) {
        this.settle(id, new AssetFetchError(uri, e instanceof Error ? e.message : String(e)));
      }
    });
  }

  /** A response from the server; ones for unknown (timed out) requests are ignored. */
  answer(response: FetchAssetResponse): void {
    if (response.status === FetchAssetStatus.SUCCESS) {
      const d = response.data;
      // Copied out of the socket message so the caller owns a plain, whole buffer.
      this.settle(response.requestId, new Uint8Array(d.buffer, d.byteOffset, d.byteLength).slice());
    } else {
      const p = this.pending.get(response.requestId);
      if (p) this.settle(response.requestId, new AssetFetchError(p.uri, response.error || 'the server refused it'));
    }
  }

  /** Fails every request in flight (the connection went away or the client closed). */
  failAll(reason: string): void {
    for (const [id, p] of [...this.pending]) this.settle(id, new AssetFetchError(p.uri, reason));
  }

  get inFlight(): number { return this.pending.size; }

  private settle(id: number, outcome: Uint8Array | Error): void {
    const p = this.pending.get(id);
    if (!p) return;
    this.pending.delete(id);
    clearTimeout(p.timer);
    if (outcome instanceof Error) p.reject(outcome); else p.resolve(outcome);
  }
}
