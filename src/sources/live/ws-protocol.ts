// @foxglove/ws-protocol's Node entry is CommonJS whose two classes Node's ESM loader cannot
// see by name (bundlers and Vitest take its ESM build, where they are plain exports). Taking
// them from the namespace's `default` when there is one works under both.

import * as wsProtocol from '@foxglove/ws-protocol';

type Lib = typeof wsProtocol;
const lib: Lib = (wsProtocol as Lib & { default?: Lib }).default ?? wsProtocol;

export const FoxgloveClient = lib.FoxgloveClient;
export type FoxgloveClient = InstanceType<Lib['FoxgloveClient']>;
export const FoxgloveServer = lib.FoxgloveServer;
export type FoxgloveServer = InstanceType<Lib['FoxgloveServer']>;
