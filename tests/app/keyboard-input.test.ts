// Keyboard operation of the bench, headless: the keys a bench button passes to
// KeyboardInput drive the real lab model through its inputs only (Grabbables.setPose, drop).
// A pour of the 250 mL beaker into the 100 mL beaker with the arrows and E; stirring with S
// makes a vortex; D from a held dropper adds drops; Enter sets things down where they belong.

import { describe, expect, it } from 'vitest';
import { Grabbables } from '../../src/input/grabbables';
import type { Opening } from '../../src/input/desktop-input';
import { KeyboardInput } from '../../src/input/keyboard-input';
import { benchModel, freeBench, ROD_REST } from '../../src/lab/bench-layout';
import { DROPPERS, ROD } from '../../src/lab/layout';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { frames, key } from './keyboard-helpers';

function bench() {
  const model = benchModel(freeBench());
  const g = new Grabbables(model);
  for (const c of model.world.containers) g.add({ id: c.id, name: c.id, kind: 'container', position: c.position.clone(), orientation: c.orientation.clone(), grabHeight: c.shape.profile.height * 0.6 });
  g.add({ id: 'rod', name: 'rod', kind: 'rod', position: new Vec3(...ROD.position), orientation: ROD_REST.clone(), grabHeight: ROD.length * 0.5 });
  for (const d of DROPPERS) g.add({ id: d.id, name: d.id, kind: 'dropper', position: model.droppers.get(d.id)!.position.clone(), orientation: new Quat(), grabHeight: 0.06 });
  // the upright glasses' openings, as the app's Lab.openings() gives them
  const openings = (): Opening[] =>
    model.world.containers
      .filter((c) => c.tilt() <= 0.3)
      .map((c) => ({ id: c.id, x: c.position.x, z: c.position.z, floorY: c.position.y + c.shape.wall, rimY: c.position.y + c.shape.wall + c.shape.profile.height, innerRadius: c.shape.profile.radiusAt(c.shape.profile.height) }));
  const said: string[] = [];
  const kb = new KeyboardInput(g, openings, { x: 0.75, z: 0 }, {
    drop: (id) => void model.drop(id),
    squeeze: (id, on) => void model.setSqueezing(id, on),
    say: (text) => said.push(text),
    t: (key, v) => (v ? `${key} ${JSON.stringify(v)}` : key),
    nameOf: (id) => id,
  });
  return { model, g, kb, said };
}

function arrowTo(kb: KeyboardInput, target: string): void {
  for (let i = 0; i < 20 && kb.place().target?.id !== target; i++) kb.key(kb.held!.id, key('ArrowRight'));
  expect(kb.place().target?.id).toBe(target);
}

describe('KeyboardInput', () => {
  it('pours the 250 mL beaker into the 100 mL beaker with Enter, the arrows and E, and sets it back', () => {
    const { model, g, kb, said } = bench();
    const before = model.report();
    expect(kb.key('beaker-250', key('Enter'))).toBe(true);
    expect(kb.held?.id).toBe('beaker-250');
    arrowTo(kb, 'beaker-100');
    expect(said.at(-1)).toContain('a11y.over');
    frames(model, g, kb, 0.5);
    // tilt a step at a time until it pours, then hold until 20 mL have arrived (the small beaker holds 100)
    const start = before.containers['beaker-100'].volume_mL;
    for (let i = 0; i < 16 && model.report().containers['beaker-100'].volume_mL < start + 0.5; i++) {
      kb.key('beaker-250', key('e'));
      frames(model, g, kb, 0.4);
    }
    // and one step further, as a learner in a hurry would: the lip stays just outside the small beaker's rim
    kb.key('beaker-250', key('e'));
    for (let i = 0; i < 300 && model.report().containers['beaker-100'].volume_mL < start + 40; i++) frames(model, g, kb, 0.05);
    for (let i = 0; i < 16; i++) kb.key('beaker-250', key('q'));
    frames(model, g, kb, 2);
    kb.key('beaker-250', key('Enter'));
    frames(model, g, kb, 1.5);
    const after = model.report();
    const gained = after.containers['beaker-100'].volume_mL - before.containers['beaker-100'].volume_mL;
    const lost = before.containers['beaker-250'].volume_mL - after.containers['beaker-250'].volume_mL;
    console.log(`keyboard pour: −${lost.toFixed(1)} mL, +${gained.toFixed(1)} mL, spilled ${after.totals.spilled_mL.toFixed(2)} mL`);
    expect(gained).toBeGreaterThan(40);
    expect(after.totals.spilled_mL).toBeLessThan(0.05 * lost);
    expect(Math.abs(after.totals.drift_mL)).toBeLessThan(0.05);
    // back in its own place, upright, on the bench
    const home = g.get('beaker-250')!;
    expect(Math.hypot(home.position.x - home.restPosition.x, home.position.y - home.restPosition.y, home.position.z - home.restPosition.z)).toBeLessThan(1e-9);
    expect(after.containers['beaker-250'].tilt_deg).toBeLessThan(0.5);
    expect(kb.held).toBeNull();
  });

  it('stirs with the rod in the glass it is over (S), and stops on S again', () => {
    const { model, g, kb } = bench();
    kb.key('rod', key(' '));
    arrowTo(kb, 'beaker-250');
    frames(model, g, kb, 0.3);
    kb.key('rod', key('s'));
    expect(kb.stirring).toBe(true);
    frames(model, g, kb, 4);
    const v = model.report().containers['beaker-250'].vortex;
    expect(v.direction).not.toBeNull();
    expect(v.omega).toBeGreaterThan(0.5);
    kb.key('rod', key('s'));
    expect(kb.stirring).toBe(false);
    // set down it stands in the glass; the other glasses never felt it
    kb.key('rod', key('Enter'));
    expect(model.report().containers['beaker-100'].vortex.direction).toBeNull();
  });

  it('adds drops from a held dropper with D, and only from a dropper', () => {
    const { model, g, kb, said } = bench();
    const before = model.report().containers['beaker-100'];
    kb.key('dropper-naoh', key('Enter'));
    arrowTo(kb, 'beaker-100');
    frames(model, g, kb, 0.3);
    for (let i = 0; i < 6; i++) {
      kb.key('dropper-naoh', key('d'));
      frames(model, g, kb, 0.3);
    }
    frames(model, g, kb, 1);
    const after = model.report().containers['beaker-100'];
    expect(after.volume_mL - before.volume_mL).toBeCloseTo(0.3, 6);
    expect(after.pH!).toBeGreaterThan(before.pH!);
    kb.key('dropper-naoh', key('Enter')); // hangs over the beaker
    expect(g.get('dropper-naoh')!.hovering).toBe(true);
    kb.key('beaker-250', key('Enter'));
    kb.key('beaker-250', key('d'));
    expect(said.at(-1)).toBe('a11y.notDropper');
    expect(model.report().containers['beaker-250'].volume_mL).toBe(150);
  });

  it('ignores keys with Ctrl, Alt or Meta, and nothing happens before a pick-up', () => {
    const { kb } = bench();
    expect(kb.key('beaker-250', { ...key('Enter'), ctrlKey: true })).toBe(false);
    expect(kb.key('beaker-250', key('ArrowRight'))).toBe(false);
    expect(kb.key('beaker-250', key('e'))).toBe(false);
    expect(kb.held).toBeNull();
  });
});
