// The stockroom catalogue: ids, names, concentrations, and clear errors.
import { describe, expect, it } from 'vitest';
import { STOCK_IDS, makeStock, solutionFromContents, speciate, stock } from '../../src/chem';

const REQUIRED = [
  'HCl', 'NaOH', 'CH3COOH', 'NH3', 'NaCl', 'AgNO3', 'Pb(NO3)2', 'KI', 'CuSO4', 'FeCl3', 'KSCN',
  'Na2CO3', 'BaCl2', 'Na2SO4', 'KMnO4', 'water', 'phenolphthalein', 'BTB', 'methyl-orange', 'methyl-red', 'universal',
];

describe('stockroom', () => {
  it('has every id the experiment files use, with English and Japanese names', () => {
    for (const id of REQUIRED) {
      expect(STOCK_IDS).toContain(id);
      expect(stock(id).name.en.length).toBeGreaterThan(0);
      expect(stock(id).name.ja.length).toBeGreaterThan(0);
    }
  });

  it('makes a Solution of the requested volume and concentration', () => {
    const s = makeStock('Pb(NO3)2', { volume_mL: 40, conc_M: 0.05 });
    expect(s.volume_L).toBeCloseTo(0.04, 15);
    expect(s.amountOf('Pb+2')).toBeCloseTo(0.002, 15);
    expect(s.amountOf('NO3-')).toBeCloseTo(0.004, 15);
  });

  it('uses the default concentration when none is given', () => {
    expect(makeStock('HCl', { volume_mL: 10 }).amountOf('Cl-')).toBeCloseTo(0.1 * 0.01, 15);
  });

  it('indicator stocks are dilute: two drops in 25 mL give micromolar dye', () => {
    for (const id of ['phenolphthalein', 'BTB', 'methyl-orange', 'methyl-red', 'universal']) {
      const c = (stock(id).defaultConc_M * 0.1) / 25.1;
      expect(c, id).toBeGreaterThan(1e-7);
      expect(c, id).toBeLessThan(1e-4);
      // unbuffered water: µM of an acidic dye moves the pH by about a unit at most
      const s = solutionFromContents({ mix: [{ solution: 'water', volume_mL: 25 }, { solution: id, volume_mL: 0.1 }] });
      expect(Math.abs(speciate(s).pH - 7), id).toBeLessThan(1.5);
    }
  });

  it('names the unknown id in the error', () => {
    expect(() => makeStock('H2SO5', { volume_mL: 1 })).toThrow(/"H2SO5"/);
    expect(() => solutionFromContents({ solution: 'nope', volume_mL: 1 })).toThrow(/"nope"/);
  });

  it('parses experiment contents, single and mixed', () => {
    const one = solutionFromContents({ solution: 'HCl', conc_M: 0.1, volume_mL: 50 });
    expect(speciate(one).pH).toBeCloseTo(1.1, 1);
    const buffer = solutionFromContents({
      mix: [
        { solution: 'CH3COOH', conc_M: 0.1, volume_mL: 20 },
        { solution: 'NaOH', conc_M: 0.1, volume_mL: 10 },
      ],
    });
    expect(speciate(buffer).pH).toBeCloseTo(4.68, 1);
    expect(() => solutionFromContents({ solution: 'HCl', volume_mL: -1 })).toThrow();
  });
});
