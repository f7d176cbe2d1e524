// Precipitate turbidity and settling over tens of seconds.
import { describe, expect, it } from 'vitest';
import { SETTLING_TIME_S, SYSTEM, Sediment, Solution, makeStock, solutionColour, speciate } from '../../src/chem';
import { hsv } from './hue';

const PATH_M = 0.05;

function precipitate(a: string, b: string, c = 0.01): Solution {
  return Solution.mix(makeStock(a, { volume_mL: 20, conc_M: c }), makeStock(b, { volume_mL: 20, conc_M: c }));
}

describe('solids: colour, turbidity and settling', () => {
  it('AgCl is a white cloud, PbI2 yellow, Fe(OH)3 rust, Cu(OH)2 pale blue', () => {
    const agcl = solutionColour(precipitate('AgNO3', 'NaCl'), PATH_M);
    expect(agcl.turbidity).toBeGreaterThan(0.5);
    expect(hsv(agcl.hex).sat).toBeLessThan(0.06);
    const pbi2 = solutionColour(Solution.mix(makeStock('Pb(NO3)2', { volume_mL: 20, conc_M: 0.05 }), makeStock('KI', { volume_mL: 20, conc_M: 0.1 })), PATH_M);
    expect(pbi2.turbidity).toBeGreaterThan(0.5);
    expect(hsv(pbi2.hex).hue).toBeGreaterThan(40);
    expect(hsv(pbi2.hex).hue).toBeLessThan(65);
    const rust = solutionColour(Solution.mix(makeStock('FeCl3', { volume_mL: 20, conc_M: 0.01 }), makeStock('NaOH', { volume_mL: 20, conc_M: 0.04 })), PATH_M);
    expect(hsv(rust.hex).hue).toBeLessThan(35);
    expect(hsv(rust.hex).sat).toBeGreaterThan(0.4);
    const cu = solutionColour(Solution.mix(makeStock('CuSO4', { volume_mL: 20, conc_M: 0.01 }), makeStock('NaOH', { volume_mL: 20, conc_M: 0.02 })), PATH_M);
    expect(hsv(cu.hex).hue).toBeGreaterThan(190);
    expect(hsv(cu.hex).hue).toBeLessThan(230);
  });

  it('more precipitate is more turbid', () => {
    const t = (c: number) => solutionColour(precipitate('BaCl2', 'Na2SO4', c), PATH_M).turbidity;
    expect(t(1e-3)).toBeGreaterThan(0);
    expect(t(3e-3)).toBeGreaterThan(t(1e-3));
    expect(t(1e-2)).toBeGreaterThan(t(3e-3));
  });

  it('suspended solid settles with the documented time constant and clears the liquid', () => {
    const s = precipitate('AgNO3', 'NaCl');
    const spec = speciate(s);
    const sed = new Sediment();
    sed.update(spec.solids_mol, 0);
    const k = SYSTEM.solidIndex.get('AgCl')!;
    const total = spec.solids_mol[k];
    expect(sed.suspended_mol[k]).toBeCloseTo(total, 15);
    for (let i = 0; i < SETTLING_TIME_S * 60; i++) sed.update(spec.solids_mol, 1 / 60);
    expect(sed.suspended_mol[k] / total).toBeCloseTo(Math.exp(-1), 3);
    expect(sed.suspended_mol[k] + sed.settled_mol[k]).toBeCloseTo(total, 15);
    const cloudy = solutionColour(s, PATH_M, { speciation: spec }).turbidity;
    for (let i = 0; i < 120 * 60; i++) sed.update(spec.solids_mol, 1 / 60);
    const clear = solutionColour(s, PATH_M, { speciation: spec, suspended_mol: sed.suspended_mol }).turbidity;
    expect(clear).toBeLessThan(0.05 * cloudy);
    sed.stir();
    expect(sed.suspended_mol[k]).toBeCloseTo(total, 15);
  });

  it('dissolving precipitate leaves the sediment first from suspension, never negative', () => {
    const sed = new Sediment(10);
    const amounts = new Float64Array(SYSTEM.nSolids);
    amounts[0] = 1e-3;
    sed.update(amounts, 30);
    amounts[0] = 2e-4;
    sed.update(amounts, 0);
    expect(sed.suspended_mol[0]).toBe(0);
    expect(sed.settled_mol[0]).toBeCloseTo(2e-4, 15);
    amounts[0] = 0;
    sed.update(amounts, 1);
    expect(sed.settled_mol[0]).toBe(0);
  });
});
