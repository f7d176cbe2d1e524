// Points on a grabbable object, `dy` m up its own axis from its grab origin: in client pixels
// (the focus ring, the desktop fuzzer, the browser tests) and in scene metres (the XR fuzzer and
// tests; scene = model + LAB_OFFSET). Read from the grabbables' poses, which follow the model.

import type { Grabbables } from '../input/grabbables';
import { LAB_OFFSET } from '../lab/layout';
import { Vec3 } from '../liquid/math/vec3';
import type { LabView } from '../view/lab-view';

const _v = new Vec3();
const _w = new Vec3();

/** The client-pixel point `dy` m up object `id`'s axis, or null when there is no such object. */
export function clientPoint(grabbables: Grabbables, view: Pick<LabView, 'toClient'>, id: string, dy = 0): { x: number; y: number } | null {
  const g = grabbables.get(id);
  if (!g) return null;
  g.orientation.rotate(_w.set(0, dy, 0), _v).add(g.position);
  return view.toClient(_v.x, _v.y, _v.z);
}

/** The scene point (m) `dy` m up object `id`'s axis, or null when there is no such object. */
export function worldPoint(grabbables: Grabbables, id: string, dy = 0): { x: number; y: number; z: number } | null {
  const g = grabbables.get(id);
  if (!g) return null;
  g.orientation.rotate(_w.set(0, dy, 0), _v).add(g.position);
  return { x: _v.x + LAB_OFFSET.x, y: _v.y + LAB_OFFSET.y, z: _v.z + LAB_OFFSET.z };
}
