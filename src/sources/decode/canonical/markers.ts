// visualization_msgs/Marker(Array) to scene entities. One marker becomes one entity with id
// '<ns>:<id>'; DELETE and DELETEALL become deletions. List types (CUBE_LIST, SPHERE_LIST,
// POINTS) become one primitive per point, placed by the marker pose; arrows follow RViz's
// proportions (head = 23 % of the length, head twice as wide as the shaft).

import { emptyEntity } from '../../../core/messages/index.js';
import type { Color, Pose, Quaternion, SceneEntity, SceneUpdate, Vector3 } from '../../../core/messages/index.js';
import { bool, color, frameOf, invalid, list, num, obj, pose, stampOf, str, time, vec3, type Obj } from './values.js';

const enum MarkerType {
  Arrow = 0, Cube, Sphere, Cylinder, LineStrip, LineList, CubeList, SphereList, Points, Text, Mesh, TriangleList,
}
const ADD = 0, DELETE = 2, DELETE_ALL = 3;

function rotate(q: Quaternion, v: Vector3): Vector3 {
  // v + 2w(u × v) + 2u × (u × v), u = (x, y, z)
  const tx = 2 * (q.y * v.z - q.z * v.y), ty = 2 * (q.z * v.x - q.x * v.z), tz = 2 * (q.x * v.y - q.y * v.x);
  return {
    x: v.x + q.w * tx + (q.y * tz - q.z * ty),
    y: v.y + q.w * ty + (q.z * tx - q.x * tz),
    z: v.z + q.w * tz + (q.x * ty - q.y * tx),
  };
}

function multiply(a: Quaternion, b: Quaternion): Quaternion {
  return {
    x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
    w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
  };
}

/** The marker pose moved to a point given in the marker's own frame. */
function at(p: Pose, local: Vector3, orientation = p.orientation): Pose {
  const r = rotate(p.orientation, local);
  return { position: { x: p.position.x + r.x, y: p.position.y + r.y, z: p.position.z + r.z }, orientation };
}

/** Shortest rotation taking +X onto the unit vector d. */
function fromXTo(d: Vector3): Quaternion {
  if (d.x < -1 + 1e-12) return { x: 0, y: 0, z: 1, w: 0 };
  const w = 1 + d.x, n = Math.hypot(w, d.z, d.y);
  return { x: 0, y: (0 - d.z) / n, z: d.y / n, w: w / n }; // 0 - z: no -0
}

export function markerEntityId(ns: string, id: number): string {
  return `${ns}:${id}`;
}

function addPrimitives(e: SceneEntity, m: Obj): void {
  const p = pose(m.pose), scale = vec3(m.scale), c = color(m.color);
  const points = list(m.points).map(vec3);
  const colors = list(m.colors).map(color);
  const colorAt = (i: number): Color => (colors.length === points.length ? colors[i] : c);
  const vertexColors = colors.length === points.length ? colors : [];
  const type = num(m.type);
  switch (type) {
    case MarkerType.Arrow:
      if (points.length >= 2) {
        // Tail to head between two points: scale.x shaft diameter, y head diameter, z head length.
        const d = { x: points[1].x - points[0].x, y: points[1].y - points[0].y, z: points[1].z - points[0].z };
        const len = Math.hypot(d.x, d.y, d.z) || 1;
        const head = scale.z > 0 ? Math.min(scale.z, len) : 0.23 * len;
        const dir = fromXTo({ x: d.x / len, y: d.y / len, z: d.z / len });
        e.arrows.push({
          pose: at(p, points[0], multiply(p.orientation, dir)), shaftLength: len - head, shaftDiameter: scale.x,
          headLength: head, headDiameter: scale.y, color: c,
        });
      } else {
        e.arrows.push({ pose: p, shaftLength: 0.77 * scale.x, shaftDiameter: scale.y, headLength: 0.23 * scale.x, headDiameter: 2 * scale.y, color: c });
      }
      break;
    case MarkerType.Cube: e.cubes.push({ pose: p, size: scale, color: c }); break;
    case MarkerType.Sphere: e.spheres.push({ pose: p, size: scale, color: c }); break;
    case MarkerType.Cylinder: e.cylinders.push({ pose: p, size: scale, bottomScale: 1, topScale: 1, color: c }); break;
    case MarkerType.LineStrip:
    case MarkerType.LineList:
      e.lines.push({
        type: type === MarkerType.LineStrip ? 'strip' : 'list', pose: p, thickness: scale.x, scaleInvariant: false,
        points, color: c, colors: vertexColors, indices: [],
      });
      break;
    case MarkerType.CubeList:
      points.forEach((pt, i) => e.cubes.push({ pose: at(p, pt), size: scale, color: colorAt(i) }));
      break;
    case MarkerType.SphereList:
      points.forEach((pt, i) => e.spheres.push({ pose: at(p, pt), size: scale, color: colorAt(i) }));
      break;
    case MarkerType.Points:
      // RViz draws squares scale.x wide, scale.y high; small spheres are the closest primitive.
      points.forEach((pt, i) => e.spheres.push({ pose: at(p, pt), size: { x: scale.x, y: scale.y, z: scale.x }, color: colorAt(i) }));
      break;
    case MarkerType.Text:
      e.texts.push({ pose: p, billboard: true, fontSize: scale.z, scaleInvariant: false, color: c, text: str(m.text) });
      break;
    case MarkerType.Mesh:
      e.models.push({
        pose: p, scale, color: c, overrideColor: !bool(m.mesh_use_embedded_materials),
        url: str(m.mesh_resource), mediaType: '', data: new Uint8Array(0),
      });
      break;
    case MarkerType.TriangleList:
      e.triangles.push({ pose: p, points, color: c, colors: vertexColors, indices: [] });
      break;
    default:
      invalid(`unknown marker type ${type}`);
  }
}

/** Folds markers in order into one update (a later DELETE also cancels an earlier ADD of it). */
function fromMarkers(markers: Obj[]): SceneUpdate {
  const update: SceneUpdate = { kind: 'scene-update', deletions: [], entities: [] };
  for (const m of markers) {
    const action = num(m.action);
    const id = markerEntityId(str(m.ns), num(m.id));
    const stamp = stampOf(m);
    if (action === ADD) {
      const e = emptyEntity(stamp, frameOf(m), id);
      e.lifetime = time(m.lifetime);
      e.frameLocked = bool(m.frame_locked);
      addPrimitives(e, m);
      update.entities = update.entities.filter((x) => x.id !== id);
      update.entities.push(e);
    } else if (action === DELETE) {
      update.entities = update.entities.filter((x) => x.id !== id);
      update.deletions.push({ stamp, type: 'matching-id', id });
    } else if (action === DELETE_ALL) {
      update.entities = [];
      update.deletions.push({ stamp, type: 'all', id: '' });
    } else {
      invalid(`unknown marker action ${action}`);
    }
  }
  return update;
}

export const markerMappers = {
  'visualization_msgs/Marker': (m: Obj) => fromMarkers([m]),
  'visualization_msgs/MarkerArray': (m: Obj) => fromMarkers(list(m.markers).map(obj)),
};
