// Indicator colour changes judged by hue from the computed sRGB, over real mixtures.
import { describe, expect, it } from 'vitest';
import { Solution, makeStock, solutionColour, speciate } from '../../src/chem';
import { hsv, isColourless, isPink } from './hue';

const PATH_M = 0.05; // looking through a 5 cm beaker

function withDrops(base: Solution, indicator: string, drops: number): Solution {
  return base.add(makeStock(indicator, { volume_mL: 0.05 * drops }));
}

/** A pH ladder from 3 to 12: acetate, carbonate and ammonia buffers, strong acid and base. */
function ladder(indicator: string, drops: number): { pH: number; hex: string }[] {
  const out: { pH: number; hex: string }[] = [];
  const push = (s: Solution) => {
    withDrops(s, indicator, drops);
    const spec = speciate(s);
    expect(spec.converged).toBe(true);
    out.push({ pH: spec.pH, hex: solutionColour(s, PATH_M, { speciation: spec }).hex });
  };
  for (let x = 0; x <= 30; x += 0.5) {
    push(makeStock('CH3COOH', { volume_mL: 20, conc_M: 0.01 }).add(makeStock('NaOH', { volume_mL: x, conc_M: 0.01 })));
    push(makeStock('Na2CO3', { volume_mL: 10, conc_M: 0.02 }).add(makeStock('HCl', { volume_mL: x, conc_M: 0.01 })));
    push(makeStock('NH3', { volume_mL: 20, conc_M: 0.01 }).add(makeStock('HCl', { volume_mL: x * 0.66, conc_M: 0.01 })));
  }
  for (const c of [1e-3, 1e-2]) {
    push(makeStock('HCl', { volume_mL: 20, conc_M: c }));
    push(makeStock('NaOH', { volume_mL: 20, conc_M: c }));
  }
  return out;
}

describe('phenolphthalein (2 drops in ~25 mL)', () => {
  const pts = ladder('phenolphthalein', 2);
  it('is colourless below pH 8', () => {
    const acid = pts.filter((p) => p.pH < 8);
    expect(acid.length).toBeGreaterThan(20);
    for (const p of acid) expect(isColourless(p.hex), `pH ${p.pH.toFixed(2)} ${p.hex}`).toBe(true);
  });
  it('is pink above pH 10', () => {
    const base = pts.filter((p) => p.pH > 10);
    expect(base.length).toBeGreaterThan(10);
    for (const p of base) expect(isPink(p.hex), `pH ${p.pH.toFixed(2)} ${p.hex}`).toBe(true);
  });
});

describe('bromothymol blue (3 drops)', () => {
  const pts = ladder('BTB', 3);
  const band = (lo: number, hi: number) => pts.filter((p) => p.pH >= lo && p.pH <= hi);
  it('is yellow at pH ≤ 6', () => {
    const ps = band(3, 6);
    expect(ps.length).toBeGreaterThan(10);
    for (const p of ps) {
      const { hue, sat } = hsv(p.hex);
      expect(sat, `pH ${p.pH.toFixed(2)} ${p.hex}`).toBeGreaterThan(0.1);
      expect(hue, `pH ${p.pH.toFixed(2)} ${p.hex}`).toBeGreaterThan(40);
      expect(hue, `pH ${p.pH.toFixed(2)} ${p.hex}`).toBeLessThan(70);
    }
  });
  // Green near neutral, as a teacher expects: the handbook pKa 7.1 is an
  // apparent value at I ≈ 0.1 M (7.42 at I → 0, docs/chemistry.md §3), so in these dilute
  // buffers the apparent pKa is ~7.3 and, the blue form absorbing about twice as strongly,
  // equal absorbance (the green) comes near pH 7.
  it('is green between pH 6.7 and 7.1', () => {
    const ps = band(6.7, 7.1);
    expect(ps.length).toBeGreaterThan(0);
    for (const p of ps) {
      const { hue } = hsv(p.hex);
      expect(hue, `pH ${p.pH.toFixed(2)} ${p.hex}`).toBeGreaterThan(75);
      expect(hue, `pH ${p.pH.toFixed(2)} ${p.hex}`).toBeLessThan(165);
    }
  });
  it('from the stockroom (neutralised to green) stays green in water and in salt water', () => {
    for (const base of [Solution.water(0.01), makeStock('NaCl', { volume_mL: 10, conc_M: 0.1 })]) {
      const s = withDrops(base, 'BTB', 3);
      const pH = speciate(s).pH;
      expect(pH).toBeGreaterThan(6.6);
      expect(pH).toBeLessThan(7.3);
      const hex = solutionColour(s, 0.015).hex; // a test tube
      expect(hsv(hex).hue, hex).toBeGreaterThan(75);
      expect(hsv(hex).hue, hex).toBeLessThan(165);
    }
  });
  it('is blue at pH ≥ 7.6', () => {
    const ps = band(7.6, 12.5);
    expect(ps.length).toBeGreaterThan(10);
    for (const p of ps) {
      const { hue, sat } = hsv(p.hex);
      expect(sat, `pH ${p.pH.toFixed(2)} ${p.hex}`).toBeGreaterThan(0.15);
      expect(hue, `pH ${p.pH.toFixed(2)} ${p.hex}`).toBeGreaterThan(175);
      expect(hue, `pH ${p.pH.toFixed(2)} ${p.hex}`).toBeLessThan(250);
    }
  });
  it('changes hue monotonically from yellow through green to blue', () => {
    const sorted = band(5, 9).sort((a, b) => a.pH - b.pH);
    expect(sorted.length).toBeGreaterThan(20);
    // hue of near-white colours is noisy at 8-bit, so allow 5° of jitter
    for (let i = 1; i < sorted.length; i++) expect(hsv(sorted[i].hex).hue).toBeGreaterThanOrEqual(hsv(sorted[i - 1].hex).hue - 5);
  });
});

describe('methyl orange and methyl red', () => {
  it('methyl orange: red in strong acid, yellow-orange in base', () => {
    const acid = solutionColour(withDrops(makeStock('HCl', { volume_mL: 25, conc_M: 0.1 }), 'methyl-orange', 2), PATH_M);
    const base = solutionColour(withDrops(makeStock('NaOH', { volume_mL: 25, conc_M: 0.01 }), 'methyl-orange', 2), PATH_M);
    expect(hsv(acid.hex).hue < 20 || hsv(acid.hex).hue > 330).toBe(true);
    expect(hsv(base.hex).hue).toBeGreaterThan(25);
    expect(hsv(base.hex).hue).toBeLessThan(60);
  });
  it('methyl red: red at pH 3, yellow at pH 7+', () => {
    const acid = solutionColour(withDrops(makeStock('HCl', { volume_mL: 25, conc_M: 1e-3 }), 'methyl-red', 2), PATH_M);
    const base = solutionColour(withDrops(Solution.water(0.025), 'methyl-red', 2).add(makeStock('NaOH', { volume_mL: 1, conc_M: 0.01 })), PATH_M);
    expect(hsv(acid.hex).hue < 20 || hsv(acid.hex).hue > 320).toBe(true);
    expect(hsv(base.hex).hue).toBeGreaterThan(40);
    expect(hsv(base.hex).hue).toBeLessThan(70);
  });
  it('universal indicator runs red → green → violet-blue from pH 2 to 12', () => {
    const at = (s: Solution, lo: number, hi: number) => {
      withDrops(s, 'universal', 3);
      const pH = speciate(s).pH;
      expect(pH).toBeGreaterThan(lo);
      expect(pH).toBeLessThan(hi);
      return hsv(solutionColour(s, PATH_M).hex).hue;
    };
    const red = at(makeStock('HCl', { volume_mL: 25, conc_M: 0.01 }), 1.5, 2.5);
    // HCO3-/H2CO3 buffer near neutral (pH 7.05; the chart's green is pH 7)
    const green = at(makeStock('Na2CO3', { volume_mL: 10, conc_M: 0.02 }).add(makeStock('HCl', { volume_mL: 23, conc_M: 0.01 })), 6.9, 7.2);
    const blue = at(makeStock('NaOH', { volume_mL: 25, conc_M: 0.01 }), 11.5, 12.5);
    expect(red < 30 || red > 330).toBe(true);
    expect(green).toBeGreaterThan(70);
    expect(green).toBeLessThan(170);
    expect(blue).toBeGreaterThan(190);
    expect(blue).toBeLessThan(300);
  });
});
