// The volumetric pipette: the `pipette` action fills it to its mark in one glass and
// delivers it into another; what arrives is the nominal volume within the class-A tolerance
// (±0.02 mL at 10 mL, ±0.03 mL at 25 mL: ISO 648), the tip's residue stays in the pipette, and
// volume and moles are conserved. A volume other than the pipette's nominal is refused.
import { describe, expect, it } from 'vitest';
import { ExperimentError, parseExperimentValue } from '../../src/experiment';
import { runOf } from '../lab/helpers';

const bench = (preset: 'pipette-10' | 'pipette-25', volume_mL: number) => ({
  containers: [
    { id: 'stock', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'NaCl', conc_M: 0.1, volume_mL: 80 } },
    { id: 'flask', preset: 'vol-flask-100', position_mm: [140, 0, 0] },
    { id: 'pip', preset, position_mm: [-120, 0, 60] },
  ],
  actions: [{ at_s: 0.5, pipette: { from: 'stock', into: 'flask', volume_mL } }],
});

describe('volumetric pipette', () => {
  for (const [preset, nominal, tol] of [['pipette-10', 10, 0.02], ['pipette-25', 25, 0.03]] as const) {
    it(`${preset} delivers ${nominal} mL within ±${tol} mL; the residue stays; volume and moles conserved`, () => {
      const run = runOf(bench(preset, nominal));
      run.runUntil(run.untilS);
      const r = run.report();
      expect(Math.abs(r.containers.flask.volume_mL - nominal)).toBeLessThanOrEqual(tol);
      // the residue (about 1 % of the nominal) is left in the pipette, the stock lost what the pipette drew
      // (and the film its falling level left on its wall, docs/model.md "The inner film")
      expect(r.containers.pip.volume_mL).toBeGreaterThan(0.005 * nominal);
      expect(r.containers.pip.volume_mL).toBeLessThan(0.02 * nominal);
      expect(80 - r.containers.stock.volume_mL - r.containers.stock.inner_film_mL).toBeCloseTo(r.containers.flask.volume_mL + r.containers.pip.volume_mL, 9);
      expect(r.totals.in_flight_mL).toBe(0);
      expect(Math.abs(run.world.totals().drift)).toBeLessThan(1e-15);
      const na = (r.containers.flask.species_mol_L['Na+'] ?? 0) * r.containers.flask.volume_mL;
      expect(na).toBeCloseTo(0.1 * r.containers.flask.volume_mL, 9);
    });
  }

  it('a volume other than the nominal is refused, naming the field', () => {
    let err: unknown;
    try {
      parseExperimentValue(bench('pipette-10', 12), 'p.json');
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(ExperimentError);
    expect((err as Error).message).toContain('p.json: actions[0].pipette.volume_mL: no volumetric pipette of 12 mL on the bench (have "pip" 10 mL)');
  });
});
