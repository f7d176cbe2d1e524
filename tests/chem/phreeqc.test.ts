// pH and precipitation onset against PHREEQC (goldens from scripts/golden/phreeqc_golden.py).
import { describe, expect, it } from 'vitest';
import { makeStock, Solution, speciate } from '../../src/chem';
import golden from '../fixtures/chem/phreeqc-ph.json';

const TOL_PH = 0.05;

type Part = { solution: string; conc_M: number; volume_mL: number };
function mixture(parts: readonly Part[]): Solution {
  const s = parts.length ? Solution.empty() : Solution.water(0.05);
  for (const p of parts) s.add(makeStock(p.solution, p));
  return s;
}

/** phreeqc.dat has no NaCO3- ion pair (minteq.v4.dat: log K 1.27, which we use), so
 * sodium carbonate solutions differ by ~0.1 pH between the two PHREEQC databases. */
const hasNaCarbonate = (parts: readonly Part[]) => parts.some((p) => p.solution === 'Na2CO3');

describe('pH against PHREEQC', () => {
  it('has a useful set of goldens', () => {
    expect(golden.ph.length).toBeGreaterThanOrEqual(20);
  });
  for (const c of golden.ph) {
    it(`${c.name}: within ${TOL_PH} of minteq.v4.dat`, () => {
      const r = speciate(mixture(c.mix));
      expect(r.converged).toBe(true);
      expect(Math.abs(r.pH - c.pH_minteq_v4)).toBeLessThan(TOL_PH);
    });
    const pd = (c as { pH_phreeqc_dat?: number }).pH_phreeqc_dat;
    if (pd !== undefined && !hasNaCarbonate(c.mix)) {
      it(`${c.name}: within ${TOL_PH} of phreeqc.dat`, () => {
        expect(Math.abs(speciate(mixture(c.mix)).pH - pd)).toBeLessThan(TOL_PH);
      });
    } else if (pd !== undefined) {
      it(`${c.name}: below phreeqc.dat by no more than the NaCO3- ion pair explains`, () => {
        const d = speciate(mixture(c.mix)).pH - pd;
        expect(d).toBeLessThan(0.01);
        expect(d).toBeGreaterThan(-0.15);
      });
    }
  }
});

describe('saturation onset against PHREEQC (minteq.v4.dat)', () => {
  for (const s of golden.saturation) {
    const make = (c: number) => mixture([
      { solution: s.a, conc_M: c, volume_mL: s.volume_mL_each },
      { solution: s.b, conc_M: s.ratio * c, volume_mL: s.volume_mL_each },
    ]);
    it(`${s.solid}: saturation index matches at every point`, () => {
      for (const p of s.points) {
        const r = speciate(make(p.c_M), { precipitate: false });
        expect(Math.abs(r.si(s.solid) - p.si)).toBeLessThan(0.05);
      }
    });
    it(`${s.solid}: precipitates just above PHREEQC's onset and not just below`, () => {
      const below = speciate(make(s.onset_c_M * 0.9));
      const above = speciate(make(s.onset_c_M * 1.1));
      expect(below.solid_mg(s.solid)).toBe(0);
      expect(above.solid_mg(s.solid)).toBeGreaterThan(0);
      expect(above.si(s.solid)).toBeCloseTo(0, 6);
    });
  }
});
