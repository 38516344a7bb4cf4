// What an opened recording exposes, whichever reader (indexed or streamed) serves it.

export interface McapSchema {
  id: number;
  /** e.g. 'sensor_msgs/msg/PointCloud2', 'foxglove.SceneUpdate'. */
  name: string;
  /** 'ros1msg', 'ros2msg', 'ros2idl', 'protobuf', 'jsonschema', ... */
  encoding: string;
  data: Uint8Array;
}

export interface McapChannel {
  id: number;
  topic: string;
  /** 'ros1', 'cdr', 'protobuf', 'json', ... */
  messageEncoding: string;
  metadata: ReadonlyMap<string, string>;
  /** Undefined for schemaless channels (schema id 0). */
  schema: McapSchema | undefined;
  schemaName: string;
  schemaEncoding: string;
  /** From the Statistics record, the chunk indexes, or the streamed scan; undefined if unknown. */
  messageCount: number | undefined;
}

export interface McapMessage {
  topic: string;
  channel: McapChannel;
  sequence: number;
  logTime: bigint;
  publishTime: bigint;
  /** The serialized message (its own buffer; decoders may keep views of it). */
  data: Uint8Array;
}

export interface ReadMessagesOptions {
  /** Only these topics (all when omitted). */
  topics?: readonly string[];
  /** Inclusive bounds on log time, nanoseconds. */
  startNs?: bigint;
  endNs?: bigint;
}

export interface McapProblem {
  severity: 'warning' | 'error';
  message: string;
  offset?: number;
}

export interface TopicSummary {
  topic: string;
  schemaName: string;
  schemaEncoding: string;
  messageEncoding: string;
  messageCount: number | undefined;
  channelIds: number[];
}

export interface McapRecording {
  /** File name or URL. */
  readonly description: string;
  /** 'indexed': random access through the summary; 'streamed': read front to back. */
  readonly mode: 'indexed' | 'streamed';
  readonly header: { profile: string; library: string };
  readonly sizeBytes: number;
  readonly channels: readonly McapChannel[];
  readonly topics: readonly TopicSummary[];
  /** Log-time range of the messages; undefined when there are none. */
  readonly timeRange: { startNs: bigint; endNs: bigint } | undefined;
  readonly messageCount: number | undefined;
  /** Metadata records by name (e.g. a map origin a recorder wrote); read once at open. */
  readonly metadata: ReadonlyMap<string, ReadonlyMap<string, string>>;
  /**
   * Things the user should see: a summary that could not be used, a truncated file. An
   * 'error' here is raised again by readMessages when it reaches that point.
   */
  readonly problems: readonly McapProblem[];
  /**
   * Messages in log-time order (indexed) or file order (streamed). Throws McapFormatError
   * when it reaches a corrupt or truncated part, after yielding everything before it.
   */
  readMessages(options?: ReadMessagesOptions): AsyncGenerator<McapMessage, void, void>;
}
