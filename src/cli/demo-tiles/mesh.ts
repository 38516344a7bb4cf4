// Triangle lists per material, in local ENU metres (z up), f64 until the GLB writer makes them
// tile-relative f32. One primitive per material keeps a tile to a handful of draws.

export class MeshPart {
  readonly positions: number[] = [];
  readonly normals: number[] = [];
  readonly uvs: number[] = [];
  readonly indices: number[] = [];

  get vertexCount(): number { return this.positions.length / 3; }

  vertex(x: number, y: number, z: number, nx: number, ny: number, nz: number, u: number, v: number): number {
    this.positions.push(x, y, z);
    this.normals.push(nx, ny, nz);
    this.uvs.push(u, v);
    return this.vertexCount - 1;
  }

  triangle(a: number, b: number, c: number): void {
    this.indices.push(a, b, c);
  }
}

export class Mesh {
  private readonly parts = new Map<string, MeshPart>();

  part(material: string): MeshPart {
    let p = this.parts.get(material);
    if (!p) { p = new MeshPart(); this.parts.set(material, p); }
    return p;
  }

  /** Non-empty parts sorted by material key, so output order never depends on build order. */
  entries(): [string, MeshPart][] {
    return [...this.parts.entries()].filter(([, p]) => p.indices.length > 0).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0));
  }

  get triangleCount(): number {
    let n = 0;
    for (const p of this.parts.values()) n += p.indices.length / 3;
    return n;
  }

  /** Axis-aligned bounds of every vertex, or undefined for an empty mesh. */
  bounds(): { min: [number, number, number]; max: [number, number, number] } | undefined {
    const min: [number, number, number] = [Infinity, Infinity, Infinity];
    const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
    for (const [, p] of this.entries()) {
      const a = p.positions;
      for (let i = 0; i < a.length; i += 3) {
        for (let k = 0; k < 3; k++) {
          if (a[i + k] < min[k]) min[k] = a[i + k];
          if (a[i + k] > max[k]) max[k] = a[i + k];
        }
      }
    }
    return min[0] <= max[0] ? { min, max } : undefined;
  }
}
