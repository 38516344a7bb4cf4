// The table from (normalised) schema name to the function that makes its canonical object.

import type { CanonicalMessage } from '../../../core/messages/index.js';
import { normalizeSchemaName } from '../schema-name.js';
import { gridMappers } from './grids.js';
import { markerMappers } from './markers.js';
import { pointCloudMappers } from './packed.js';
import { poseMappers } from './poses.js';
import { robotMappers } from './robot.js';
import { sceneMappers } from './scene.js';
import { sensorMappers } from './sensors.js';
import { transformMappers } from './transforms.js';
import { obj, type Obj } from './values.js';

/** Decoded message (plain object) to canonical form; throws when the message contradicts itself. */
export type CanonicalMapper = (decoded: unknown) => CanonicalMessage;

type Mapper = (m: Obj, topic: string) => CanonicalMessage;

const MAPPERS = new Map<string, Mapper>(Object.entries({
  ...transformMappers, ...pointCloudMappers, ...sensorMappers, ...poseMappers,
  ...sceneMappers, ...markerMappers, ...gridMappers, ...robotMappers,
}));

/** std_msgs/String is only a robot description on such a topic. */
const ROBOT_DESCRIPTION_TOPIC = /(^|\/)robot_description$/;

export function canonicalMapperFor(schemaName: string, topic: string): CanonicalMapper | { reason: string } {
  const name = normalizeSchemaName(schemaName);
  if (name === 'std_msgs/String' && !ROBOT_DESCRIPTION_TOPIC.test(topic)) {
    return { reason: `${schemaName} is only read on a robot_description topic` };
  }
  const f = MAPPERS.get(name);
  if (!f) return { reason: schemaName ? `no canonical form for ${schemaName}` : 'the channel has no schema name' };
  return (decoded) => f(obj(decoded), topic);
}

/** Normalised names with a canonical form, for documentation and the topic list. */
export function canonicalSchemaNames(): string[] {
  return [...MAPPERS.keys()];
}
