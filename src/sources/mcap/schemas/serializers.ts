// Message object -> wire bytes for each encoding, built once per channel. Objects are written
// in the shape of their schema, with stamps as {sec, nsec} in every encoding (protobuf
// Timestamp/Duration fields are converted to {seconds, nanos} here).

import type { MessageDefinition } from '@foxglove/message-definition';
import { MessageWriter as Ros1Writer } from '@foxglove/rosmsg-serialization';
import { MessageWriter as CdrWriter } from '@foxglove/rosmsg2-serialization';
import protobuf from 'protobufjs';
import 'protobufjs/ext/descriptor.js';
import { withRosDefaults } from './ros-defaults.js';

export type Serializer = (message: unknown) => Uint8Array;

export function ros1Serializer(definitions: MessageDefinition[]): Serializer {
  const w = new Ros1Writer(definitions);
  return (m) => w.writeMessage(withRosDefaults(m, definitions));
}

export function cdrSerializer(definitions: MessageDefinition[]): Serializer {
  const w = new CdrWriter(definitions);
  return (m) => w.writeMessage(withRosDefaults(m, definitions));
}

const TIME_TYPES = new Set(['.google.protobuf.Timestamp', '.google.protobuf.Duration', 'google.protobuf.Timestamp', 'google.protobuf.Duration']);

function protoTimes(value: unknown, type: protobuf.Type): unknown {
  if (value === null || typeof value !== 'object') return value;
  const src = value as Record<string, unknown>;
  const out: Record<string, unknown> = { ...src };
  for (const field of type.fieldsArray) {
    const v = src[field.name];
    if (v === undefined || v === null) continue;
    const resolved = field.resolve().resolvedType;
    if (!(resolved instanceof protobuf.Type)) continue;
    const convert = (x: unknown): unknown => {
      if (TIME_TYPES.has(resolved.fullName) && x !== null && typeof x === 'object' && 'sec' in x) {
        const t = x as { sec: number | bigint; nsec?: number; nanosec?: number };
        return { seconds: Number(t.sec), nanos: t.nsec ?? t.nanosec ?? 0 };
      }
      return protoTimes(x, resolved);
    };
    out[field.name] = Array.isArray(v) ? v.map(convert) : convert(v);
  }
  return out;
}

export function protobufSerializer(descriptorSet: Uint8Array, typeName: string): Serializer {
  const type = protobuf.Root.fromDescriptor(descriptorSet, { keepCase: true }).lookupType(typeName);
  return (m) => type.encode(type.fromObject(protoTimes(m, type) as Record<string, unknown>)).finish();
}

function toBase64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

const encoder = new TextEncoder();

/** Bytes as base64 (the Foxglove JSON convention), other typed arrays as arrays, bigint as number. */
export function jsonSerializer(): Serializer {
  return (m) => encoder.encode(JSON.stringify(m, (_k, v: unknown) => {
    if (v instanceof Uint8Array) return toBase64(v);
    if (ArrayBuffer.isView(v)) return Array.from(v as unknown as ArrayLike<number>);
    if (typeof v === 'bigint') return Number(v);
    return v;
  }));
}
