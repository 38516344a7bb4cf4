import type { TileGeometry, TilePrimitive, TileTexture } from '../../core/tiles/tile-geometry';

// Walks a decoded tile (loaders.gl's post-processed glTF, or a point-cloud tile) into canonical
// geometry: every position goes through its full placement (tile model matrix, glTF y-up →
// z-up, node hierarchy) in f64, then is stored relative to the tile centre as f32.

type Mat = ArrayLike<number>;

interface Accessor {
  value: ArrayLike<number> & { BYTES_PER_ELEMENT?: number };
  count: number;
  components?: number;
  componentType?: number;
  normalized?: boolean;
  bufferView?: { byteStride?: number };
  bytesPerElement?: number;
}

interface GltfNode {
  matrix?: Mat;
  translation?: Mat;
  rotation?: Mat;
  scale?: Mat;
  mesh?: { primitives: GltfPrimitive[] };
  children?: GltfNode[];
}

interface GltfPrimitive {
  attributes: Record<string, Accessor | undefined>;
  indices?: Accessor;
  mode?: number;
  material?: {
    doubleSided?: boolean;
    pbrMetallicRoughness?: {
      baseColorFactor?: number[];
      baseColorTexture?: { texCoord?: number; texture?: { source?: { image?: unknown }; sampler?: { wrapS?: number; wrapT?: number } } };
    };
  };
}

export interface DecodedTileContent {
  type?: string;
  /** ECEF from the content's own frame (tile transform, RTC, up-axis), set by loaders.gl. */
  cartesianModelMatrix?: Mat;
  gltf?: { scene?: number | { nodes?: GltfNode[] }; scenes?: Array<{ nodes?: GltfNode[] }>; nodes?: GltfNode[] };
  /** Point-cloud (pnts) attributes. */
  attributes?: { positions?: Accessor | ArrayLike<number>; colors?: Accessor | ArrayLike<number>; normals?: Accessor | ArrayLike<number> };
  pointCount?: number;
}

export class UnsupportedTileContentError extends Error {}

/** Most instances one i3dm tile may expand to (each copies the model's vertices). */
export const MAX_INSTANCES = 10_000;

const ROT_Y_TO_Z = [1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1];
const ROT_Z_TO_Y = [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1];

function instancePlacements(content: DecodedTileContent, model: Mat): Mat[] {
  const instances = (content as { instances?: Array<{ modelMatrix?: Mat }> }).instances ?? [];
  if (instances.length > MAX_INSTANCES) throw new UnsupportedTileContentError(`i3dm with ${instances.length} instances (more than ${MAX_INSTANCES})`);
  const yUp = ((content as { gltfUpAxis?: string }).gltfUpAxis ?? 'Y') === 'Y';
  const base = yUp ? mul(model, ROT_Z_TO_Y) : model;
  return instances.map((inst) => {
    const m = mul(base, inst.modelMatrix ?? IDENTITY);
    return yUp ? mul(m, ROT_Y_TO_Z) : m;
  });
}

/** Composite tiles: each inner tile with its own RTC centre and up-axis, under the outer placement. */
function compositeGeometry(content: DecodedTileContent, outer: Mat, centre: [number, number, number]): TileGeometry {
  const inner = (content as { tiles?: Array<DecodedTileContent & { rtcCenter?: number[]; gltfUpAxis?: string }> }).tiles ?? [];
  const primitives: TilePrimitive[] = [];
  let radius = 0;
  for (const t of inner) {
    let m: Mat = outer;
    if (t.rtcCenter) m = mul(m, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, t.rtcCenter[0], t.rtcCenter[1], t.rtcCenter[2], 1]);
    if (t.gltf && (t.gltfUpAxis ?? 'Y') === 'Y') m = mul(m, ROT_Y_TO_Z);
    const g = geometryFromContent({ ...t, cartesianModelMatrix: m }, centre);
    primitives.push(...g.primitives);
    radius = Math.max(radius, g.radius);
  }
  if (!primitives.length) throw new UnsupportedTileContentError('the composite tile holds nothing to draw');
  return { centre, radius, primitives };
}

const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

function mul(a: Mat, b: Mat): number[] {
  const o = new Array<number>(16);
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      o[c * 4 + r] = a[r] * b[c * 4] + a[4 + r] * b[c * 4 + 1] + a[8 + r] * b[c * 4 + 2] + a[12 + r] * b[c * 4 + 3];
    }
  }
  return o;
}

function nodeMatrix(n: GltfNode): Mat {
  if (n.matrix && n.matrix.length === 16) return n.matrix;
  const t = n.translation ?? [0, 0, 0];
  const q = n.rotation ?? [0, 0, 0, 1];
  const s = n.scale ?? [1, 1, 1];
  const [x, y, z, w] = [q[0], q[1], q[2], q[3]];
  return [
    (1 - 2 * (y * y + z * z)) * s[0], 2 * (x * y + z * w) * s[0], 2 * (x * z - y * w) * s[0], 0,
    2 * (x * y - z * w) * s[1], (1 - 2 * (x * x + z * z)) * s[1], 2 * (y * z + x * w) * s[1], 0,
    2 * (x * z + y * w) * s[2], 2 * (y * z - x * w) * s[2], (1 - 2 * (x * x + y * y)) * s[2], 0,
    t[0], t[1], t[2], 1,
  ];
}

/** Upper 3×3 inverse-transpose (for normals), column-major 9 numbers. */
function normalMatrix(m: Mat): number[] {
  const a = m[0], b = m[1], c = m[2], d = m[4], e = m[5], f = m[6], g = m[8], h = m[9], i = m[10];
  const A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const det = a * A + b * B + c * C || 1;
  // cofactor matrix / det = inverse-transpose
  return [
    A / det, B / det, C / det,
    -(b * i - c * h) / det, (a * i - c * g) / det, -(a * h - b * g) / det,
    (b * f - c * e) / det, -(a * f - c * d) / det, (a * e - b * d) / det,
  ];
}

const NORMALIZE: Record<number, number> = { 5120: 127, 5121: 255, 5122: 32767, 5123: 65535 };

/** A tightly packed f64-readable copy-free view of an accessor (normalised ints scaled). */
function components(acc: Accessor | ArrayLike<number> | undefined, size: number): ((i: number, k: number) => number) | null {
  if (!acc) return null;
  const a = acc as Accessor;
  const value = (a.value ?? acc) as ArrayLike<number>;
  if (!value || value.length === undefined) return null;
  const count = a.count ?? Math.floor(value.length / size);
  const comps = a.components ?? size;
  // Interleaved accessors arrive as a view over the whole buffer view: step by the stride.
  const elem = a.bytesPerElement ? a.bytesPerElement / comps : ((value as { BYTES_PER_ELEMENT?: number }).BYTES_PER_ELEMENT ?? 4);
  let stride = a.bufferView?.byteStride ? a.bufferView.byteStride / elem : comps;
  // loaders.gl 4.x de-interleaves into a packed copy but keeps bufferView.byteStride: a value
  // too short for the stride yet exactly `count` elements long is packed.
  if (value.length < (count - 1) * stride + comps && value.length >= count * comps) stride = comps;
  const scale = a.normalized && a.componentType ? 1 / NORMALIZE[a.componentType] : 1;
  if (value.length < (count - 1) * stride + comps) return null;
  return (i, k) => (k < comps ? value[i * stride + k] * scale : k === 3 ? 1 : 0);
}

function primitiveIndices(p: GltfPrimitive, vertexCount: number): { topology: TilePrimitive['topology']; indices: Uint16Array | Uint32Array | null } {
  const mode = p.mode ?? 4;
  const src = p.indices?.value;
  const n = src ? (p.indices!.count ?? src.length) : vertexCount;
  const at = (i: number) => (src ? src[i] : i);
  const make = (len: number) => (vertexCount <= 65536 ? new Uint16Array(len) : new Uint32Array(len));
  const copy = () => {
    const out = make(n);
    for (let i = 0; i < n; i++) out[i] = at(i);
    return out;
  };
  switch (mode) {
    case 0:
      return { topology: 'point-list', indices: src ? copy() : null };
    case 1:
      return { topology: 'line-list', indices: src ? copy() : null };
    case 4:
      return { topology: 'triangle-list', indices: copy() };
    case 5:
    case 6: {
      // Strips and fans become lists, keeping the winding of every triangle.
      const tris = Math.max(n - 2, 0);
      const out = make(tris * 3);
      for (let t = 0; t < tris; t++) {
        if (mode === 5) {
          const even = t % 2 === 0;
          out.set(even ? [at(t), at(t + 1), at(t + 2)] : [at(t + 1), at(t), at(t + 2)], t * 3);
        } else {
          out.set([at(0), at(t + 1), at(t + 2)], t * 3);
        }
      }
      return { topology: 'triangle-list', indices: out };
    }
    default:
      throw new UnsupportedTileContentError(`glTF primitive mode ${mode} (line loops/strips) is not supported`);
  }
}

function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}

function isImage(x: unknown): x is TileTexture['image'] {
  const o = x as { width?: unknown; height?: unknown } | null;
  return !!o && typeof o.width === 'number' && typeof o.height === 'number';
}

interface Bounds {
  centre: [number, number, number];
  /** Largest squared distance of a vertex from the centre. */
  r2: number;
}

function pushPrimitive(out: TilePrimitive[], bounds: Bounds, m: Mat, p: GltfPrimitive): void {
  const pos = components(p.attributes.POSITION, 3);
  if (!pos) return;
  const count = p.attributes.POSITION!.count ?? Math.floor(p.attributes.POSITION!.value.length / 3);
  const nm = normalMatrix(m);
  const [cx, cy, cz] = bounds.centre;
  const positions = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) {
    const x = pos(i, 0), y = pos(i, 1), z = pos(i, 2);
    const X = m[0] * x + m[4] * y + m[8] * z + m[12];
    const Y = m[1] * x + m[5] * y + m[9] * z + m[13];
    const Z = m[2] * x + m[6] * y + m[10] * z + m[14];
    positions[i * 3] = X - cx;
    positions[i * 3 + 1] = Y - cy;
    positions[i * 3 + 2] = Z - cz;
    bounds.r2 = Math.max(bounds.r2, (X - cx) ** 2 + (Y - cy) ** 2 + (Z - cz) ** 2);
  }
  const nrm = components(p.attributes.NORMAL, 3);
  let normals: Float32Array | null = null;
  if (nrm) {
    normals = new Float32Array(count * 3);
    for (let i = 0; i < count; i++) {
      const x = nrm(i, 0), y = nrm(i, 1), z = nrm(i, 2);
      const X = nm[0] * x + nm[3] * y + nm[6] * z;
      const Y = nm[1] * x + nm[4] * y + nm[7] * z;
      const Z = nm[2] * x + nm[5] * y + nm[8] * z;
      const l = Math.hypot(X, Y, Z) || 1;
      normals.set([X / l, Y / l, Z / l], i * 3);
    }
  }
  const pbr = p.material?.pbrMetallicRoughness;
  const tex = pbr?.baseColorTexture;
  const image = tex?.texture?.source?.image;
  const uvAcc = components(p.attributes[`TEXCOORD_${tex?.texCoord ?? 0}`], 2);
  let uvs: Float32Array | null = null;
  if (uvAcc && isImage(image)) {
    uvs = new Float32Array(count * 2);
    for (let i = 0; i < count; i++) {
      uvs[i * 2] = uvAcc(i, 0);
      uvs[i * 2 + 1] = uvAcc(i, 1);
    }
  }
  const colAttr = p.attributes.COLOR_0;
  const colSize = colAttr?.components ?? 4;
  const col = components(colAttr, colSize);
  let colors: Float32Array | null = null;
  if (col) {
    colors = new Float32Array(count * 4);
    // glTF vertex colours are linear already.
    for (let i = 0; i < count; i++) colors.set([col(i, 0), col(i, 1), col(i, 2), colSize === 4 ? col(i, 3) : 1], i * 4);
  }
  const { topology, indices } = primitiveIndices(p, count);
  const f = pbr?.baseColorFactor ?? [1, 1, 1, 1];
  out.push({
    topology,
    positions,
    normals,
    uvs,
    colors,
    indices,
    baseColor: [f[0], f[1], f[2], f[3] ?? 1],
    texture: uvs && isImage(image) ? { image, wrapS: tex?.texture?.sampler?.wrapS ?? 10497, wrapT: tex?.texture?.sampler?.wrapT ?? 10497 } : null,
    doubleSided: !!p.material?.doubleSided,
  });
}

function walk(node: GltfNode, parent: Mat, out: TilePrimitive[], bounds: Bounds, depth = 0): void {
  if (depth > 64) throw new UnsupportedTileContentError('glTF node hierarchy deeper than 64 (a cycle?)');
  const m = mul(parent, nodeMatrix(node));
  for (const p of node.mesh?.primitives ?? []) pushPrimitive(out, bounds, m, p);
  for (const c of node.children ?? []) walk(c, m, out, bounds, depth + 1);
}

function finish(bounds: Bounds, primitives: TilePrimitive[]): TileGeometry {
  return { centre: bounds.centre, radius: Math.sqrt(bounds.r2), primitives };
}

/** Canonical geometry of a decoded tile, relative to `centre` (the tile's bounding-volume centre). */
export function geometryFromContent(content: DecodedTileContent, centre: [number, number, number]): TileGeometry {
  const model = content.cartesianModelMatrix ?? IDENTITY;
  if (content.type === 'cmpt') return compositeGeometry(content, model, centre);
  const bounds: Bounds = { centre, r2: 0 };
  const primitives: TilePrimitive[] = [];
  if (content.gltf) {
    const g = content.gltf;
    const scene = typeof g.scene === 'object' ? g.scene : g.scenes?.[typeof g.scene === 'number' ? g.scene : 0];
    const roots = scene?.nodes ?? g.nodes ?? [];
    // Instanced models (i3dm): each instance sits between the tile's RTC translation and the
    // model's y-up → z-up turn, which loaders.gl folded into one matrix: unfold, place, refold.
    const placements = content.type === 'i3dm' ? instancePlacements(content, model) : [model];
    for (const m of placements) for (const n of roots) walk(n, m, primitives, bounds);
    // loaders.gl parses some garbage as an empty glTF: nothing to draw is a broken tile.
    if (primitives.length === 0) throw new UnsupportedTileContentError('the glTF has no mesh to draw (empty or corrupt content)');
    return finish(bounds, primitives);
  }
  if (content.attributes?.positions) {
    const count = content.pointCount ?? Math.floor(((content.attributes.positions as Accessor).value ?? (content.attributes.positions as ArrayLike<number>)).length / 3);
    const colors = content.attributes.colors;
    const colorSize = colors && (colors as Accessor).components ? (colors as Accessor).components! : colors && ((colors as Accessor).value ?? (colors as ArrayLike<number>)).length === count * 4 ? 4 : 3;
    const prim: GltfPrimitive = {
      mode: 0,
      attributes: {
        POSITION: { value: ((content.attributes.positions as Accessor).value ?? content.attributes.positions) as ArrayLike<number>, count, components: 3 },
        ...(colors
          ? { COLOR_0: { value: ((colors as Accessor).value ?? colors) as ArrayLike<number>, count, components: colorSize, normalized: true, componentType: 5121 } }
          : {}),
      },
    };
    pushPrimitive(primitives, bounds, model, prim);
    // Point colours in pnts are sRGB bytes: bring them to linear for the HDR pipeline.
    const c = primitives[0]?.colors;
    if (c) for (let i = 0; i < c.length; i++) if (i % 4 !== 3) c[i] = srgbToLinear(c[i]);
    return finish(bounds, primitives);
  }
  throw new UnsupportedTileContentError(`tile content of type '${content.type ?? 'unknown'}' has no glTF or points to draw`);
}
