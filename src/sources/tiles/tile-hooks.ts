import { Tile3D } from '@loaders.gl/tiles';

// loaders.gl decides request order and refinement inside Tile3D, whose instances are sealed.
// Its prototype is wrapped once; per tileset, hooks may then take over the screen-space error
// and refine the request priority. Tilesets without hooks keep loaders.gl's behaviour.

export interface TileHooks {
  /** Replaces loaders.gl's screen-space error (pixels). */
  screenSpaceError?(tile: Tile3D, useParentLodMetric: boolean): number;
  /** Refines a live request's priority (lower loads first); a negative result cancels it. */
  priority?(tile: Tile3D, base: number): number;
}

const hooks = new WeakMap<object, TileHooks>();
const WRAPPED = Symbol.for('worldframe.tileHooks');

type Proto = Record<PropertyKey, unknown> & {
  _getPriority(this: Tile3D): number;
  getScreenSpaceError(this: Tile3D, frameState: unknown, useParent: boolean): number;
};

function wrapOnce(): void {
  const proto = Tile3D.prototype as unknown as Proto;
  if (proto[WRAPPED]) return;
  const priority = proto._getPriority;
  const sse = proto.getScreenSpaceError;
  const of = (t: Tile3D) => hooks.get((t as unknown as { tileset: object }).tileset);
  proto._getPriority = function (this: Tile3D) {
    const base = priority.call(this);
    const h = of(this)?.priority;
    return h && base >= 0 ? h(this, base) : base;
  };
  proto.getScreenSpaceError = function (this: Tile3D, frameState: unknown, useParent: boolean) {
    const h = of(this)?.screenSpaceError;
    return h ? h(this, useParent) : sse.call(this, frameState, useParent);
  };
  proto[WRAPPED] = true;
}

export function setTileHooks(tileset: object, h: TileHooks): void {
  wrapOnce();
  hooks.set(tileset, h);
}
