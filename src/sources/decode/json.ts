// JSON messages, optionally with a JSON Schema. Binary fields travel as base64 strings
// (`contentEncoding: base64` in the schema); they are turned back into bytes here so the
// canonical step sees the same Uint8Array as for the binary encodings.

import type { DecoderFactory } from './types.js';

type Convert = (value: unknown) => unknown;

interface JsonSchemaNode {
  type?: string | string[];
  contentEncoding?: string;
  properties?: Record<string, JsonSchemaNode>;
  items?: JsonSchemaNode;
}

export function base64ToBytes(s: string): Uint8Array {
  const bin = atob(s);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

/** A converter for one schema node, or undefined when nothing below it is base64. */
function compile(node: JsonSchemaNode | undefined): Convert | undefined {
  if (!node || typeof node !== 'object') return undefined;
  if (node.contentEncoding === 'base64') {
    return (v) => (typeof v === 'string' ? base64ToBytes(v) : v);
  }
  if (node.properties) {
    const props = Object.entries(node.properties)
      .map(([k, n]) => [k, compile(n)] as const)
      .filter((e): e is readonly [string, Convert] => e[1] !== undefined);
    if (props.length === 0) return undefined;
    return (v) => {
      if (v && typeof v === 'object') {
        const o = v as Record<string, unknown>;
        for (const [k, c] of props) if (k in o) o[k] = c(o[k]);
      }
      return v;
    };
  }
  const item = compile(node.items);
  if (item) return (v) => (Array.isArray(v) ? v.map(item) : v);
  return undefined;
}

const text = new TextDecoder();

export const jsonDecoders: DecoderFactory = {
  messageEncoding: 'json',
  schemaEncodings: ['jsonschema', ''],
  create(_name, schemaEncoding, schemaData) {
    const schema = schemaEncoding === 'jsonschema' && schemaData.byteLength > 0
      ? (JSON.parse(text.decode(schemaData)) as JsonSchemaNode)
      : undefined;
    const convert = compile(schema);
    return (data) => {
      const value: unknown = JSON.parse(text.decode(data));
      return convert ? convert(value) : value;
    };
  },
};
