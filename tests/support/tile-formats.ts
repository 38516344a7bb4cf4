// Minimal 3D Tiles 1.0 binary containers (i3dm, cmpt, b3dm) around a GLB, for tests that feed
// real loaders.gl decoding. Layouts from the 3D Tiles 1.0 specification.

function pad8(b: Buffer, fill = 0x20, offset = 0): Buffer {
  return Buffer.concat([b, Buffer.alloc((8 - ((offset + b.length) % 8)) % 8, fill)]);
}

/** i3dm with `positions` (xyz per instance, tile frame) and the GLB embedded (gltfFormat 1). */
export function i3dm(glbBytes: Buffer, positions: number[][], rtcCenter?: number[]): Buffer {
  const ftJson: Record<string, unknown> = { INSTANCES_LENGTH: positions.length, POSITION: { byteOffset: 0 } };
  if (rtcCenter) ftJson.RTC_CENTER = rtcCenter;
  const json = pad8(Buffer.from(JSON.stringify(ftJson)));
  const bin = pad8(Buffer.from(new Float32Array(positions.flat()).buffer), 0);
  const header = Buffer.alloc(32);
  header.write('i3dm', 0, 'ascii');
  header.writeUInt32LE(1, 4);
  const glb = pad8(glbBytes, 0);
  header.writeUInt32LE(32 + json.length + bin.length + glb.length, 8);
  header.writeUInt32LE(json.length, 12);
  header.writeUInt32LE(bin.length, 16);
  header.writeUInt32LE(0, 20);
  header.writeUInt32LE(0, 24);
  header.writeUInt32LE(1, 28); // gltfFormat: embedded GLB
  return Buffer.concat([header, json, bin, glb]);
}

/** b3dm with an optional RTC_CENTER. */
export function b3dm(glbBytes: Buffer, rtcCenter?: number[]): Buffer {
  const ftJson: Record<string, unknown> = { BATCH_LENGTH: 0 };
  if (rtcCenter) ftJson.RTC_CENTER = rtcCenter;
  // The 28-byte header plus the feature table JSON end on an 8-byte boundary.
  const json = pad8(Buffer.from(JSON.stringify(ftJson)), 0x20, 28);
  const glb = pad8(glbBytes, 0);
  const header = Buffer.alloc(28);
  header.write('b3dm', 0, 'ascii');
  header.writeUInt32LE(1, 4);
  header.writeUInt32LE(28 + json.length + glb.length, 8);
  header.writeUInt32LE(json.length, 12);
  return Buffer.concat([header, json, glb]);
}

/** cmpt holding the given inner tiles. */
export function cmpt(inner: Buffer[]): Buffer {
  const body = Buffer.concat(inner.map((b) => pad8(b, 0)));
  const header = Buffer.alloc(16);
  header.write('cmpt', 0, 'ascii');
  header.writeUInt32LE(1, 4);
  header.writeUInt32LE(16 + body.length, 8);
  header.writeUInt32LE(inner.length, 12);
  return Buffer.concat([header, body]);
}
