// Protobuf schemas for writing. MCAP stores a protobuf schema as a binary FileDescriptorSet.
// The Foxglove types come from @foxglove/schemas' .proto generator; standard ROS types (for
// recordings that carry e.g. visualization_msgs in protobuf) are translated field by field
// from their ROS definitions, keeping the snake_case names.

import type { MessageDefinition, MessageDefinitionField } from '@foxglove/message-definition';
import protobuf from 'protobufjs';
import descriptor from 'protobufjs/ext/descriptor.js';
import { foxgloveEnumSchemas, foxgloveMessageSchemas, generateProto } from '@foxglove/schemas/internal.js';
import { rosDefinitionsFor, splitRosName } from './ros-definitions.js';

type FoxgloveSchema = Parameters<typeof generateProto>[0];
type FoxgloveEnum = Parameters<typeof generateProto>[1][number];

const SCHEMAS = foxgloveMessageSchemas as Record<string, FoxgloveSchema>;
const ENUMS = Object.values(foxgloveEnumSchemas as Record<string, FoxgloveEnum>);

function foxgloveProtoTexts(type: string, out = new Map<string, string>()): Map<string, string> {
  if (out.has(type)) return out;
  const schema = SCHEMAS[type];
  if (!schema) throw new Error(`@foxglove/schemas has no ${type}`);
  out.set(type, generateProto(schema, ENUMS.filter((e) => e.parentSchemaName === type)));
  for (const f of schema.fields) if (f.type.type === 'nested') foxgloveProtoTexts(f.type.schema.name, out);
  return out;
}

const SCALARS: Record<string, string> = {
  bool: 'bool', int8: 'int32', int16: 'int32', int32: 'int32', uint8: 'uint32', uint16: 'uint32', uint32: 'uint32',
  int64: 'int64', uint64: 'uint64', float32: 'float', float64: 'double', string: 'string', wstring: 'string', char: 'uint32', byte: 'uint32',
  time: '.google.protobuf.Timestamp', duration: '.google.protobuf.Duration',
};

function protoField(f: MessageDefinitionField, index: number): string {
  const bytesLike = f.isArray === true && (f.type === 'uint8' || f.type === 'int8' || f.type === 'char' || f.type === 'byte');
  let type: string;
  if (bytesLike) type = 'bytes';
  else if (f.isComplex === true) { const [p, t] = splitRosName(f.type); type = `.${p}.${t}`; }
  else type = SCALARS[f.type] ?? 'string';
  const repeated = f.isArray === true && !bytesLike ? 'repeated ' : '';
  return `  ${repeated}${type} ${f.name} = ${index};`;
}

function rosProtoText(def: MessageDefinition): string {
  const [pkg, type] = splitRosName(def.name ?? '');
  const fields = def.definitions.filter((f) => f.isConstant !== true).map((f, i) => protoField(f, i + 1));
  return `syntax = "proto3";\npackage ${pkg};\nmessage ${type} {\n${fields.join('\n')}\n}\n`;
}

function descriptorSet(texts: Iterable<string>): Uint8Array {
  const root = new protobuf.Root();
  for (const t of texts) protobuf.parse(t, root, { keepCase: true });
  for (const file of ['google/protobuf/timestamp.proto', 'google/protobuf/duration.proto']) {
    const common = protobuf.common.get(file);
    if (common?.nested) root.addJSON(common.nested);
  }
  root.resolveAll();
  return descriptor.FileDescriptorSet.encode(root.toDescriptor('proto3')).finish();
}

export interface ProtobufSchema {
  /** Fully qualified message name, e.g. 'foxglove.PointCloud'. */
  name: string;
  data: Uint8Array;
}

/** 'foxglove.SceneUpdate', or a ROS type such as 'visualization_msgs/MarkerArray'. */
export function protobufSchema(typeName: string): ProtobufSchema {
  if (typeName.startsWith('foxglove.')) {
    const type = typeName.slice('foxglove.'.length);
    return { name: typeName, data: descriptorSet(foxgloveProtoTexts(type).values()) };
  }
  const [pkg, type] = splitRosName(typeName);
  return { name: `${pkg}.${type}`, data: descriptorSet(rosDefinitionsFor(typeName).map(rosProtoText)) };
}

/** A schema from hand-written .proto text (one or more files' text). */
export function protobufSchemaFromText(name: string, protoTexts: readonly string[]): ProtobufSchema {
  return { name, data: descriptorSet(protoTexts) };
}
