// ROS 2 messages (CDR) with ros2msg or ros2idl schemas.

import type { MessageDefinition } from '@foxglove/message-definition';
import { parseRos2idl } from '@foxglove/ros2idl-parser';
import { parse } from '@foxglove/rosmsg';
import { MessageReader } from '@foxglove/rosmsg2-serialization';
import type { DecoderFactory } from './types.js';

const text = new TextDecoder();

/** The reader decodes the first definition: in IDL put the channel's own type first. */
function rootFirst(defs: MessageDefinition[], schemaName: string): MessageDefinition[] {
  const want = schemaName.replace(/::/g, '/');
  const i = defs.findIndex((d) => d.name === want);
  return i <= 0 ? defs : [defs[i], ...defs.slice(0, i), ...defs.slice(i + 1)];
}

export const cdrDecoders: DecoderFactory = {
  messageEncoding: 'cdr',
  schemaEncodings: ['ros2msg', 'ros2idl'],
  create(schemaName, schemaEncoding, schemaData) {
    const source = text.decode(schemaData);
    const defs = schemaEncoding === 'ros2idl'
      ? rootFirst(parseRos2idl(source) as MessageDefinition[], schemaName)
      : parse(source, { ros2: true });
    const reader = new MessageReader(defs);
    return (data) => reader.readMessage(data);
  },
};
