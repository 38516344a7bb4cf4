// Message definitions for writing: the standard ROS types come from @foxglove/rosmsg-msgs-common
// (ROS 1 Noetic and ROS 2 Humble), the Foxglove types from @foxglove/schemas' own ROS
// generator. From them we produce the schema text a real bag carries (the root .msg
// followed by '===\nMSG: pkg/Type' sections for every dependency).

import type { MessageDefinition } from '@foxglove/message-definition';
import { parse, stringify } from '@foxglove/rosmsg';
import common from '@foxglove/rosmsg-msgs-common';
import { foxgloveMessageSchemas, generateRosMsgMergedSchema } from '@foxglove/schemas/internal.js';

export type RosVersion = 1 | 2;

export interface RosSchema {
  /** 'pkg/Type' (ROS 1) or 'pkg/msg/Type' (ROS 2). */
  name: string;
  encoding: 'ros1msg' | 'ros2msg';
  text: string;
  /** Root first, as the serializers expect. */
  definitions: MessageDefinition[];
}

const SEPARATOR = '='.repeat(80);

/** 'sensor_msgs/msg/PointCloud2' or 'sensor_msgs/PointCloud2' -> ['sensor_msgs', 'PointCloud2']. */
export function splitRosName(name: string): [string, string] {
  const parts = name.split('/').filter((p) => p && p !== 'msg');
  if (parts.length !== 2) throw new Error(`'${name}' is not a ROS message type name (pkg/Type)`);
  return [parts[0], parts[1]];
}

const field = (name: string, type: string, extra: Partial<MessageDefinition['definitions'][number]> = {}) =>
  ({ name, type, isComplex: false, isArray: false, ...extra });

// Types the demo recording needs that rosmsg-msgs-common does not ship (same in ROS 1 and 2).
const SUPPLEMENT: Record<string, MessageDefinition> = {
  'map_msgs/OccupancyGridUpdate': {
    name: 'map_msgs/OccupancyGridUpdate',
    definitions: [
      field('header', 'std_msgs/Header', { isComplex: true }), field('x', 'int32'), field('y', 'int32'),
      field('width', 'uint32'), field('height', 'uint32'), field('data', 'int8', { isArray: true }),
    ],
  },
};

const tables = new Map<RosVersion, Record<string, MessageDefinition>>();

function table(version: RosVersion): Record<string, MessageDefinition> {
  let t = tables.get(version);
  if (!t) {
    t = { ...(version === 1 ? common.ros1 : common.ros2humble) as unknown as Record<string, MessageDefinition>, ...SUPPLEMENT };
    tables.set(version, t);
  }
  return t;
}

/** Definitions reachable from `root`, root first. */
export function collectDefinitions(root: string, defs: Record<string, MessageDefinition>): MessageDefinition[] {
  const out: MessageDefinition[] = [];
  const seen = new Set<string>();
  const visit = (name: string) => {
    if (seen.has(name)) return;
    const def = defs[name];
    if (!def) throw new Error(`no definition for ${name}`);
    seen.add(name);
    out.push(def);
    for (const f of def.definitions) if (f.isComplex === true && f.isConstant !== true) visit(f.type);
  };
  visit(root);
  return out;
}

function mergedText(defs: MessageDefinition[], version: RosVersion): string {
  return defs.map((d, i) => {
    let body = stringify([d]);
    // ROS 2 spells its time types as messages; rosmsg parses them back to time/duration.
    if (version === 2) body = body.replace(/^time /gm, 'builtin_interfaces/Time ').replace(/^duration /gm, 'builtin_interfaces/Duration ');
    return i === 0 ? body : `${SEPARATOR}\nMSG: ${d.name}\n${body}`;
  }).join('\n');
}

export function rosSchema(typeName: string, version: RosVersion): RosSchema {
  const [pkg, type] = splitRosName(typeName);
  const name = version === 1 ? `${pkg}/${type}` : `${pkg}/msg/${type}`;
  const encoding = version === 1 ? 'ros1msg' : 'ros2msg';
  let text: string;
  if (pkg === 'foxglove_msgs') {
    const schema = (foxgloveMessageSchemas as Record<string, Parameters<typeof generateRosMsgMergedSchema>[0]>)[type];
    if (!schema) throw new Error(`@foxglove/schemas has no ${type}`);
    text = generateRosMsgMergedSchema(schema, { rosVersion: version });
  } else {
    text = mergedText(collectDefinitions(`${pkg}/${type}`, table(version)), version);
  }
  return { name, encoding, text, definitions: parse(text, { ros2: version === 2 }) };
}

/** Standard ROS definitions reachable from a type, for the protobuf and JSON schema generators. */
export function rosDefinitionsFor(typeName: string, version: RosVersion = 1): MessageDefinition[] {
  const [pkg, type] = splitRosName(typeName);
  return collectDefinitions(`${pkg}/${type}`, table(version));
}
