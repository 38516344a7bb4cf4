import type { Time } from './time.js';

/** Uncompressed pixels, rows `step` bytes apart, in a ROS encoding name (rgb8, mono16, 32FC1, ...). */
export interface RawImage {
  kind: 'raw-image';
  stamp: Time;
  frameId: string;
  width: number;
  height: number;
  encoding: string;
  step: number;
  isBigEndian: boolean;
  data: Uint8Array;
}

/**
 * Depth carried in a compressed image (ROS compressed_depth_image_transport). The 12-byte
 * configuration header that transport prepends is parsed here, and `CompressedImage.data`
 * starts after it, so `data` is always a plain PNG (or RVL) stream.
 */
export interface CompressedDepth {
  /** Pixel encoding once decompressed: '16UC1' (millimetres) or '32FC1' (metres). */
  encoding: string;
  compression: 'png' | 'rvl';
  /**
   * For 32FC1 PNG: depth = a / (value - b) with [a, b] from the header; undefined when the
   * stored values are the depths themselves (16UC1).
   */
  quantization?: [number, number];
}

export interface CompressedImage {
  kind: 'compressed-image';
  stamp: Time;
  frameId: string;
  /** Container of `data`: 'jpeg', 'png', 'webp', 'avif', 'rvl' or the sender's text if unknown. */
  format: string;
  /** The format string exactly as sent, for status text. */
  formatText: string;
  depth?: CompressedDepth;
  data: Uint8Array;
}

/** Pinhole calibration (sensor_msgs/CameraInfo, foxglove.CameraCalibration). */
export interface CameraCalibration {
  kind: 'camera-calibration';
  stamp: Time;
  frameId: string;
  width: number;
  height: number;
  distortionModel: string;
  /** Distortion coefficients, count depends on the model. */
  D: number[];
  /** 3x3 intrinsics, row-major. */
  K: number[];
  /** 3x3 rectification rotation, row-major. */
  R: number[];
  /** 3x4 projection, row-major. */
  P: number[];
}
