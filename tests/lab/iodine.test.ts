// Iodine in the lab: examples/iodine-starch-thiosulfate.json run through the
// world — FeCl₃ dropped into KI makes iodine (amber I₃⁻), starch shows it blue-black, thiosulfate
// takes it back at once. Compared with the textbook's observations and with the stoichiometry,
// which holds whatever the rate constants: every I₂ made took 2 Fe³⁺, every S₄O₆²⁻ took one I₂, so
// n(Fe²⁺) = 2 n(I₂ left) + 2 n(S₄O₆²⁻) to 1e-9; iodine, sulfur, iron and the charge conserved.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Solution } from '../../src/chem/index';
import { bulkRgb, runOf } from './helpers';

const file = JSON.parse(readFileSync(new URL('../../examples/iodine-starch-thiosulfate.json', import.meta.url), 'utf8'));

describe('iron(III) + iodide, starch, thiosulfate through the lab', () => {
  it('amber, then blue-black with starch, then colourless with thiosulfate; the electrons balance', () => {
    const run = runOf(file);
    const cc = run.chemistry.container('B');
    const at = (t: number) => {
      run.runUntil(t);
      cc.sync();
      const a = new Solution(0, cc.amounts());
      const [r, g, b] = bulkRgb(run, 'B');
      // the stoichiometry: all the Fe(II) came from iodide, all the tetrathionate from iodine
      const fe2 = a.amountOf('Fe+2');
      expect(Math.abs(fe2 - 2 * a.amountOf('I2') - 2 * a.amountOf('S4O6-2'))).toBeLessThan(1e-9 * (fe2 + 1e-12));
      return { a, r, g, b, spec: cc.speciation };
    };
    // 12 s: 10 drops of 0.1 M FeCl3 (5e-5 mol) into 20 mL 0.1 M KI — amber triiodide
    const amber = at(12);
    expect(amber.spec.concentration('I3-')).toBeGreaterThan(5e-4);
    expect(amber.r).toBeGreaterThan(amber.g);
    expect(amber.g).toBeGreaterThan(2 * amber.b); // yellow-brown: blue absorbed most
    expect(amber.a.amountOf('Fe+2') / 5e-5).toBeGreaterThan(0.8); // most of the iron(III) reduced (K 10^5)
    // 20 s: starch — the blue-black complex, far darker than the amber
    const blue = at(20);
    expect(blue.spec.concentration('starch-I3')).toBeGreaterThan(1e-5);
    expect(blue.r + blue.g + blue.b).toBeLessThan(0.2 * (amber.r + amber.g + amber.b));
    // 24 s: 14 drops of 0.1 M thiosulfate (7e-5 mol, more than twice the iodine): colourless at once
    const clear = at(24);
    expect(clear.a.amountOf('I2')).toBeLessThan(1e-9);
    expect(Math.min(clear.r, clear.g, clear.b)).toBeGreaterThan(0.9 * Math.max(clear.r, clear.g, clear.b));
    expect(clear.a.amountOf('S4O6-2')).toBeGreaterThan(2e-5);
    // conservation over the whole run (drift of the world's accounts)
    run.runUntil(run.untilS);
    const drift = new Solution(0, run.chemistry.amountDrift());
    const el = drift.elements_mol();
    for (const e of ['I', 'S', 'Fe', 'K', 'Na', 'Cl']) expect(Math.abs(el[e] ?? 0), e).toBeLessThan(1e-12);
    expect(Math.abs(drift.charge_mol())).toBeLessThan(1e-12);
  }, 300_000);
});
