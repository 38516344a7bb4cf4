// Laser scans, images and camera calibration.

import { identityPose } from '../../../core/messages/index.js';
import type { CameraCalibration, CompressedDepth, CompressedImage, LaserScan, RawImage } from '../../../core/messages/index.js';
import { bool, bytes, float32s, frameOf, invalid, num, numbers, pose, stampOf, str, type Obj } from './values.js';

function fromRosLaserScan(m: Obj): LaserScan {
  const ranges = float32s(m.ranges);
  const start = num(m.angle_min), step = num(m.angle_increment);
  return {
    kind: 'laser-scan', stamp: stampOf(m), frameId: frameOf(m), pose: identityPose(),
    // Samples sit at angle_min + i * increment; angle_max is often only approximately the last.
    startAngle: start, endAngle: ranges.length > 1 ? start + step * (ranges.length - 1) : num(m.angle_max, start),
    ranges, intensities: float32s(m.intensities), rangeMin: num(m.range_min), rangeMax: num(m.range_max, Infinity),
  };
}

function fromFoxgloveLaserScan(m: Obj): LaserScan {
  return {
    kind: 'laser-scan', stamp: stampOf(m), frameId: frameOf(m), pose: pose(m.pose),
    startAngle: num(m.start_angle), endAngle: num(m.end_angle),
    ranges: float32s(m.ranges), intensities: float32s(m.intensities), rangeMin: 0, rangeMax: Infinity,
  };
}

function fromRawImage(m: Obj): RawImage {
  const data = bytes(m.data);
  const height = num(m.height), step = num(m.step);
  if (data.byteLength < step * height) invalid(`image data holds ${data.byteLength} bytes, fewer than step × height (${step * height})`);
  return {
    kind: 'raw-image', stamp: stampOf(m), frameId: frameOf(m), width: num(m.width), height, encoding: str(m.encoding),
    step, isBigEndian: bool(m.is_bigendian), data,
  };
}

const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47];

/**
 * Splits a compressed_depth_image_transport payload: format text '<encoding>; compressedDepth
 * [png|rvl]', then a 12-byte header (int32 method: 0 PNG of inverse depth, 1 RVL; two float32
 * quantisation parameters) before the PNG/RVL stream. Old writers omit the header.
 */
function splitDepth(formatText: string, data: Uint8Array): { depth: CompressedDepth; data: Uint8Array } {
  const encoding = formatText.split(';')[0].trim() || '16UC1';
  const hasHeader = data.byteLength >= 12 && !PNG_SIGNATURE.every((b, i) => data[i] === b);
  if (!hasHeader) return { depth: { encoding, compression: 'png' }, data };
  const view = new DataView(data.buffer, data.byteOffset, 12);
  const method = view.getInt32(0, true);
  const compression = method === 1 || /\brvl\b/i.test(formatText) ? 'rvl' : 'png';
  const depth: CompressedDepth = { encoding, compression };
  if (encoding === '32FC1' && compression === 'png') {
    depth.quantization = [view.getFloat32(4, true), view.getFloat32(8, true)];
  }
  return { depth, data: data.subarray(12) };
}

function containerOf(formatText: string): string {
  const f = formatText.toLowerCase();
  for (const [pattern, name] of [[/jpe?g/, 'jpeg'], [/png/, 'png'], [/webp/, 'webp'], [/avif/, 'avif'], [/rvl/, 'rvl']] as const) {
    if (pattern.test(f)) return name;
  }
  return formatText;
}

function fromCompressedImage(m: Obj): CompressedImage {
  const formatText = str(m.format);
  const base = { kind: 'compressed-image' as const, stamp: stampOf(m), frameId: frameOf(m), formatText };
  if (/compressedDepth/i.test(formatText)) {
    const { depth, data } = splitDepth(formatText, bytes(m.data));
    return { ...base, format: depth.compression, depth, data };
  }
  return { ...base, format: containerOf(formatText), data: bytes(m.data) };
}

/** ROS 1 spells the matrices D K R P, ROS 2 d k r p, Foxglove D K R P. */
function fromCameraInfo(m: Obj): CameraCalibration {
  return {
    kind: 'camera-calibration', stamp: stampOf(m), frameId: frameOf(m),
    width: num(m.width), height: num(m.height), distortionModel: str(m.distortion_model),
    D: numbers(m.D ?? m.d), K: numbers(m.K ?? m.k), R: numbers(m.R ?? m.r), P: numbers(m.P ?? m.p),
  };
}

export const sensorMappers = {
  'sensor_msgs/LaserScan': fromRosLaserScan,
  'foxglove.LaserScan': fromFoxgloveLaserScan,
  'sensor_msgs/Image': fromRawImage,
  'foxglove.RawImage': fromRawImage,
  'sensor_msgs/CompressedImage': fromCompressedImage,
  'foxglove.CompressedImage': fromCompressedImage,
  'sensor_msgs/CameraInfo': fromCameraInfo,
  'foxglove.CameraCalibration': fromCameraInfo,
};
