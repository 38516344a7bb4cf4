// JSON Schemas for writing: the Foxglove ones as published in @foxglove/schemas, and standard
// ROS types translated from their definitions (byte arrays as base64 strings, like Foxglove's).

import type { MessageDefinition, MessageDefinitionField } from '@foxglove/message-definition';
import * as foxgloveJson from '@foxglove/schemas/jsonschema.js';
import { rosDefinitionsFor } from './ros-definitions.js';

type Node = Record<string, unknown>;

const TIME: Node = { type: 'object', properties: { sec: { type: 'integer' }, nsec: { type: 'integer' } } };

function fieldNode(f: MessageDefinitionField, byName: Map<string, MessageDefinition>): Node {
  if (f.isArray === true && (f.type === 'uint8' || f.type === 'int8')) return { type: 'string', contentEncoding: 'base64' };
  let item: Node;
  if (f.isComplex === true) item = messageNode(byName.get(f.type), byName);
  else if (f.type === 'time' || f.type === 'duration') item = TIME;
  else if (f.type === 'string' || f.type === 'wstring') item = { type: 'string' };
  else if (f.type === 'bool') item = { type: 'boolean' };
  else if (f.type.startsWith('float')) item = { type: 'number' };
  else item = { type: 'integer' };
  return f.isArray === true ? { type: 'array', items: item } : item;
}

function messageNode(def: MessageDefinition | undefined, byName: Map<string, MessageDefinition>): Node {
  const properties: Record<string, Node> = {};
  for (const f of def?.definitions ?? []) if (f.isConstant !== true) properties[f.name] = fieldNode(f, byName);
  return { type: 'object', title: def?.name, properties };
}

/** 'foxglove.PointCloud' or a ROS type such as 'visualization_msgs/MarkerArray'. */
export function jsonSchema(typeName: string): object {
  if (typeName.startsWith('foxglove.')) {
    const s = (foxgloveJson as unknown as Record<string, object>)[typeName.slice('foxglove.'.length)];
    if (!s) throw new Error(`@foxglove/schemas has no JSON schema for ${typeName}`);
    return s;
  }
  const defs = rosDefinitionsFor(typeName);
  const byName = new Map(defs.map((d) => [d.name ?? '', d]));
  return messageNode(defs[0], byName);
}
