// The points the focus ring, the fuzzers and the browser tests aim at (src/app/object-points.ts):
// `dy` m up an object's own axis, in scene metres and through the view's projection, checked
// against the rotation written out by hand.
import { describe, expect, it } from 'vitest';
import { clientPoint, worldPoint } from '../../src/app/object-points';
import { Grabbables } from '../../src/input/grabbables';
import { LAB_OFFSET } from '../../src/lab/layout';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

function bench(): Grabbables {
  const g = new Grabbables({ setPose: () => true, poseOf: () => false });
  // tipped 90° about +z: its own up (0, 1, 0) points along −x
  g.add({ id: 'beaker', name: 'beaker', kind: 'container', position: new Vec3(0.1, 0.02, -0.05), orientation: new Quat().setAxisAngle(new Vec3(0, 0, 1), Math.PI / 2), grabHeight: 0.05 });
  g.add({ id: 'rod', name: 'rod', kind: 'rod', position: new Vec3(-0.2, 0, 0.3), orientation: new Quat(), grabHeight: 0.1 });
  return g;
}

describe('object points', () => {
  it('a point up a tipped glass lies along −x from its origin, in scene metres', () => {
    const p = worldPoint(bench(), 'beaker', 0.04)!;
    expect(p.x).toBeCloseTo(0.1 - 0.04 + LAB_OFFSET.x, 12);
    expect(p.y).toBeCloseTo(0.02 + LAB_OFFSET.y, 12);
    expect(p.z).toBeCloseTo(-0.05 + LAB_OFFSET.z, 12);
  });

  it('an upright object: straight up; dy 0 is the pose origin', () => {
    const g = bench();
    expect(worldPoint(g, 'rod', 0.1)).toEqual({ x: -0.2 + LAB_OFFSET.x, y: 0.1 + LAB_OFFSET.y, z: 0.3 + LAB_OFFSET.z });
    expect(worldPoint(g, 'rod')).toEqual({ x: -0.2 + LAB_OFFSET.x, y: LAB_OFFSET.y, z: 0.3 + LAB_OFFSET.z });
  });

  it('client pixels are the view’s projection of the model point; an unknown id is null', () => {
    const g = bench();
    const seen: number[][] = [];
    const view = {
      toClient: (x: number, y: number, z: number) => {
        seen.push([x, y, z]);
        return { x: 1000 * x, y: 1000 * y };
      },
    };
    const c = clientPoint(g, view, 'beaker', 0.04)!;
    expect(seen[0][0]).toBeCloseTo(0.06, 12);
    expect(seen[0][1]).toBeCloseTo(0.02, 12);
    expect(seen[0][2]).toBeCloseTo(-0.05, 12);
    expect(c.x).toBeCloseTo(60, 9);
    expect(clientPoint(g, view, 'nothing')).toBeNull();
    expect(worldPoint(g, 'nothing', 0.1)).toBeNull();
  });
});
