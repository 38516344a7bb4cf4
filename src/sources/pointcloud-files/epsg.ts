// proj4 definitions for the EPSG codes point clouds commonly state, so that a file naming only
// a code (GeoTIFF keys) can be placed without a network lookup. UTM zones come from a formula;
// the rest is a short table. ETRS89 and NAD83 are taken as WGS84 (towgs84 zero): they differ
// by about a metre today, far below what placing a cloud on a streamed globe resolves.

export interface EpsgCrs {
  proj4: string;
  name: string;
  /** Coordinates are lon/lat degrees rather than projected metres. */
  geographic: boolean;
}

const GRS80_AS_WGS84 = '+ellps=GRS80 +towgs84=0,0,0,0,0,0,0';

const TABLE: Record<number, EpsgCrs> = {
  4326: { proj4: '+proj=longlat +datum=WGS84 +no_defs', name: 'WGS 84', geographic: true },
  4258: { proj4: `+proj=longlat ${GRS80_AS_WGS84} +no_defs`, name: 'ETRS89', geographic: true },
  4269: { proj4: '+proj=longlat +datum=NAD83 +no_defs', name: 'NAD83', geographic: true },
  4979: { proj4: '+proj=longlat +datum=WGS84 +no_defs', name: 'WGS 84 (3D)', geographic: true },
  3857: {
    proj4: '+proj=merc +a=6378137 +b=6378137 +lat_ts=0 +lon_0=0 +x_0=0 +y_0=0 +k=1 +units=m +nadgrids=@null +wktext +no_defs',
    name: 'WGS 84 / Pseudo-Mercator', geographic: false,
  },
  3067: { proj4: `+proj=utm +zone=35 ${GRS80_AS_WGS84} +units=m +no_defs`, name: 'ETRS89 / TM35FIN(E,N)', geographic: false },
  3006: { proj4: `+proj=utm +zone=33 ${GRS80_AS_WGS84} +units=m +no_defs`, name: 'SWEREF99 TM', geographic: false },
  2193: {
    proj4: `+proj=tmerc +lat_0=0 +lon_0=173 +k=0.9996 +x_0=1600000 +y_0=10000000 ${GRS80_AS_WGS84} +units=m +no_defs`,
    name: 'NZGD2000 / New Zealand Transverse Mercator 2000', geographic: false,
  },
};

function utm(zone: number, south: boolean, datum: string, label: string): EpsgCrs {
  return {
    proj4: `+proj=utm +zone=${zone}${south ? ' +south' : ''} ${datum} +units=m +no_defs`,
    name: `${label} / UTM zone ${zone}${south ? 'S' : 'N'}`,
    geographic: false,
  };
}

/** The proj4 definition of an EPSG code, or undefined when this table does not know it. */
export function epsgToProj4(code: number): EpsgCrs | undefined {
  if (TABLE[code]) return TABLE[code];
  const zone = code % 100;
  const block = Math.floor(code / 100);
  if (zone >= 1 && zone <= 60) {
    if (block === 326) return utm(zone, false, '+datum=WGS84', 'WGS 84');
    if (block === 327) return utm(zone, true, '+datum=WGS84', 'WGS 84');
  }
  if (block === 258 && zone >= 28 && zone <= 38) return utm(zone, false, GRS80_AS_WGS84, 'ETRS89');
  if (block === 269 && zone >= 1 && zone <= 23) return utm(zone, false, '+datum=NAD83', 'NAD83');
  return undefined;
}
