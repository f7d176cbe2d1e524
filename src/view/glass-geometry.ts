// Glass and liquid meshes built from the model's radius profiles, so that what is drawn is
// what is simulated. Container frame: y along the axis, the outer base centre at the origin;
// the cavity (inner profile) starts at y = shape.wall. Local azimuth φ = atan2(z, x).

import { type BufferGeometry, LatheGeometry, Vector2 } from 'three';
import { type ContainerShape, lipHeight } from '../liquid/geometry/shape';

const SEGMENTS = 40;

/** The glass: outer wall up from the base, over the rim, inner wall down to the cavity floor. */
export function glassGeometry(shape: ContainerShape): BufferGeometry {
  const { heights, radii } = shape.profile;
  const w = shape.wall;
  const n = heights.length;
  const pts: Vector2[] = [new Vector2(0, 0)];
  for (let i = 0; i < n; i++) pts.push(new Vector2(radii[i] + w, heights[i] + (i === 0 ? 0 : w)));
  const top = heights[n - 1] + w;
  pts.push(new Vector2(radii[n - 1] + w * 0.5, top + w * 0.3));
  for (let i = n - 1; i >= 0; i--) pts.push(new Vector2(radii[i], heights[i] + w));
  pts.push(new Vector2(0, w));
  const geo = new LatheGeometry(dedupe(pts), SEGMENTS);
  notchSpout(geo, shape, top);
  return geo;
}

/** The cavity, a hair inside the glass: the liquid body, clipped by the free-surface plane. */
export function cavityGeometry(shape: ContainerShape): BufferGeometry {
  const { heights, radii } = shape.profile;
  const inset = Math.min(0.0004, shape.wall * 0.3);
  const pts: Vector2[] = [new Vector2(0, shape.wall + inset * 0.5)];
  for (let i = 0; i < heights.length; i++) {
    pts.push(new Vector2(Math.max(0, radii[i] - inset), heights[i] + shape.wall + (i === 0 ? inset * 0.5 : 0)));
  }
  return new LatheGeometry(dedupe(pts).reverse(), SEGMENTS);
}

function dedupe(pts: Vector2[]): Vector2[] {
  const out: Vector2[] = [];
  for (const p of pts) {
    const q = out[out.length - 1];
    if (!q || q.distanceTo(p) > 1e-7) out.push(p);
  }
  return out;
}

/** Lower the rim vertices into the spout notch, as lipHeight() says. */
function notchSpout(geo: BufferGeometry, shape: ContainerShape, top: number): void {
  if (!shape.spout) return;
  const pos = geo.getAttribute('position');
  const H = shape.profile.height;
  for (let i = 0; i < pos.count; i++) {
    const y = pos.getY(i);
    if (y < top - shape.wall * 1.01) continue;
    const phi = Math.atan2(pos.getZ(i), pos.getX(i));
    pos.setY(i, y - (H - lipHeight(shape, phi)));
  }
  pos.needsUpdate = true;
  geo.computeVertexNormals();
}

/** The profile resampled at `count` even heights over the cavity, for the shaders' inside test. */
export function sampledRadii(shape: ContainerShape, count: number): Float32Array {
  const out = new Float32Array(count);
  const H = shape.profile.height;
  for (let i = 0; i < count; i++) out[i] = shape.profile.radiusAt((i / (count - 1)) * H);
  return out;
}
