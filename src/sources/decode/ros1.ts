// ROS 1 messages with ros1msg schemas (the concatenated .msg text of a bag's connection).

import { parse } from '@foxglove/rosmsg';
import { MessageReader } from '@foxglove/rosmsg-serialization';
import type { DecoderFactory } from './types.js';

const text = new TextDecoder();

export const ros1Decoders: DecoderFactory = {
  messageEncoding: 'ros1',
  schemaEncodings: ['ros1msg'],
  create(_name, _encoding, schemaData) {
    const reader = new MessageReader(parse(text.decode(schemaData), { ros2: false }));
    return (data) => reader.readMessage(data);
  },
};
