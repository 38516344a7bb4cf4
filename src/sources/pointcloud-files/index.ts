// Point-cloud files (PCD, PLY, LAS/LAZ) as canonical clouds, and their place on the globe.

export { openPointCloudFile, POINT_CLOUD_EXTENSIONS, type PointCloudInput } from './open-pointcloud-file.js';
export { placeOnGlobe, type CloudPlacement, type PlacedCloud } from './placement.js';
export type { CloudCrs, PointCloudFile, PointCloudFormat, Vec3Tuple } from './point-cloud-file.js';
export { epsgToProj4, type EpsgCrs } from './epsg.js';
