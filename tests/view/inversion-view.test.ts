// The volumetric flask drawn inverting (src/view/inversion-view.ts): on the real lab
// model's inversion count (LabModel.invert), the drawn flask turns over about its mid-height and
// back: half way through (0.8 s) its axis points straight down and the mid-height point has not
// moved, at the end it is posed as the model has it; two inversions are drawn one after the
// other; a reset stops the turn. Against the closed form π(1 − cos 2πs)/2 and the model's pose.

import { Group, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { parseExperimentValue } from '../../src/experiment/index';
import { experimentModel } from '../../src/lab/experiment-run';
import { INVERT_VIEW_S, InversionView, inversionAngle } from '../../src/view/inversion-view';

function bench() {
  const file = {
    containers: [{ id: 'flask', preset: 'vol-flask-100', position_mm: [50, 0, 20], contents: { solution: 'NaCl', conc_M: 0.1, volume_mL: 100 } }],
    actions: [{ at_s: 0, wait: { for_s: 1 } }],
  };
  const model = experimentModel(parseExperimentValue(file, 'inv.json'));
  const c = model.world.container('flask');
  const group = new Group();
  const height = c.shape.profile.height;
  // the view's sync: the group posed as the model has it, every frame
  const pose = () => {
    group.position.set(c.position.x, c.position.y, c.position.z);
    group.quaternion.set(c.orientation.x, c.orientation.y, c.orientation.z, c.orientation.w);
  };
  const view = new InversionView(new Map([['flask', { group, height }]]), (id) => model.inversions.get(id) ?? 0);
  const frame = (dt: number) => {
    pose();
    view.sync(dt);
  };
  const up = () => new Vector3(0, 1, 0).applyQuaternion(group.quaternion);
  const mid = () => new Vector3(0, height / 2, 0).applyQuaternion(group.quaternion).add(group.position);
  return { model, group, frame, up, mid, c, height, view };
}

describe('the flask drawn inverting', () => {
  it('the angle: 0 at both ends, π half way', () => {
    expect(inversionAngle(0)).toBe(0);
    expect(inversionAngle(0.5)).toBeCloseTo(Math.PI, 12);
    expect(inversionAngle(1)).toBeCloseTo(0, 12);
    expect(inversionAngle(0.25)).toBeCloseTo(Math.PI / 2, 12);
  });

  it('turns over about its mid-height and back when the model inverts it', () => {
    const { model, frame, up, mid, c, height, view } = bench();
    frame(0.1);
    expect(up().y).toBeCloseTo(1, 9);
    const mid0 = mid();
    expect(model.invert('flask')).toBe(true);
    expect(model.inversions.get('flask')).toBe(1);
    frame(INVERT_VIEW_S / 4);
    expect(up().y).toBeCloseTo(Math.cos(inversionAngle(0.25)), 6);
    frame(INVERT_VIEW_S / 4);
    // half way: upside down, the mid-height point where it was
    expect(up().y).toBeCloseTo(-1, 6);
    expect(mid().distanceTo(mid0)).toBeLessThan(1e-9);
    expect(view.turning('flask')).toBe(true);
    frame(INVERT_VIEW_S / 2 + 1e-6);
    // done: as the model has it
    expect(view.turning('flask')).toBe(false);
    expect(up().y).toBeCloseTo(1, 12);
    expect(mid().distanceTo(new Vector3(c.position.x, c.position.y + height / 2, c.position.z))).toBeLessThan(1e-9);
  });

  it('two inversions are drawn one after the other; a reset stops it', () => {
    const { model, frame, up, view } = bench();
    frame(0.1);
    model.invert('flask');
    model.invert('flask');
    frame(INVERT_VIEW_S * 1.5);
    expect(up().y).toBeCloseTo(-1, 6); // half way through the second
    frame(INVERT_VIEW_S * 0.5 + 1e-6);
    expect(view.turning('flask')).toBe(false);
    model.invert('flask');
    frame(0.4);
    expect(view.turning('flask')).toBe(true);
    model.reset();
    frame(0.1);
    expect(view.turning('flask')).toBe(false);
    expect(up().y).toBeCloseTo(1, 12);
  });
});
