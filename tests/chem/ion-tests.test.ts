// The classic ion tests, judged as a learner sees them: which precipitate forms, its colour, whether excess reagent takes it
// back. Amounts and pH of the same mixtures are checked against PHREEQC in phreeqc.test.ts;
// here the point is the observation (docs/chemistry.md, "Solids").
import { describe, expect, it } from 'vitest';
import { type Solution, makeStock, solutionColour, speciate } from '../../src/chem';
import { hsv } from './hue';

const mix = (...parts: [string, number, number][]): Solution => {
  const s = makeStock(parts[0][0], { conc_M: parts[0][1], volume_mL: parts[0][2] });
  for (const [id, c, v] of parts.slice(1)) s.add(makeStock(id, { conc_M: c, volume_mL: v }));
  return s;
};
const solids = (s: Solution) => Object.keys(speciate(s).solidsReport_mg());

describe('the classic ion tests', () => {
  it('silver nitrate and sodium hydroxide give brown Ag2O (no longer a clear solution)', () => {
    const s = mix(['AgNO3', 0.1, 5], ['NaOH', 0.1, 5]);
    expect(solids(s)).toEqual(['Ag2O']);
    const c = solutionColour(s, 0.015);
    expect(c.turbidity).toBeGreaterThan(0.5);
    const { val, sat, hue } = hsv(c.hex);
    expect(val).toBeLessThan(0.6); // dark
    expect(hue).toBeGreaterThan(10); // brown: an orange hue, darkened
    expect(hue).toBeLessThan(45);
    expect(sat).toBeGreaterThan(0.2);
  });

  it('a little ammonia precipitates Ag2O from silver nitrate, excess ammonia takes it back as Ag(NH3)2+', () => {
    // 0.1 mmol Ag: 0.1 mmol NH3 leaves most Ag+ free at pH ~9.5, above Ag2O's saturation
    expect(solids(mix(['AgNO3', 0.1, 5], ['NH3', 0.1, 1.5]))).toContain('Ag2O');
    const excess = mix(['AgNO3', 0.1, 2], ['NH3', 1, 10]);
    expect(solids(excess)).toEqual([]);
    expect(speciate(excess).concentration('Ag(NH3)2+')).toBeGreaterThan(0.95 * (0.2 / 12));
  });

  it('silver halides: white AgCl, cream AgBr, yellow AgI (yellowness in that order)', () => {
    const halide = (id: string, solid: string) => {
      const s = mix(['AgNO3', 0.1, 5], [id, 0.1, 5]);
      expect(solids(s)).toEqual([solid]);
      return hsv(solutionColour(s, 0.015).hex).sat;
    };
    const cl = halide('NaCl', 'AgCl');
    const br = halide('KBr', 'AgBr');
    const i = halide('KI', 'AgI');
    expect(br).toBeGreaterThan(cl + 0.02);
    expect(i).toBeGreaterThan(br + 0.05);
  });

  for (const [salt, c, solid] of [
    ['Pb(NO3)2', 0.1, 'Pb(OH)2'],
    ['ZnSO4', 0.1, 'Zn(OH)2'],
    ['Al2(SO4)3', 0.05, 'Al(OH)3'],
  ] as const) {
    it(`${salt}: a white ${solid} with a little NaOH that redissolves in excess (amphoteric)`, () => {
      const n = salt === 'Al2(SO4)3' ? 6 * c : 2 * c; // hydroxide equivalents per litre of salt
      // 0.8 of the equivalent: at half, lead's polynuclear hydroxo ions (Pb3(OH)4 2+, Pb4(OH)4 4+)
      // still hold it all in solution, in PHREEQC as here
      const little = mix([salt, c, 5], ['NaOH', 0.8 * n, 5]);
      expect(solids(little)).toEqual([solid]);
      const look = hsv(solutionColour(little, 0.015).hex);
      expect(look.sat).toBeLessThan(0.06); // white
      expect(solutionColour(little, 0.015).turbidity).toBeGreaterThan(0.3);
      const excess = mix([salt, c, 1], ['NaOH', 2, 10]);
      expect(solids(excess)).toEqual([]);
      expect(speciate(excess).pH).toBeGreaterThan(13);
    });
  }

  it('zinc hydroxide dissolves in excess ammonia (zinc ammines), magnesium hydroxide does not dissolve in excess NaOH', () => {
    expect(solids(mix(['ZnSO4', 0.1, 5], ['NH3', 0.1, 5]))).toEqual(['Zn(OH)2']);
    const zn = mix(['ZnSO4', 0.1, 1], ['NH3', 2, 10]);
    expect(solids(zn)).toEqual([]);
    expect(speciate(zn).concentration('Zn(NH3)4+2')).toBeGreaterThan(0.5 * (0.1 / 11));
    const mg = mix(['MgSO4', 0.1, 1], ['NaOH', 2, 10]);
    expect(solids(mg)).toEqual(['Mg(OH)2']);
    // all but a trace of the magnesium stays in the precipitate
    expect(speciate(mg).solid_mg('Mg(OH)2')).toBeGreaterThan(0.99 * 0.1e-3 * 58.32 * 1e3);
  });

  it('limewater is a clear solution that turns milky with carbonate (CaCO3)', () => {
    const lime = makeStock('limewater', { volume_mL: 10 });
    const clear = speciate(lime);
    expect(Object.keys(clear.solidsReport_mg())).toEqual([]);
    expect(clear.si('Ca(OH)2')).toBeLessThan(0);
    expect(clear.pH).toBeGreaterThan(12.3);
    const milky = lime.add(makeStock('Na2CO3', { volume_mL: 1, conc_M: 0.1 }));
    expect(solids(milky)).toEqual(['CaCO3']);
    const c = solutionColour(milky, 0.015);
    expect(c.turbidity).toBeGreaterThan(0.2);
    expect(hsv(c.hex).sat).toBeLessThan(0.05);
  });

  it('copper sulfate and sodium carbonate give blue-green basic copper carbonate, not pale-blue Cu(OH)2', () => {
    const s = mix(['CuSO4', 0.1, 5], ['Na2CO3', 0.1, 5]);
    expect(solids(s)).toEqual(['Cu2(OH)2CO3']);
    const carb = hsv(solutionColour(s, 0.015).hex);
    const hydroxide = hsv(solutionColour(mix(['CuSO4', 0.1, 5], ['NaOH', 0.1, 10]), 0.015).hex);
    expect(carb.hue).toBeGreaterThan(150); // blue-green
    expect(carb.hue).toBeLessThan(190);
    expect(hydroxide.hue).toBeGreaterThan(carb.hue + 10); // Cu(OH)2 is bluer
  });

  it('calcium: gypsum with sulfuric acid, Ca(OH)2 only with strong NaOH', () => {
    expect(solids(mix(['CaCl2', 0.2, 5], ['H2SO4', 0.2, 5]))).toEqual(['CaSO4']);
    expect(solids(mix(['CaCl2', 0.1, 5], ['NaOH', 0.01, 5]))).toEqual([]);
    expect(solids(mix(['CaCl2', 0.1, 5], ['NaOH', 1, 5]))).toEqual(['Ca(OH)2']);
  });

  it('iron(II) hydroxide from Fe2+ with NaOH (the FeSO4 stock is in dilute H2SO4: 4 H+ per Fe)', () => {
    const s = mix(['FeSO4', 0.05, 5], ['NaOH', 0.5, 5]);
    const r = speciate(s);
    expect(r.solid_mg('Fe(OH)2')).toBeGreaterThan(0);
    expect(hsv(solutionColour(s, 0.015).hex).hue).toBeGreaterThan(60); // greenish, not rust
  });
});
