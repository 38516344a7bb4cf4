// The ROS serializers need every field present. Writers of test and demo data give only the
// fields they care about; this fills the rest with zero values from the definitions.

import type { MessageDefinition, MessageDefinitionField } from '@foxglove/message-definition';

function zero(field: MessageDefinitionField, byName: Map<string, MessageDefinition>): unknown {
  if (field.isComplex === true) return fill({}, field.type, byName);
  switch (field.type) {
    case 'string': case 'wstring': return '';
    case 'bool': return false;
    case 'time': case 'duration': return { sec: 0, nsec: 0 };
    case 'int64': case 'uint64': return 0n;
    default: return 0;
  }
}

function fill(value: unknown, typeName: string, byName: Map<string, MessageDefinition>): unknown {
  const def = byName.get(typeName);
  if (!def || value === null || typeof value !== 'object') return value;
  const src = value as Record<string, unknown>;
  const out: Record<string, unknown> = { ...src };
  for (const f of def.definitions) {
    if (f.isConstant === true) continue;
    const v = src[f.name];
    if (f.isArray === true) {
      if (v === undefined) {
        out[f.name] = f.arrayLength !== undefined ? Array.from({ length: f.arrayLength }, () => zero(f, byName)) : [];
      } else if (f.isComplex === true && Array.isArray(v)) {
        out[f.name] = v.map((e) => fill(e, f.type, byName));
      }
    } else if (v === undefined) {
      out[f.name] = zero(f, byName);
    } else if (f.isComplex === true) {
      out[f.name] = fill(v, f.type, byName);
    }
  }
  return out;
}

/** `message` with missing fields (at any depth) set to zero values; definitions root first. */
export function withRosDefaults(message: unknown, definitions: readonly MessageDefinition[]): unknown {
  const byName = new Map<string, MessageDefinition>();
  for (const d of definitions) if (d.name !== undefined) byName.set(d.name, d);
  const root = definitions[0];
  if (!root) return message;
  const rootName = root.name ?? '\0root';
  byName.set(rootName, root);
  return fill(message, rootName, byName);
}
