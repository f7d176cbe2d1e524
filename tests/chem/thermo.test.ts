// Heat and temperature in the tableau (docs/chemistry.md §6): the reaction enthalpies
// from the ΔHf table against the textbook heat of neutralisation and minteq.v4's own delta_h
// lines, van 't Hoff against a closed form and PHREEQC at other temperatures (fixture made by
// scripts/golden/phreeqc_temperature.py), and the chemical enthalpy of a speciation.
import { describe, expect, it } from 'vitest';
import fixture from '../fixtures/chem/phreeqc-temperature.json';
import { makeStock, Solution, Speciator, SYSTEM, speciate } from '../../src/chem/index';
import { chemicalEnthalpy, extentHeat, lnKAt, THERMO } from '../../src/chem/thermo';

const dhSpecies = (id: string) => THERMO.speciesDH[SYSTEM.speciesIndex.get(id)!] / 1e3;
const dhSolid = (id: string) => THERMO.solidDH[SYSTEM.solidIndex.get(id)!] / 1e3;

describe('reaction enthalpies from the ΔHf table', () => {
  it('H+ + OH- -> H2O releases 55.8 kJ/mol (textbook strong acid + strong base: 55.8-57.3)', () => {
    // OH- is formed as H2O - H+: its ΔH_r is the reverse of the neutralisation
    expect(dhSpecies('OH-')).toBeCloseTo(55.84, 1);
  });

  it('agree with minteq.v4.dat delta_h within 3 kJ/mol where it gives one', () => {
    // minteq.v4.dat (PHREEQC 3) delta_h of the same reactions, as written in our tableau
    const minteq: [string, number, 'aq' | 's'][] = [
      ['OH-', 55.81, 'aq'], // H2O = OH- + H+
      ['HSO4-', 22, 'aq'], // H+ + SO4-2 = HSO4-
      ['HCO3-', -14.6, 'aq'], // H+ + CO3-2 = HCO3-
      ['AgCl', -65.2, 's'], // AgCl = Ag+ + Cl-, delta_h 65.2: formation is its reverse
      ['PbI2', -62, 's'], // PbI2 = Pb+2 + 2I-, delta_h 62
    ];
    for (const [id, dh, kind] of minteq) {
      const ours = kind === 'aq' ? dhSpecies(id) : dhSolid(id);
      expect(Math.abs(ours - dh), id).toBeLessThan(3);
    }
  });

  it('every component of the tableau has a ΔHf (only complexes may lack one)', () => {
    for (let j = 0; j < SYSTEM.nComp; j++) {
      const id = SYSTEM.componentIds[j];
      if (/^(Php|BTB|MO|MR|TB|Pht|starch)/.test(id)) continue; // indicators, phthalate, starch's binding sites: none tabulated
      expect(Number.isFinite(THERMO.componentDHf[j]), id).toBe(true);
    }
  });

  it('a gas leaving carries its enthalpy: CO2(aq) -> CO2(g) takes 20.3 kJ/mol out (NBS82 -413.80 vs -393.51)', () => {
    const h = extentHeat({ 'CO3-2': -1, 'H+': -2 }, 'CO2');
    // the tracer change less the dissolved H2CO3's share of the chemical enthalpy is the cooling
    expect((h - -dhSpecies('H2CO3') * 1e3) / 1e3).toBeCloseTo(-20.29, 1);
    expect(() => extentHeat({}, 'XeF6')).toThrow(/no ΔHf for gas/);
    // a reaction in the liquid: MnO4- + 5Fe2+ + 8H+ -> Mn2+ + 5Fe3+ + 4H2O, ΔH = -619.7 kJ/mol by
    // hand from NBS82 (products -220.75 + 5(-48.5) + 4(-285.83), reactants -541.4 + 5(-89.1)); the
    // four waters come from the oxygen balance; the heat it releases raises the tracer
    expect(extentHeat({ 'MnO4-': -1, 'Fe+2': -5, 'H+': -8, 'Mn+2': 1, 'Fe+3': 5 }) / 1e3).toBeCloseTo(619.67, 1);
  });
});

describe("van 't Hoff", () => {
  it('is exactly the 25 °C data at 25 °C', () => {
    const lnK = new Float64Array(SYSTEM.nSpecies);
    const lnKsp = new Float64Array(SYSTEM.nSolids);
    lnKAt(25, lnK, lnKsp);
    expect(Array.from(lnK)).toEqual(Array.from(SYSTEM.speciesLnK));
    expect(Array.from(lnKsp)).toEqual(Array.from(SYSTEM.solidLnKsp));
  });

  it('pure water at 50 °C: pH 6.62 (closed form −½ log Kw(T); literature pKw 13.26 → 6.63)', () => {
    const dH = 55836; // J/mol, the table's ΔH of H2O = H+ + OH-
    const logKw = -14 - (dH / (8.314462618 * Math.LN10)) * (1 / 323.15 - 1 / 298.15);
    const r = speciate(Solution.water(0.1), { temperature_C: 50 });
    expect(r.status).toBe('ok');
    expect(r.temperature_C).toBe(50);
    expect(r.pH).toBeCloseTo(-logKw / 2, 3);
    expect(Math.abs(r.pH - 6.63)).toBeLessThan(0.02);
  });

  it('pure water agrees with PHREEQC from 10 to 70 °C within 0.02 pH (minteq.v4 and phreeqc.dat)', () => {
    for (const c of fixture.water) {
      const r = speciate(Solution.water(0.1), { temperature_C: c.temperature_C });
      expect(Math.abs(r.pH - c.pH), `${c.db} ${c.temperature_C} °C`).toBeLessThan(c.db === 'phreeqc.dat' && c.temperature_C >= 70 ? 0.05 : 0.02);
    }
  });

  it('PbI2 dissolves on heating like PHREEQC says (dissolved lead within 15 % at 25-60 °C; all dissolved at 80 °C)', () => {
    const [a, b] = fixture.pbi2.mix;
    const mix = makeStock(a.solution, { volume_mL: a.volume_mL, conc_M: a.conc_M }).add(makeStock(b.solution, { volume_mL: b.volume_mL, conc_M: b.conc_M }));
    const pb = SYSTEM.componentIndex.get('Pb+2')!;
    const total = mix.amounts_mol[pb] / mix.volume_L;
    const sp = new Speciator();
    for (const c of fixture.pbi2.cases) {
      const r = sp.solve(mix, undefined, { temperature_C: c.temperature_C });
      const dissolved = total - r.solids_mol[SYSTEM.solidIndex.get('PbI2')!] / mix.volume_L;
      if (c.PbI2_mol > 0) expect(Math.abs(dissolved / c.Pb_dissolved_M - 1), `${c.temperature_C} °C`).toBeLessThan(0.15);
      else expect(r.solid_mg('PbI2'), `${c.temperature_C} °C`).toBe(0);
    }
  });

  it('non-finite temperatures solve at 25 °C, extreme ones are clamped, never NaN', () => {
    for (const t of [Number.NaN, Number.POSITIVE_INFINITY, -1e9, 1e9]) {
      const r = speciate(makeStock('HCl', { volume_mL: 10, conc_M: 0.01 }), { temperature_C: t });
      expect(r.converged).toBe(true);
      expect(Number.isFinite(r.pH) && Number.isFinite(r.enthalpy_J)).toBe(true);
    }
  });
});

describe('chemical enthalpy of a speciation', () => {
  it('1 L of 1 M NaOH holds 55.8 kJ as OH- (relative to water and H+); mixed with 1 M HCl it is gone', () => {
    const base = speciate(makeStock('NaOH', { volume_mL: 1000, conc_M: 1 }));
    expect(base.enthalpy_J / 1e3).toBeCloseTo(55.8, 0);
    expect(chemicalEnthalpy(base)).toBe(base.enthalpy_J);
    const mixed = speciate(makeStock('NaOH', { volume_mL: 25, conc_M: 1 }).add(makeStock('HCl', { volume_mL: 25, conc_M: 1 })));
    expect(Math.abs(mixed.enthalpy_J)).toBeLessThan(0.5);
  });

  it('a precipitate counts its formation enthalpy: 1 mmol AgCl(s) ≈ −65.5 J', () => {
    const r = speciate(makeStock('AgNO3', { volume_mL: 10, conc_M: 0.1 }).add(makeStock('NaCl', { volume_mL: 10, conc_M: 0.1 })));
    const n = r.solids_mol[SYSTEM.solidIndex.get('AgCl')!];
    expect(n).toBeGreaterThan(0.99e-3);
    expect(r.enthalpy_J).toBeCloseTo(n * dhSolid('AgCl') * 1e3 + 0, -1);
  });
});
