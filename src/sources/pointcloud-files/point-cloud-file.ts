// What opening a point-cloud file gives: the canonical packed cloud the point layer draws, the
// format it came from, the coordinate reference system the file states and, for files in
// large projected coordinates, the f64 origin the f32 points are relative to.

import { identityPose } from '../../core/messages/geometry.js';
import type { PackedField, PointCloud } from '../../core/messages/point-cloud.js';

export type PointCloudFormat = 'pcd' | 'ply' | 'las' | 'laz';

export type Vec3Tuple = [number, number, number];

/** A coordinate reference system as proj4 takes it (a proj string or WKT), with a label. */
export interface CloudCrs {
  proj4: string;
  name: string;
  /** The EPSG code when the file gives one. */
  epsg?: number;
}

export interface PointCloudFile {
  /** The file's name (or URL's last segment), as errors and warnings name it. */
  name: string;
  cloud: PointCloud;
  format: PointCloudFormat;
  /** The CRS of the file's coordinates, when it states one (LAS GeoTIFF keys or WKT). */
  crs?: CloudCrs;
  /**
   * f64 offset of the cloud's coordinates: file coordinate = origin + cloud coordinate. Set
   * for files whose coordinates are too large for float32 (LAS: the centre of the points).
   */
  origin?: Vec3Tuple;
  /** Axis-aligned box of the finite points, in cloud coordinates (relative to origin). */
  bounds?: { min: Vec3Tuple; max: Vec3Tuple };
  /** What was read but not kept, assumed, or looks odd; never silent. */
  warnings: string[];
}

/** What a format reader returns; opening adds the name, format and the scan's findings. */
export type DecodedFile = Omit<PointCloudFile, 'name' | 'format'>;

/** True where typed arrays store little-endian words (every platform a browser runs on). */
export const HOST_LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

export interface CloudShape {
  fields: PackedField[];
  pointStride: number;
  width: number;
  height: number;
  data: Uint8Array;
  isBigEndian?: boolean;
  frameId?: string;
  pose?: PointCloud['pose'];
}

/** A canonical cloud from its layout; rows are unpadded, stamp 0 (files carry no clock). */
export function makeCloud(s: CloudShape): PointCloud {
  return {
    kind: 'point-cloud',
    stamp: 0n,
    frameId: s.frameId ?? '',
    pose: s.pose ?? identityPose(),
    fields: s.fields,
    pointStride: s.pointStride,
    rowStride: s.pointStride * s.width,
    width: s.width,
    height: s.height,
    isBigEndian: s.isBigEndian ?? false,
    isDense: false, // until the scan at open has looked at every point
    data: s.data,
  };
}

/** "1,234,567" for messages. */
export const count = (n: number): string => n.toLocaleString('en-US');
