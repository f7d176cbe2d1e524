// A glass's liquid shows its interior plane where the model has it (src/view/container-mesh.ts):
// as soon as the glass is drawn, the plane texture is mapped by the model's own plane (its
// radius, row height and rows), not only after the glass first changes; a glass whose colour
// changed (a drop landed in it) is read again in parts of the frame's budget of cells, and one
// not changed since its last read is not.
import type { Mesh, ShaderMaterial, Vector4 } from 'three';
import { describe, expect, it } from 'vitest';
import { parseExperimentValue } from '../../src/experiment/index';
import { experimentModel } from '../../src/lab/experiment-run';
import { ContainerMesh } from '../../src/view/container-mesh';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

function planeMap(m: ContainerMesh): Vector4 {
  let found: Vector4 | null = null;
  m.group.traverse((o) => {
    const u = ((o as Mesh).material as ShaderMaterial | undefined)?.uniforms?.uPlaneMap;
    if (u) found = u.value as Vector4;
  });
  if (!found) throw new Error('no liquid body');
  return found;
}

describe('the liquid body of a drawn glass', () => {
  it('maps the plane texture by the model plane from the first frame', () => {
    const file = {
      containers: [{ id: 'B', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { solution: 'CuSO4', conc_M: 0.1, volume_mL: 150 } }],
      droppers: [{ id: 'base', solution: 'NaOH', conc_M: 1 }],
    };
    const model = experimentModel(parseExperimentValue(file, 'mesh.json'));
    const c = model.world.container('B');
    const m = new ContainerMesh(c);
    m.refreshColours(); // as LabView.addContainer does
    const pl = c.mixing.plane;
    const u = planeMap(m);
    expect([u.x, u.y, u.z, u.w]).toEqual([pl.radius, pl.rowHeight, pl.maxRows, pl.rows]);
    expect(pl.rows).toBeGreaterThan(1);
    expect(pl.radius).toBeLessThan(0.05);
    // nothing changed: no read
    expect(m.readColours(1000, 400)).toBe(0);
    // a drop of sodium hydroxide lands (blue copper hydroxide where it falls): read again, in 400-cell parts
    const before = c.volume;
    model.setPose('base', new Vec3(0, 0.13, 0), new Quat());
    expect(model.drop('base')).toBe(true);
    for (let i = 0; i < 40 && c.volume === before; i++) model.advance(0.05);
    expect(c.volume).toBeGreaterThan(before);
    model.advance(0.05);
    let t = 1100;
    let parts = 0;
    while (m.readColours(t, 400) > 0) {
      parts++;
      t += 11;
      if (!m.readingColours) break;
    }
    expect(parts).toBeGreaterThan(1);
    expect(m.readingColours).toBe(false);
    // a glass not changed since its last read is not read again
    expect(m.readColours(t + 100, 400)).toBe(0);
  });
});
