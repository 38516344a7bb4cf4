// Protobuf messages whose schema is a binary FileDescriptorSet (the MCAP convention, and how
// the Foxglove schemas are published). Field names are kept as written (snake_case), so
// decoded objects line up with the ROS and JSON forms of the same schema.

import protobuf from 'protobufjs';
// Side effect: adds Root.fromDescriptor / toDescriptor.
import 'protobufjs/ext/descriptor.js';
import type { DecoderFactory } from './types.js';

// int64 as bigint (time seconds, counters), enums as numbers, bytes as views of the message.
const TO_OBJECT: protobuf.IConversionOptions = { longs: BigInt as unknown as NumberConstructor, enums: Number, defaults: true, arrays: true };

export const protobufDecoders: DecoderFactory = {
  messageEncoding: 'protobuf',
  schemaEncodings: ['protobuf'],
  create(schemaName, _encoding, schemaData) {
    const root = protobuf.Root.fromDescriptor(schemaData, { keepCase: true });
    const type = root.lookupType(schemaName);
    return (data) => type.toObject(type.decode(data), TO_OBJECT);
  },
};
