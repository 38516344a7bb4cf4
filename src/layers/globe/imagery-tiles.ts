// The tiles of one level of a geodetic (EPSG:4326) TMS pyramid, placed into one
// equirectangular texture. TMS counts rows from the south; textures count them from the top.

export interface ImageryTile {
  url: string;
  /** Pixel offset of the tile in the assembled texture. */
  x: number;
  y: number;
}

export interface ImageryLevel {
  width: number;
  height: number;
  tiles: ImageryTile[];
}

/** Level `z` of a geodetic TMS with 2 × 1 tiles at level 0 (Natural Earth II, Cesium's layout). */
export function geodeticTmsLevel(baseUrl: string, z: number, tileSize = 256, ext = 'jpg'): ImageryLevel {
  const cols = 2 ** (z + 1);
  const rows = 2 ** z;
  const tiles: ImageryTile[] = [];
  for (let y = 0; y < rows; y++) {
    for (let x = 0; x < cols; x++) {
      tiles.push({ url: `${baseUrl.replace(/\/$/, '')}/${z}/${x}/${y}.${ext}`, x: x * tileSize, y: (rows - 1 - y) * tileSize });
    }
  }
  return { width: cols * tileSize, height: rows * tileSize, tiles };
}
