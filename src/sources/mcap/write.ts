// Writing MCAP recordings (tests, the demo recording). Channels are declared with a message
// encoding and a schema name; the matching schema (ros1msg, ros2msg, protobuf
// FileDescriptorSet, JSON Schema) is generated and registered once, and messages are given as
// plain objects shaped like their schema.

import { parse } from '@foxglove/rosmsg';
import { parseRos2idl } from '@foxglove/ros2idl-parser';
import type { MessageDefinition } from '@foxglove/message-definition';
import { McapWriter, type IWritable } from '@mcap/core';
import lz4 from 'lz4js';
import { jsonSchema } from './schemas/json-schemas.js';
import { protobufSchema, protobufSchemaFromText } from './schemas/protobuf-schemas.js';
import { rosSchema } from './schemas/ros-definitions.js';
import { cdrSerializer, jsonSerializer, protobufSerializer, ros1Serializer, type Serializer } from './schemas/serializers.js';

export type WireEncoding = 'ros1' | 'cdr' | 'protobuf' | 'json';

/** A schema given by hand instead of generated from the type name. */
export type CustomSchema =
  | { encoding: 'ros1msg' | 'ros2msg' | 'ros2idl'; text: string }
  | { encoding: 'protobuf'; protoTexts: string[] }
  | { encoding: 'jsonschema'; schema: object };

export interface ChannelSpec {
  topic: string;
  encoding: WireEncoding;
  /**
   * ros1: 'sensor_msgs/PointCloud2', 'foxglove_msgs/SceneUpdate'; cdr: 'sensor_msgs/msg/PointCloud2';
   * protobuf and json: 'foxglove.PointCloud' or a ROS type name.
   */
  schemaName: string;
  schema?: CustomSchema;
  metadata?: Record<string, string>;
}

/** Chunk compression: 'lz4' (pure JS, works everywhere), 'none', or a custom compressor (e.g. zstd in Node). */
export type ChunkCompression = 'none' | 'lz4' | ((data: Uint8Array) => { compression: string; compressedData: Uint8Array });

export interface McapBuilderOptions {
  profile?: string;
  library?: string;
  compression?: ChunkCompression;
  /** Bytes of records per chunk before it is closed (default 1 MiB). */
  chunkSize?: number;
  /** false: no chunks (messages written bare). */
  useChunks?: boolean;
  /** false: no summary, indexes or statistics (a file only a streamed reader can read). */
  index?: boolean;
  /** false: an indexed file without the Statistics record. */
  statistics?: boolean;
}

export interface WriterChannel {
  id: number;
  topic: string;
  serialize: Serializer;
}

class MemoryWritable implements IWritable {
  private parts: Uint8Array[] = [];
  private length = 0;
  position(): bigint { return BigInt(this.length); }
  async write(buffer: Uint8Array): Promise<void> {
    this.parts.push(buffer.slice());
    this.length += buffer.byteLength;
  }
  bytes(): Uint8Array {
    const out = new Uint8Array(this.length);
    let at = 0;
    for (const p of this.parts) { out.set(p, at); at += p.byteLength; }
    return out;
  }
}

interface PreparedSchema { name: string; encoding: string; data: Uint8Array; serialize: Serializer }

const encoder = new TextEncoder();

function rosText(spec: ChannelSpec, text: string, encoding: 'ros1msg' | 'ros2msg' | 'ros2idl'): PreparedSchema {
  let defs: MessageDefinition[];
  if (encoding === 'ros2idl') {
    defs = parseRos2idl(text) as MessageDefinition[];
    const want = spec.schemaName.replace(/::/g, '/');
    const i = defs.findIndex((d) => d.name === want);
    if (i > 0) defs = [defs[i], ...defs.slice(0, i), ...defs.slice(i + 1)];
  } else {
    defs = parse(text, { ros2: encoding === 'ros2msg' });
  }
  const serialize = spec.encoding === 'ros1' ? ros1Serializer(defs) : cdrSerializer(defs);
  return { name: spec.schemaName, encoding, data: encoder.encode(text), serialize };
}

function prepare(spec: ChannelSpec): PreparedSchema {
  const custom = spec.schema;
  switch (spec.encoding) {
    case 'ros1':
    case 'cdr': {
      if (custom && 'text' in custom) return rosText(spec, custom.text, custom.encoding);
      const s = rosSchema(spec.schemaName, spec.encoding === 'ros1' ? 1 : 2);
      const serialize = spec.encoding === 'ros1' ? ros1Serializer(s.definitions) : cdrSerializer(s.definitions);
      return { name: s.name, encoding: s.encoding, data: encoder.encode(s.text), serialize };
    }
    case 'protobuf': {
      const s = custom && 'protoTexts' in custom ? protobufSchemaFromText(spec.schemaName, custom.protoTexts) : protobufSchema(spec.schemaName);
      return { name: s.name, encoding: 'protobuf', data: s.data, serialize: protobufSerializer(s.data, s.name) };
    }
    case 'json': {
      const schema = custom && 'schema' in custom ? custom.schema : jsonSchema(spec.schemaName);
      return { name: spec.schemaName, encoding: 'jsonschema', data: encoder.encode(JSON.stringify(schema)), serialize: jsonSerializer() };
    }
  }
}

function compressor(c: ChunkCompression | undefined) {
  if (c === undefined || c === 'lz4') return (data: Uint8Array) => ({ compression: 'lz4', compressedData: lz4.compress(data) });
  if (c === 'none') return undefined;
  return c;
}

export class McapBuilder {
  private readonly schemaIds = new Map<string, number>();
  private constructor(private readonly writer: McapWriter, private readonly out: MemoryWritable) {}

  static async create(options: McapBuilderOptions = {}): Promise<McapBuilder> {
    const out = new MemoryWritable();
    const indexed = options.index ?? true;
    const writer = new McapWriter({
      writable: out,
      useChunks: options.useChunks ?? true,
      chunkSize: options.chunkSize ?? 1 << 20,
      compressChunk: compressor(options.compression),
      useStatistics: indexed && (options.statistics ?? true), useSummaryOffsets: indexed, useChunkIndex: indexed, useMessageIndex: indexed,
      useAttachmentIndex: indexed, useMetadataIndex: indexed, repeatSchemas: indexed, repeatChannels: indexed,
    });
    await writer.start({ profile: options.profile ?? '', library: options.library ?? 'worldframe' });
    return new McapBuilder(writer, out);
  }

  async addChannel(spec: ChannelSpec): Promise<WriterChannel> {
    const s = prepare(spec);
    const key = `${s.encoding}\0${s.name}\0${Array.from(s.data.subarray(0, 64)).join(',')}\0${s.data.byteLength}`;
    let schemaId = this.schemaIds.get(key);
    if (schemaId === undefined) {
      schemaId = await this.writer.registerSchema({ name: s.name, encoding: s.encoding, data: s.data });
      this.schemaIds.set(key, schemaId);
    }
    const id = await this.writer.registerChannel({
      topic: spec.topic, schemaId, messageEncoding: spec.encoding, metadata: new Map(Object.entries(spec.metadata ?? {})),
    });
    return { id, topic: spec.topic, serialize: s.serialize };
  }

  /** Serializes `message` for the channel and appends it. */
  async write(channel: WriterChannel, logTime: bigint, message: unknown, options: { publishTime?: bigint; sequence?: number } = {}): Promise<void> {
    await this.writeBytes(channel, logTime, channel.serialize(message), options);
  }

  async writeBytes(channel: WriterChannel, logTime: bigint, data: Uint8Array, options: { publishTime?: bigint; sequence?: number } = {}): Promise<void> {
    await this.writer.addMessage({
      channelId: channel.id, sequence: options.sequence ?? 0, logTime, publishTime: options.publishTime ?? logTime, data,
    });
  }

  /** A Metadata record (name + string map), indexed in the summary. */
  async addMetadata(name: string, metadata: Record<string, string>): Promise<void> {
    await this.writer.addMetadata({ name, metadata: new Map(Object.entries(metadata)) });
  }

  /** Closes the file (summary, footer) and returns its bytes. */
  async finish(): Promise<Uint8Array> {
    await this.writer.end();
    return this.out.bytes();
  }
}
