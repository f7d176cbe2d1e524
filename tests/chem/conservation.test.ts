// Mixing and splitting conserve every element and the charge (fast-check over random pours).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { STOCK_IDS, Solution, makeStock } from '../../src/chem';

const pour = fc.record({
  id: fc.constantFrom(...STOCK_IDS),
  conc: fc.double({ min: 1e-6, max: 2, noNaN: true }),
  mL: fc.double({ min: 0, max: 100, noNaN: true }),
  // after pouring, move this fraction of beaker A into beaker B (0 = none)
  transfer: fc.double({ min: 0, max: 1, noNaN: true }),
});

function sum(a: Record<string, number>, b: Record<string, number>): Record<string, number> {
  const out = { ...a };
  for (const [k, v] of Object.entries(b)) out[k] = (out[k] ?? 0) + v;
  return out;
}

function expectSameElements(got: Record<string, number>, want: Record<string, number>): void {
  for (const el of new Set([...Object.keys(got), ...Object.keys(want)])) {
    const g = got[el] ?? 0;
    const w = want[el] ?? 0;
    expect(Math.abs(g - w), el).toBeLessThanOrEqual(1e-12 * (Math.abs(w) + 1e-9));
  }
}

describe('conservation under mixing', () => {
  it('every stock solution is electrically neutral', () => {
    for (const id of STOCK_IDS) expect(Math.abs(makeStock(id, { volume_mL: 10 }).charge_mol()), id).toBeLessThan(1e-18);
  });

  it('random pours and transfers between two beakers conserve elements, charge and volume', () => {
    fc.assert(
      fc.property(fc.array(pour, { minLength: 1, maxLength: 20 }), (pours) => {
        const a = Solution.empty();
        const b = Solution.empty();
        let poured: Record<string, number> = {};
        let volume = 0;
        for (const p of pours) {
          const s = makeStock(p.id, { volume_mL: p.mL, conc_M: p.conc });
          poured = sum(poured, s.elements_mol());
          volume += s.volume_L;
          a.add(s);
          b.add(a.take(p.transfer));
        }
        expectSameElements(sum(a.elements_mol(), b.elements_mol()), poured);
        expect(Math.abs(a.charge_mol()) + Math.abs(b.charge_mol())).toBeLessThan(1e-15);
        expect(a.volume_L + b.volume_L).toBeCloseTo(volume, 12);
        expect(a.volume_L).toBeGreaterThanOrEqual(0);
      }),
      { numRuns: 300, seed: 5 },
    );
  });

  it('mixing is symmetric and a portion keeps the concentrations', () => {
    const x = makeStock('CuSO4', { volume_mL: 20 });
    const y = makeStock('NH3', { volume_mL: 30, conc_M: 1 });
    expect(Solution.mix(x, y).amounts_mol).toEqual(Solution.mix(y, x).amounts_mol);
    const part = Solution.mix(x, y).portion(0.3);
    const whole = Solution.mix(x, y);
    expect(part.volume_L).toBeCloseTo(0.3 * whole.volume_L, 15);
    const cp = part.concentrations();
    const cw = whole.concentrations();
    for (let j = 0; j < cw.length; j++) expect(cp[j]).toBeCloseTo(cw[j], 14);
  });

  it('reports elements relative to water: NaOH carries Na and −1 H', () => {
    const e = makeStock('NaOH', { volume_mL: 100, conc_M: 0.1 }).elements_mol();
    expect(e.Na).toBeCloseTo(0.01, 15);
    expect(e.H).toBeCloseTo(-0.01, 15);
  });
});
