// Surface reactions (src/chem/kinetics/surface.ts): a marble chip fizzes CO₂ in
// acid at the Plummer–Wigley–Parkhurst rate, zinc and an iron nail give H₂ in acid and plate
// copper out of Cu²⁺; the solid's material, the liquid's components and the gas account add up; the heat is
// Hess's law from CODATA's ΔH°f; a chip in water does nothing; a save keeps the shrunken solid.
import { describe, expect, it } from 'vitest';
import { SYSTEM } from '../../src/chem/index';
import { parseExperimentValue } from '../../src/experiment/index';
import { ExperimentRun } from '../../src/lab/experiment-run';

const comp = (id: string) => SYSTEM.componentIndex.get(id)!;

function run(kind: 'marble' | 'zinc' | 'iron', solution: string, conc_M: number, mL = 50, size_mm = 10): ExperimentRun {
  const file = {
    containers: [{ id: 'g', preset: 'beaker-100', position_mm: [0, 0, 0], contents: solution === 'water' ? { solution, volume_mL: mL } : { solution, conc_M, volume_mL: mL } }],
    solids: [{ id: 's', kind, size_mm }],
    actions: [{ at_s: 0.2, drop_solid: { solid: 's', into: 'g' } }],
    until_s: 600,
  };
  return new ExperimentRun(parseExperimentValue(file, 'surface.json'));
}

// molar masses, g/mol (IUPAC 2021), and the chip's starting material
const M_CACO3 = 100.087;
const M_ZN = 65.38;
const M_CU = 63.546;
const M_FE = 55.845;
const sphere_g = (d_mm: number, rho_g_cm3: number) => (Math.PI / 6) * (d_mm / 10) ** 3 * rho_g_cm3;

describe('marble in acid', () => {
  it('fizzes CO₂ at k₁·A·a(H⁺), k₁ from log k₁ = 0.198 − 444/T (Plummer, Wigley & Parkhurst 1978)', () => {
    const r = run('marble', 'HCl', 1);
    r.runUntil(3);
    const a = r.report();
    r.runUntil(4);
    const b = r.report();
    const rate = (b.containers.g.gas_released_mol!.CO2 - a.containers.g.gas_released_mol!.CO2) / 1;
    // PWP's k₁ in cm/s is mmol cm⁻² s⁻¹ per mmol cm⁻³: × 10 for mol m⁻² s⁻¹ per mol/L
    const T = 273.15 + a.containers.g.temperature_C!;
    const k1 = 10 ** (0.198 - 444 / T) * 10;
    const A = ((a.solids.s.wetted_area_mm2 + b.solids.s.wetted_area_mm2) / 2) * 1e-6;
    // the activity of H⁺ from the reported pH (the report's pH is −log a(H⁺))
    const aH = 10 ** -((a.containers.g.pH! + b.containers.g.pH!) / 2);
    expect(rate).toBeGreaterThan(0.95 * k1 * A * aH);
    expect(rate).toBeLessThan(1.05 * k1 * A * aH);
    // a learner sees it fizz: bubbles of a few mL a second
    expect(b.containers.g.bubbles_mL_s).toBeGreaterThan(1);
  });

  it('conserves calcium and carbon: what left the chip is the Ca²⁺ in the liquid and the CO₂ in the air', () => {
    const r = run('marble', 'HCl', 1);
    r.runUntil(40);
    const rep = r.report();
    const lost_mol = (sphere_g(10, 2.71) - rep.solids.s.mass_g) / M_CACO3;
    expect(lost_mol).toBeGreaterThan(1e-3);
    expect(rep.solids.s.reacted_mg / 1e3 / M_CACO3).toBeCloseTo(lost_mol, 9);
    const ca = r.model.chemistry.container('g').amounts()[comp('Ca+2')];
    expect(ca / lost_mol).toBeCloseTo(1, 9);
    const co2 = rep.containers.g.gas_released_mol!.CO2;
    const cLiquid = r.model.chemistry.container('g').amounts()[comp('CO3-2')];
    expect((co2 + cLiquid) / lost_mol).toBeCloseTo(1, 9);
    // and it shrinks: the size follows the mass, shape kept (d ∝ ∛m)
    expect(rep.solids.s.size_mm).toBeCloseTo(10 * Math.cbrt(rep.solids.s.mass_g / sphere_g(10, 2.71)), 6);
  });

  it('warms the acid by Hess’s law: CaCO₃ + 2H⁺ → Ca²⁺ + CO₂(g) + H₂O, ΔH = −15.2 kJ/mol (CODATA)', () => {
    const r = run('marble', 'HCl', 2, 30, 12);
    r.runUntil(60);
    const rep = r.report();
    const n = rep.solids.s.reacted_mg / 1e3 / M_CACO3;
    // ΔH°f, kJ/mol: Ca²⁺ −542.83, CO₂(g) −393.51, H₂O(l) −285.83, calcite −1206.92
    const dH = -542.83 - 393.51 - 285.83 + 1206.92;
    const C = 4.18 * 30; // J/K: 30 mL at 4.18 J g⁻¹ K⁻¹
    const rise = (-dH * 1e3 * n) / C;
    expect(rise).toBeGreaterThan(0.3);
    const seen = rep.containers.g.temperature_C! - 25;
    // a minute of Newton cooling (τ ≈ 40 min) takes a little; the dissolved ions' own heat of dilution shifts it a little
    expect(seen).toBeGreaterThan(0.85 * rise);
    expect(seen).toBeLessThan(1.1 * rise);
  });

  it('does nothing a learner could see in water: a_H+ of 1e-7 attacks it 10⁷ times slower than 1 M acid', () => {
    const r = run('marble', 'water', 0);
    r.runUntil(20);
    const rep = r.report();
    // k₁·A·a_H·t = 0.51 · 3.1e-4 m² · 1e-7 · 20 s ≈ 3e-10 mol ≈ 3e-5 mg
    expect(rep.solids.s.reacted_mg).toBeLessThan(1e-4);
    expect(rep.containers.g.bubbles_mL_s).toBeLessThan(1e-6);
  });

  it('stops when the acid is spent, the chip left over (the limiting reagent)', () => {
    // 10 mL of 0.1 M HCl: 1 mmol H⁺ dissolves at most 0.5 mmol of a 14 mmol chip
    const r = run('marble', 'HCl', 0.1, 10);
    r.runUntil(600);
    const rep = r.report();
    const n = rep.solids.s.reacted_mg / 1e3 / M_CACO3;
    expect(n).toBeGreaterThan(0.4e-3);
    expect(n).toBeLessThan(0.5e-3 * 1.001);
    expect(rep.containers.g.pH!).toBeGreaterThan(3);
  });
});

describe('zinc', () => {
  it('in acid gives one H₂ per Zn²⁺, and the liquid gains the zinc the granule lost', () => {
    const r = run('zinc', 'HCl', 1);
    r.runUntil(30);
    const rep = r.report();
    const lost = (sphere_g(10, 7.14) - rep.solids.s.mass_g) / M_ZN;
    expect(lost).toBeGreaterThan(5e-5);
    const zn = r.model.chemistry.container('g').amounts()[comp('Zn+2')];
    expect(zn / lost).toBeCloseTo(1, 9);
    expect(rep.containers.g.gas_released_mol!.H2 / lost).toBeCloseTo(1, 9);
    expect(rep.containers.g.bubbles_mL_s).toBeGreaterThan(0.05);
  });

  it('in copper(II) sulfate plates copper at k_m·A·[Cu²⁺], and the copper lost from the liquid is on the zinc', () => {
    const r = run('zinc', 'CuSO4', 0.5);
    const cu0 = 0.5 * 0.05;
    r.runUntil(2);
    const a = r.report();
    r.runUntil(12);
    const b = r.report();
    const cu = r.model.chemistry.container('g').amounts()[comp('Cu+2')];
    expect((cu0 - cu) * M_CU * 1e3).toBeCloseTo(b.solids.s.deposit_mg, 6);
    // the rate against the mass-transfer law, k_m = 1e-5 m/s: 0.01 mol m⁻² s⁻¹ per mol/L
    const rate = (b.solids.s.deposit_mg - a.solids.s.deposit_mg) / 1e3 / M_CU / 10;
    const A = ((a.solids.s.wetted_area_mm2 + b.solids.s.wetted_area_mm2) / 2) * 1e-6;
    const expected = 0.01 * A * (cu / 0.05);
    expect(rate).toBeGreaterThan(0.97 * expected);
    expect(rate).toBeLessThan(1.05 * expected);
    // the zinc that went is the Zn²⁺ the liquid holds (a trace by the acid of the hydrolysed Cu²⁺ too)
    const zn = r.model.chemistry.container('g').amounts()[comp('Zn+2')];
    expect(zn).toBeCloseTo(b.solids.s.reacted_mg / 1e3 / M_ZN, 9);
  });

  it('keeps its shrunken mass and its copper across a save and restore', () => {
    const r = run('zinc', 'CuSO4', 0.5);
    r.runUntil(10);
    const before = r.report().solids.s;
    const snap = r.model.snapshot();
    const again = run('zinc', 'CuSO4', 0.5);
    again.model.restore(JSON.parse(JSON.stringify(snap)));
    const after = again.report().solids.s;
    expect(after.mass_g).toBe(before.mass_g);
    expect(after.deposit_mg).toBe(before.deposit_mg);
    expect(after.reacted_mg).toBeCloseTo(before.reacted_mg, 9);
  });
});

describe('an iron nail', () => {
  // a 50 mm nail with a 3 mm shank: a capsule, its volume π r² (L − d) + 4/3 π r³, steel 7.85 g/cm³
  const nail_g = () => {
    const L = 5;
    const d = 0.3;
    const r = d / 2;
    return (Math.PI * r * r * (L - d) + (4 / 3) * Math.PI * r ** 3) * 7.85;
  };

  it('weighs what a 50 mm nail of 3 mm steel does, and sinks to the bottom', () => {
    const r = run('iron', 'water', 0, 50, 50);
    r.runUntil(3);
    const s = r.report().solids.s;
    expect(s.mass_g).toBeCloseTo(nail_g(), 6);
    expect(s.in).toBe('g');
    expect(s.position_mm[1]).toBeLessThan(6);
  });

  it('in acid gives one H₂ per Fe²⁺, more slowly than zinc of the same area would', () => {
    const r = run('iron', 'HCl', 1, 50, 50);
    r.runUntil(30);
    const rep = r.report();
    const lost = (nail_g() - rep.solids.s.mass_g) / M_FE;
    expect(lost).toBeGreaterThan(1e-6);
    const fe = r.model.chemistry.container('g').amounts()[comp('Fe+2')];
    expect(fe / lost).toBeCloseTo(1, 9);
    expect(rep.containers.g.gas_released_mol!.H2 / lost).toBeCloseTo(1, 9);
    // per mm² of wetted surface, a quarter of the zinc granule's rate (the model's k: 0.005 vs 0.02)
    const z = run('zinc', 'HCl', 1);
    z.runUntil(30);
    const zr = z.report();
    const zLost = (sphere_g(10, 7.14) - zr.solids.s.mass_g) / M_ZN;
    const ratio = lost / rep.solids.s.wetted_area_mm2 / (zLost / zr.solids.s.wetted_area_mm2);
    expect(ratio).toBeGreaterThan(0.2);
    expect(ratio).toBeLessThan(0.3);
  });

  it('in copper(II) sulfate is coppered: the copper that left the liquid is on the nail, one Fe²⁺ for each Cu', () => {
    const r = run('iron', 'CuSO4', 0.5, 50, 50);
    r.runUntil(20);
    const rep = r.report();
    const cu = r.model.chemistry.container('g').amounts()[comp('Cu+2')];
    expect((0.5 * 0.05 - cu) * M_CU * 1e3).toBeCloseTo(rep.solids.s.deposit_mg, 6);
    expect(rep.solids.s.deposit_mg).toBeGreaterThan(1);
    const fe = r.model.chemistry.container('g').amounts()[comp('Fe+2')];
    expect(fe).toBeCloseTo(rep.solids.s.reacted_mg / 1e3 / M_FE, 9);
    // one Fe²⁺ per Cu plated, and per H₂ from the acid of the hydrolysed Cu²⁺ (a trace, pH ≈ 4)
    const h2 = rep.containers.g.gas_released_mol?.H2 ?? 0;
    expect(h2).toBeLessThan(1e-3 * fe);
    expect(fe).toBeCloseTo(rep.solids.s.deposit_mg / 1e3 / M_CU + h2, 12);
  });
});

describe('permanganate and hydrogen peroxide (redox, not a surface: it frees O₂)', () => {
  const file = (drops: number) => ({
    containers: [{ id: 'B', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { mix: [{ solution: 'H2O2', conc_M: 0.1, volume_mL: 20 }, { solution: 'H2SO4', conc_M: 1, volume_mL: 10 }] } }],
    droppers: [{ id: 'p', solution: 'KMnO4', conc_M: 0.02 }],
    actions: [
      { at_s: 0.5, stir: { in: 'B', turns_per_s: 1.5, direction: 'cw', radius_mm: 10, for_s: 60 } },
      { at_s: 1, drip: { from: 'p', into: 'B', drops, interval_s: 0.2 } },
    ],
    until_s: 60,
  });

  it('decolourises the drops and frees 5 O₂ per 2 MnO₄⁻ (2MnO₄⁻ + 5H₂O₂ + 6H⁺ → 2Mn²⁺ + 5O₂ + 8H₂O)', () => {
    const r = new ExperimentRun(parseExperimentValue(file(20), 'h2o2.json'));
    r.runUntil(50);
    const rep = r.report();
    const amounts = r.model.chemistry.container('B').amounts();
    const mn = amounts[comp('Mn+2')];
    const mno4 = amounts[comp('MnO4-')];
    expect(mn).toBeGreaterThan(1e-6);
    // the purple is gone: almost all the manganese is Mn²⁺
    expect(mno4 / (mn + mno4)).toBeLessThan(1e-3);
    expect(rep.containers.B.gas_released_mol!.O2 / mn).toBeCloseTo(2.5, 6);
    // the peroxide used is 5/2 of the permanganate
    expect((0.1 * 0.02 - amounts[comp('H2O2')]) / mn).toBeCloseTo(2.5, 6);
  });

  it('is autocatalysed: a drop fades faster once Mn²⁺ has formed', () => {
    // the first drop into the fresh peroxide, against one after 20 drops: the MnO₄⁻ left 1.5 s after each
    const left = (drops: number) => {
      const r = new ExperimentRun(parseExperimentValue(file(drops), 'h2o2.json'));
      const tDrop = 1 + (drops - 1) * 0.2;
      r.runUntil(tDrop + 0.05);
      const before = r.model.chemistry.container('B').amounts()[comp('MnO4-')];
      r.runUntil(tDrop + 1.5);
      return r.model.chemistry.container('B').amounts()[comp('MnO4-')] / before;
    };
    const first = left(1);
    const later = left(30);
    expect(first).toBeGreaterThan(0.3);
    expect(later).toBeLessThan(first / 2);
  });
});
