// One container's chemistry over time: drops, settling, pouring off, stirring.
import { describe, expect, it } from 'vitest';
import { ContainerChemistry, SYSTEM, makeStock } from '../../src/chem';

describe('ContainerChemistry', () => {
  it('re-solves when a drop lands and reports the issue fields', () => {
    const box = new ContainerChemistry(makeStock('HCl', { volume_mL: 25, conc_M: 0.1 }));
    box.step(1 / 60);
    expect(box.report(0.05).pH).toBeCloseTo(1.1, 1);
    for (let i = 0; i < 30; i++) box.add(makeStock('NaOH', { volume_mL: 1, conc_M: 0.1 }));
    box.step(1 / 60);
    const r = box.report(0.05);
    expect(r.pH).toBeGreaterThan(11);
    expect(r.converged).toBe(true);
    expect(r.species_mol_L['Na+']).toBeCloseTo(0.003 / 0.055, 6);
    expect(r.color).toBe('#ffffff');
    expect(Object.keys(r)).toEqual(['pH', 'species_mol_L', 'solids_mg', 'ionic_strength', 'color', 'turbidity', 'converged', 'status']);
  });

  it('a precipitate clouds the liquid, settles in tens of seconds, and stays behind when the liquid is poured off', () => {
    const box = new ContainerChemistry(makeStock('AgNO3', { volume_mL: 20, conc_M: 0.01 }));
    box.add(makeStock('NaCl', { volume_mL: 20, conc_M: 0.01 }));
    box.step(0);
    const cloudy = box.colour(0.05).turbidity;
    expect(cloudy).toBeGreaterThan(0.5);
    for (let t = 0; t < 120 * 60; t++) box.step(1 / 60);
    expect(box.colour(0.05).turbidity).toBeLessThan(0.05 * cloudy);
    const ag = SYSTEM.componentIndex.get('Ag+')!;
    const before = box.solution.amounts_mol[ag];
    const poured = box.take(0.9);
    box.step(0);
    // almost no silver leaves: it is in the settled AgCl
    expect(poured.amounts_mol[ag]).toBeLessThan(0.01 * before);
    expect(poured.amounts_mol[ag] + box.solution.amounts_mol[ag]).toBeCloseTo(before, 15);
    expect(box.speciation.solid_mg('AgCl')).toBeGreaterThan(25);
    box.stir();
    expect(box.colour(0.05).turbidity).toBeGreaterThan(0.5);
  });

  it('reset empties the container to a defined state', () => {
    const box = new ContainerChemistry(makeStock('CuSO4', { volume_mL: 10 }));
    box.step(0);
    box.reset();
    box.step(0);
    expect(box.speciation.status).toBe('empty');
    expect(box.report(0.05).pH).toBe(7);
  });
});
