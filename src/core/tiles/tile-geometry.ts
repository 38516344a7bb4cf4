// Canonical tile geometry: what a tileset source hands to the tiles layer. Positions are in
// ECEF axes relative to the tile's own centre (small f32 numbers); the centre is f64.

export type TexelSource = ImageBitmap | { width: number; height: number; data: Uint8Array | Uint8ClampedArray };

export interface TileTexture {
  /** Decoded baseColor image (sRGB). */
  image: TexelSource;
  /** glTF sampler wrap modes (GL enums) and whether it repeats. */
  wrapS: number;
  wrapT: number;
}

export interface TilePrimitive {
  topology: 'triangle-list' | 'point-list' | 'line-list';
  /** xyz per vertex, ECEF axes, relative to the tile centre. */
  positions: Float32Array;
  /** Unit normals, ECEF axes (absent: the layer shades with the geocentric up). */
  normals: Float32Array | null;
  /** uv per vertex for the baseColor texture. */
  uvs: Float32Array | null;
  /** Linear rgba per vertex (COLOR_0 or point colours). */
  colors: Float32Array | null;
  indices: Uint16Array | Uint32Array | null;
  /** Linear baseColorFactor. */
  baseColor: [number, number, number, number];
  texture: TileTexture | null;
  doubleSided: boolean;
}

export interface TileGeometry {
  /** ECEF centre of the tile (f64); positions are relative to it. */
  centre: [number, number, number];
  /** Radius around the centre that holds every vertex. */
  radius: number;
  primitives: TilePrimitive[];
}

/** Bytes a primitive takes on the GPU (vertex and index buffers, textures with mips). */
export function primitiveBytes(p: TilePrimitive): number {
  let b = p.positions.byteLength + (p.normals?.byteLength ?? 0) + (p.uvs?.byteLength ?? 0) + (p.colors?.byteLength ?? 0);
  b += p.indices?.byteLength ?? 0;
  if (p.texture) b += Math.ceil(p.texture.image.width * p.texture.image.height * 4 * (4 / 3));
  return b;
}

export function geometryBytes(g: TileGeometry): number {
  return g.primitives.reduce((s, p) => s + primitiveBytes(p), 0);
}
