// Solids and the funnel with the keyboard alone, on the real lab model: an
// iron nail picked up with Enter, carried over a beaker of copper sulfate with the arrows and let
// go with Enter falls into it (held over the glass's middle, not beside it like a glass being
// poured) and is coppered; a funnel picked out of a burette's top is set down on the bench with
// Shift+arrows, and carried back over the burette and let go it stands in its mouth again.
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
      { id: 'cu', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { solution: 'CuSO4', conc_M: 0.5, volume_mL: 150 } },
      { id: 'bur', preset: 'burette-50', position_mm: [200, 240, 0] },
      { id: 'fun', preset: 'funnel-55', position_mm: [200, 0, 0] },
    ],
    solids: [{ id: 'nail', kind: 'iron', size_mm: 40, position_mm: [-150, 2, 100] }],
    actions: [{ at_s: 0, wait: { for_s: 1 } }],
  };
  const model = experimentModel(parseExperimentValue(file, 'kb.json'));
  const g = new Grabbables(model);
  for (const c of model.world.containers) g.add({ id: c.id, name: c.id, kind: 'container', position: c.position.clone(), orientation: c.orientation.clone(), grabHeight: c.shape.profile.height * 0.6 });
  const nail = model.world.solids.body('nail')!;
  g.add({ id: 'nail', name: 'nail', kind: 'solid', position: nail.position.clone(), orientation: nail.orientation.clone(), grabHeight: 0 });
  const openings = (): Opening[] =>
    model.world.containers
      .filter((c) => c.tilt() <= 0.3)
      .map((c) => ({ id: c.id, x: c.position.x, z: c.position.z, floorY: c.position.y + c.shape.wall, rimY: c.position.y + c.shape.wall + c.shape.profile.height, innerRadius: c.shape.profile.radiusAt(c.shape.profile.height) }));
  const said: string[] = [];
  const kb = new KeyboardInput(g, openings, null, { drop: () => undefined, squeeze: () => undefined, say: (text) => said.push(text), t: (k, v) => (v ? `${k} ${JSON.stringify(v)}` : k), nameOf: (id) => id });
  return { model, g, kb, said };
}

describe('KeyboardInput: solids and the funnel', () => {
  it('an iron nail let go over a beaker falls into it and is coppered', () => {
    const b = bench();
    frames(b.model, b.g, b.kb, 0.5);
    expect(b.kb.key('nail', key('Enter'))).toBe(true);
    for (let i = 0; i < 6 && !b.kb.whereWords().includes('cu'); i++) b.kb.key('nail', key('ArrowRight'));
    expect(b.kb.whereWords()).toContain('cu');
    b.kb.key('nail', key('Enter'));
    frames(b.model, b.g, b.kb, 20);
    const s = b.model.report().solids.nail;
    expect(s.in).toBe('cu');
    expect(s.deposit_mg).toBeGreaterThan(1);
  });

  it('a funnel taken out of the burette and set down on the bench stands in its mouth again when let go over it', () => {
    const b = bench();
    frames(b.model, b.g, b.kb, 0.2);
    expect(b.model.report().containers.fun.stands_in).toBe('bur');
    b.kb.key('fun', key('Enter'));
    for (let i = 0; i < 12; i++) b.kb.key('fun', key('ArrowDown', true));
    b.kb.key('fun', key('Enter'));
    frames(b.model, b.g, b.kb, 0.5);
    let r = b.model.report();
    expect(r.containers.fun.stands_in).toBeNull();
    expect(r.containers.fun.position_mm[1]).toBeCloseTo(0, 6);
    // back: picked up, the arrows to the burette, Enter
    b.kb.key('fun', key('Enter'));
    for (let i = 0; i < 6 && !b.kb.whereWords().includes('bur'); i++) b.kb.key('fun', key('ArrowRight'));
    expect(b.kb.whereWords()).toContain('bur');
    b.kb.key('fun', key('Enter'));
    frames(b.model, b.g, b.kb, 0.5);
    r = b.model.report();
    expect(r.containers.fun.stands_in).toBe('bur');
    expect(b.said.some((t) => t.startsWith('a11y.setDownIn'))).toBe(true);
  });
});
