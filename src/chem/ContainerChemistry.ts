/**
 * The chemistry of one container, as a model object the liquid world can own and step:
 * its Solution (exact moles), its equilibrium (re-solved, warm-started, whenever the
 * contents changed) and its sediment (suspended vs settled precipitate).
 *
 *   add(parcel)      liquid arrives (a drop, a pour, absorbed particles): moles add
 *   take(fraction)   liquid leaves: dissolved species and suspended solid leave in
 *                    proportion; settled solid stays at the bottom
 *   step(dt_s)       re-solve if dirty, then settle the precipitate for dt
 *   colour(path_m)   transmitted colour + turbidity of what is suspended
 *   report(path_m)   the report fields: pH, species_mol_L, solids_mg, ionic_strength, …
 *
 * Units: L, mol, s, m as named. Inputs before step, results after it.
 */
import { speciationColour, speciationColourInto, type ColourResult } from './colour';
import { SYSTEM } from './database';
import { Sediment } from './Sediment';
import { Solution } from './Solution';
import { Speciation } from './Speciation';
import { Speciator } from './Speciator';

export interface ChemReport {
  readonly pH: number;
  /** main species above 1 µM, mol/L */
  readonly species_mol_L: Record<string, number>;
  /** all precipitate (suspended + settled), mg */
  readonly solids_mg: Record<string, number>;
  readonly ionic_strength: number;
  readonly color: string;
  readonly turbidity: number;
  readonly converged: boolean;
  readonly status: string;
}

const { start: SO_START, comp: SO_COMP, coef: SO_COEF } = SYSTEM.solidRows;

export class ContainerChemistry {
  readonly solution: Solution;
  readonly speciation = new Speciation();
  readonly sediment: Sediment;
  private readonly solver = new Speciator();
  private dirty = true;

  constructor(initial: Solution = Solution.empty(), settlingTime_s?: number) {
    this.solution = initial.clone();
    this.sediment = new Sediment(settlingTime_s);
  }

  /** Pour `parcel` (or `fraction` of it, leaving the parcel unchanged) into the container. */
  add(parcel: Solution, fraction = 1): void {
    this.solution.add(parcel, fraction);
    this.dirty = true;
  }

  /** Remove `fraction` of the liquid with what is dissolved and suspended in it. */
  take(fraction: number): Solution {
    this.solve();
    const f = Math.min(1, Math.max(0, fraction));
    const out = new Solution(this.solution.volume_L * f);
    const amounts = this.solution.amounts_mol;
    const settled = this.sediment.settled_mol;
    // mobile = total − settled solid; the taken part is f of the mobile part
    for (let j = 0; j < amounts.length; j++) out.amounts_mol[j] = amounts[j];
    for (let s = 0; s < settled.length; s++) {
      if (!(settled[s] > 0)) continue;
      for (let k = SO_START[s]; k < SO_START[s + 1]; k++) out.amounts_mol[SO_COMP[k]] -= SO_COEF[k] * settled[s];
    }
    for (let j = 0; j < amounts.length; j++) {
      if (j !== SYSTEM.hIndex && out.amounts_mol[j] < 0) out.amounts_mol[j] = 0; // rounding
      out.amounts_mol[j] *= f;
      amounts[j] -= out.amounts_mol[j];
    }
    this.solution.volume_L -= out.volume_L;
    for (let s = 0; s < settled.length; s++) this.sediment.suspended_mol[s] *= 1 - f;
    this.dirty = true;
    return out;
  }

  /** Re-solve now if the contents changed (step() does this for you). */
  solve(): Speciation {
    if (this.dirty) {
      this.solver.solve(this.solution, this.speciation, { warm: this.speciation });
      this.dirty = false;
    }
    return this.speciation;
  }

  /** Advance dt seconds: equilibrium (instant) then settling. */
  step(dt_s: number): void {
    this.solve();
    this.sediment.update(this.speciation.solids_mol, dt_s);
  }

  /** Stirring lifts the sediment back into suspension. */
  stir(): void {
    this.sediment.stir();
  }

  colour(pathLength_m: number): ColourResult {
    return speciationColour(this.solve(), pathLength_m, this.sediment.suspended_mol);
  }

  /** Linear RGB into out[0..2]; returns turbidity. Allocates nothing. */
  colourInto(pathLength_m: number, out: Float64Array | number[]): number {
    return speciationColourInto(this.solve(), pathLength_m, out, this.sediment.suspended_mol);
  }

  report(pathLength_m: number): ChemReport {
    const spec = this.solve();
    const c = this.colour(pathLength_m);
    return {
      pH: spec.pH,
      species_mol_L: spec.mainSpecies(1e-6),
      solids_mg: spec.solidsReport_mg(),
      ionic_strength: spec.ionicStrength_M,
      color: c.hex,
      turbidity: c.turbidity,
      converged: spec.converged,
      status: spec.status,
    };
  }

  /** Replace the contents (and clear the sediment). */
  reset(contents: Solution = Solution.empty()): void {
    this.solution.volume_L = contents.volume_L;
    this.solution.amounts_mol.set(contents.amounts_mol);
    this.sediment.suspended_mol.fill(0);
    this.sediment.settled_mol.fill(0);
    this.speciation.setEmpty('empty', 'reset');
    this.dirty = true;
  }
}
