// Tolerant readers for decoded message fields. The four decoders disagree on small things:
// ROS 1 time is {sec, nsec}, ROS 2 {sec, nanosec}, protobuf {seconds (bigint), nanos}; a
// float64[] is a Float64Array, an Array or absent; protobuf leaves unset messages null;
// bytes may be a Buffer in Node. Each reader accepts all of these and returns one form.

import { identityPose, timeFromParts } from '../../../core/messages/index.js';
import type { Color, KeyValuePair, Pose, Quaternion, Vector2, Vector3 } from '../../../core/messages/index.js';
import { base64ToBytes } from '../json.js';

export type Obj = Record<string, unknown>;

export function obj(v: unknown): Obj {
  return v !== null && typeof v === 'object' ? (v as Obj) : {};
}

export function num(v: unknown, fallback = 0): number {
  if (typeof v === 'number') return v;
  if (typeof v === 'bigint') return Number(v);
  if (typeof v === 'boolean') return v ? 1 : 0;
  if (v !== null && typeof v === 'object' && typeof (v as { toNumber?: unknown }).toNumber === 'function') {
    return (v as { toNumber(): number }).toNumber(); // protobufjs Long
  }
  return fallback;
}

function big(v: unknown): bigint {
  if (typeof v === 'bigint') return v;
  if (typeof v === 'number' && Number.isFinite(v)) return BigInt(Math.trunc(v));
  if (v !== null && typeof v === 'object' && typeof (v as { toString?: unknown }).toString === 'function' && 'low' in v) {
    return BigInt(String(v)); // protobufjs Long
  }
  return 0n;
}

export function str(v: unknown): string {
  return typeof v === 'string' ? v : '';
}

export function bool(v: unknown): boolean {
  return v === true || v === 1;
}

/** Frame ids drop one leading '/', as tf2 does ('/base_link' and 'base_link' are one frame). */
export function frameId(v: unknown): string {
  const s = str(v);
  return s.startsWith('/') ? s.slice(1) : s;
}

/** Any stamp or duration form to nanoseconds. */
export function time(v: unknown): bigint {
  if (typeof v === 'bigint') return v;
  const o = obj(v);
  const sec = o.sec ?? o.seconds ?? o.secs ?? 0;
  const nsec = o.nsec ?? o.nanosec ?? o.nanos ?? o.nsecs ?? 0;
  return timeFromParts(big(sec), big(nsec));
}

/** The stamp of a ROS message (header.stamp) or a Foxglove one (timestamp). */
export function stampOf(m: Obj): bigint {
  return m.header !== undefined ? time(obj(m.header).stamp) : time(m.timestamp);
}

export function frameOf(m: Obj): string {
  return m.header !== undefined ? frameId(obj(m.header).frame_id) : frameId(m.frame_id);
}

export function vec2(v: unknown): Vector2 {
  const o = obj(v);
  return { x: num(o.x), y: num(o.y) };
}

export function vec3(v: unknown): Vector3 {
  const o = obj(v);
  return { x: num(o.x), y: num(o.y), z: num(o.z) };
}

/** An absent quaternion is the identity (protobuf and JSON omit unset messages). */
export function quat(v: unknown): Quaternion {
  if (v === null || typeof v !== 'object') return { x: 0, y: 0, z: 0, w: 1 };
  const o = v as Obj;
  return { x: num(o.x), y: num(o.y), z: num(o.z), w: num(o.w) };
}

export function pose(v: unknown): Pose {
  if (v === null || typeof v !== 'object') return identityPose();
  const o = v as Obj;
  return { position: vec3(o.position), orientation: quat(o.orientation) };
}

export function color(v: unknown): Color {
  const o = obj(v);
  return { r: num(o.r), g: num(o.g), b: num(o.b), a: num(o.a) };
}

export function list(v: unknown): unknown[] {
  if (Array.isArray(v)) return v;
  if (ArrayBuffer.isView(v)) return Array.from(v as unknown as ArrayLike<unknown>);
  return [];
}

export function numbers(v: unknown): number[] {
  return list(v).map((x) => num(x));
}

export function keyValues(v: unknown): KeyValuePair[] {
  return list(v).map((e) => ({ key: str(obj(e).key), value: str(obj(e).value) }));
}

/** Bytes as a plain Uint8Array view (no copy) where possible; base64 text and arrays are converted. */
export function bytes(v: unknown): Uint8Array {
  if (v instanceof Uint8Array) {
    return v.constructor === Uint8Array ? v : new Uint8Array(v.buffer, v.byteOffset, v.byteLength);
  }
  if (ArrayBuffer.isView(v)) return new Uint8Array(v.buffer, v.byteOffset, v.byteLength);
  if (typeof v === 'string') return base64ToBytes(v);
  if (Array.isArray(v)) return Uint8Array.from(v, (x) => num(x));
  return new Uint8Array(0);
}

/** int8[] (occupancy) as an Int8Array over the same bytes. */
export function int8s(v: unknown): Int8Array {
  if (v instanceof Int8Array) return v;
  if (Array.isArray(v)) return Int8Array.from(v, (x) => num(x));
  const b = bytes(v);
  return new Int8Array(b.buffer, b.byteOffset, b.byteLength);
}

export function float32s(v: unknown): Float32Array {
  if (v instanceof Float32Array) return v;
  return Float32Array.from(list(v), (x) => num(x));
}

/** A failed invariant inside one message: reported as that message's decode error. */
export function invalid(why: string): never {
  throw new Error(why);
}
