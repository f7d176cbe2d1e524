// The volumetric pipette with the keyboard alone: on
// the real lab model, the pipette picked up with Enter and moved over the stock beaker with the
// arrows stands with its tip in the liquid; F fills it to the mark, moved over the flask V lets
// it deliver, and the flask gets the nominal 10 mL within class A. Only the model's inputs are
// used (Grabbables.setPose, setSuction).

import { describe, expect, it } from 'vitest';
import type { Opening } from '../../src/input/desktop-input';
import { Grabbables } from '../../src/input/grabbables';
import { KeyboardInput } from '../../src/input/keyboard-input';
import { parseExperimentValue } from '../../src/experiment/index';
import { experimentModel } from '../../src/lab/experiment-run';
import { frames, key } from './keyboard-helpers';

function bench() {
  const file = {
    containers: [
      { id: 'stock', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'NaCl', conc_M: 0.1, volume_mL: 80 } },
      { id: 'flask', preset: 'vol-flask-100', position_mm: [140, 0, 0] },
      { id: 'pip', preset: 'pipette-10', position_mm: [-120, 0, 60] },
    ],
    actions: [{ at_s: 0, wait: { for_s: 1 } }],
  };
  const model = experimentModel(parseExperimentValue(file, 'kb.json'));
  const g = new Grabbables(model);
  for (const c of model.world.containers) g.add({ id: c.id, name: c.id, kind: 'container', position: c.position.clone(), orientation: c.orientation.clone(), grabHeight: c.shape.profile.height * 0.6 });
  const openings = (): Opening[] =>
    model.world.containers
      .filter((c) => c.tilt() <= 0.3 && c.id !== 'pip')
      .map((c) => ({ id: c.id, x: c.position.x, z: c.position.z, floorY: c.position.y + c.shape.wall, rimY: c.position.y + c.shape.wall + c.shape.profile.height, innerRadius: c.shape.profile.radiusAt(c.shape.profile.height) }));
  const said: string[] = [];
  const kb = new KeyboardInput(g, openings, null, {
    drop: () => undefined,
    squeeze: () => undefined,
    say: (text) => said.push(text),
    t: (key) => key,
    nameOf: (id) => id,
    pipetteOf: (id) => {
      const p = model.pipettes.get(id);
      return p ? { mode: p.mode } : null;
    },
    setSuction: (id, mode) => void model.setSuction(id, mode),
  });
  return { model, g, kb, said };
}

describe('KeyboardInput: the volumetric pipette', () => {
  it('F fills it to the mark in the glass its tip is in, V delivers 10 mL into the flask, X closes the filler', () => {
    const b = bench();
    const { model, kb, said } = b;
    expect(kb.key('pip', key('Enter'))).toBe(true);
    // not over a glass: F says where to go and draws nothing
    expect(kb.key('pip', key('f'))).toBe(true);
    expect(said.at(-1)).toBe('a11y.pipetteNotInGlass');
    expect(model.pipettes.get('pip')?.mode).toBe('hold');
    for (let i = 0; i < 6 && kb.place().target?.id !== 'stock'; i++) kb.key('pip', key('ArrowRight'));
    expect(kb.place().target?.id).toBe('stock');
    frames(b.model, b.g, b.kb, 0.3);
    expect(kb.key('pip', key('f'))).toBe(true);
    expect(said.at(-1)).toBe('a11y.pipetteFill');
    frames(b.model, b.g, b.kb, 20);
    const filled = model.report().containers.pip.volume_mL;
    expect(filled).toBeGreaterThan(10);
    expect(filled).toBeLessThan(10.3); // to the mark: nominal plus the tip's residue
    // what the stock lost is in the pipette, but for the film its falling level left on its wall
    const stock = model.report().containers.stock;
    expect(80 - stock.volume_mL - stock.inner_film_mL).toBeCloseTo(filled, 9);
    for (let i = 0; i < 6 && kb.place().target?.id !== 'flask'; i++) kb.key('pip', key('ArrowRight'));
    expect(kb.place().target?.id).toBe('flask');
    frames(b.model, b.g, b.kb, 0.3);
    expect(model.report().containers.pip.volume_mL).toBeCloseTo(filled, 6); // the filler holds it on the way
    expect(kb.key('pip', key('v'))).toBe(true);
    expect(said.at(-1)).toBe('a11y.pipetteDeliver');
    frames(b.model, b.g, b.kb, 40);
    const r = model.report();
    expect(Math.abs(r.containers.flask.volume_mL - 10)).toBeLessThanOrEqual(0.02);
    expect(kb.key('pip', key('x'))).toBe(true);
    expect(model.pipettes.get('pip')?.mode).toBe('hold');
    expect(Math.abs(model.world.totals().drift)).toBeLessThan(1e-12);
  });
});
