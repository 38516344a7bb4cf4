// Small mesh builders (GPU-free): positions and per-vertex colours as flat f32 arrays.

export interface ColoredMesh {
  /** xyz per vertex, relative to the mesh's own origin. */
  positions: Float32Array;
  /** Linear rgb per vertex. */
  colors: Float32Array;
  /** Outward unit normal per vertex. */
  normals: Float32Array;
  indices: Uint16Array;
}

type V3 = readonly [number, number, number];

/** An axis-aligned box from min to max, one colour, flat-shaded (24 vertices). */
export function box(min: V3, max: V3, color: V3): ColoredMesh {
  const faces: Array<{ n: V3; corners: V3[] }> = [];
  const [x0, y0, z0] = min;
  const [x1, y1, z1] = max;
  faces.push({ n: [1, 0, 0], corners: [[x1, y0, z0], [x1, y1, z0], [x1, y1, z1], [x1, y0, z1]] });
  faces.push({ n: [-1, 0, 0], corners: [[x0, y1, z0], [x0, y0, z0], [x0, y0, z1], [x0, y1, z1]] });
  faces.push({ n: [0, 1, 0], corners: [[x1, y1, z0], [x0, y1, z0], [x0, y1, z1], [x1, y1, z1]] });
  faces.push({ n: [0, -1, 0], corners: [[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]] });
  faces.push({ n: [0, 0, 1], corners: [[x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]] });
  faces.push({ n: [0, 0, -1], corners: [[x0, y1, z0], [x1, y1, z0], [x1, y0, z0], [x0, y0, z0]] });
  const m = alloc(24, 36);
  faces.forEach((f, i) => {
    f.corners.forEach((c, j) => put(m, i * 4 + j, c, f.n, color));
    m.indices.set([i * 4, i * 4 + 1, i * 4 + 2, i * 4, i * 4 + 2, i * 4 + 3], i * 6);
  });
  return m;
}

/** A w × h rectangle in the local XY plane, centred on the origin, facing +Z. */
export function quad(w: number, h: number, color: V3): ColoredMesh {
  const m = alloc(4, 6);
  const n: V3 = [0, 0, 1];
  put(m, 0, [-w / 2, -h / 2, 0], n, color);
  put(m, 1, [w / 2, -h / 2, 0], n, color);
  put(m, 2, [w / 2, h / 2, 0], n, color);
  put(m, 3, [-w / 2, h / 2, 0], n, color);
  m.indices.set([0, 1, 2, 0, 2, 3]);
  return m;
}

/** An RGB axis triad: X red, Y green, Z blue bars of the given length and thickness. */
export function axisTriad(length: number, thickness: number): ColoredMesh {
  const t = thickness / 2;
  return merge([
    box([0, -t, -t], [length, t, t], [0.9, 0.08, 0.06]),
    box([-t, 0, -t], [t, length, t], [0.1, 0.75, 0.12]),
    box([-t, -t, 0], [t, t, length], [0.1, 0.25, 0.95]),
  ]);
}

export function merge(meshes: ColoredMesh[]): ColoredMesh {
  const nv = meshes.reduce((s, m) => s + m.positions.length / 3, 0);
  const ni = meshes.reduce((s, m) => s + m.indices.length, 0);
  if (nv > 65535) throw new Error(`merge: ${nv} vertices do not fit 16-bit indices`);
  const out = alloc(nv, ni);
  let v = 0;
  let i = 0;
  for (const m of meshes) {
    out.positions.set(m.positions, v * 3);
    out.colors.set(m.colors, v * 3);
    out.normals.set(m.normals, v * 3);
    for (let k = 0; k < m.indices.length; k++) out.indices[i + k] = m.indices[k] + v;
    v += m.positions.length / 3;
    i += m.indices.length;
  }
  return out;
}

function alloc(nv: number, ni: number): ColoredMesh {
  return {
    positions: new Float32Array(nv * 3),
    colors: new Float32Array(nv * 3),
    normals: new Float32Array(nv * 3),
    indices: new Uint16Array(ni),
  };
}

function put(m: ColoredMesh, i: number, p: V3, n: V3, c: V3): void {
  m.positions.set(p, i * 3);
  m.normals.set(n, i * 3);
  m.colors.set(c, i * 3);
}
