// Conservation: every element and the charge, after random pours and drips, equal
// what the experiment started with plus what its droppers gave (fast-check, small); and a
// chemistry run is deterministic (the same report twice).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { Solution, SYSTEM } from '../../src/chem/index';
import { runOf } from './helpers';

function file(tiltDeg: number, pourS: number, drops: number, reverse: boolean) {
  return {
    title: 'random pours and drips',
    until_s: 7,
    containers: [
      { id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { mix: [ { solution: 'AgNO3', conc_M: 0.1, volume_mL: 40 }, { solution: 'HCl', conc_M: 0.05, volume_mL: 20 } ] } },
      { id: 'B', preset: 'beaker-250', position_mm: [140, 0, 0], contents: { solution: 'NaCl', conc_M: 0.1, volume_mL: 50 } },
    ],
    droppers: [{ id: 'd', solution: 'CuSO4', conc_M: 0.5, drop_mL: 0.05 }],
    actions: [
      { at_s: 0.3, drip: { from: 'd', into: reverse ? 'A' : 'B', drops, interval_s: 0.05 } },
      { at_s: 1, pour: { from: reverse ? 'B' : 'A', into: reverse ? 'A' : 'B', tilt_deg: tiltDeg, for_s: pourS } },
    ],
  };
}

function totals(run: ReturnType<typeof runOf>): { elements: Record<string, number>; charge: number; initial: Record<string, number> } {
  const drift = run.chemistry.amountDrift();
  const d = new Solution(0, drift);
  const init = new Solution(0);
  for (const cc of run.chemistry.containers) init.add(new Solution(0, cc.amounts()));
  return { elements: d.elements_mol(), charge: d.charge_mol(), initial: init.elements_mol() };
}

describe('conservation of elements and charge', () => {
  it('after random pours and drips (fast-check)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 95, max: 130 }), fc.double({ min: 1, max: 3, noNaN: true }), fc.integer({ min: 1, max: 20 }), fc.boolean(), (tilt, pourS, drops, reverse) => {
        const run = runOf(file(tilt, pourS, drops, reverse));
        run.runUntil(run.untilS);
        const { elements, charge, initial } = totals(run);
        for (const e of SYSTEM.elements) expect(Math.abs(elements[e])).toBeLessThanOrEqual(1e-12 + 1e-10 * Math.abs(initial[e]));
        expect(Math.abs(charge)).toBeLessThan(1e-12);
        // the containers' Solutions are the tracers' moles
        run.chemistry.sync();
        for (const cc of run.chemistry.containers) {
          const a = cc.amounts();
          for (let j = 0; j < SYSTEM.nComp; j++) expect(cc.solution.amounts_mol[j]).toBe(a[j]);
        }
        return true;
      }),
      { numRuns: 4, seed: 5 },
    );
  }, 60_000);

  it('a chemistry run gives the same report twice', () => {
    const strip = (r: ReturnType<ReturnType<typeof runOf>['report']>) => {
      const d = { ...r.diagnostics, step_ms_median: 0, step_ms_p99: 0 };
      return JSON.stringify({ ...r, diagnostics: d });
    };
    const a = runOf(file(120, 2, 10, false));
    const b = runOf(file(120, 2, 10, false));
    a.runUntil(5);
    b.runUntil(5);
    const ra = strip(a.report());
    expect(ra).toBe(strip(b.report()));
    expect(ra).toContain('AgCl');
  }, 60_000);
});
