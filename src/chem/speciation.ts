/**
 * The result of an equilibrium solve, as a reusable object of preallocated typed
 * arrays (so a container can re-solve every frame without garbage). Units: species
 * and ionic strength in mol/L, solids in mol and mg, saturation indices in log10
 * units (SI = log IAP/Ksp; SI_FLOOR when a solid's ions are absent).
 */
import { SYSTEM } from './database';

export type SolveStatus =
  | 'ok'
  | 'empty'
  | 'max-iterations'
  | 'singular'
  | 'invalid-input'
  | 'temperature-not-implemented';

/** SI reported for a solid one of whose components is absent (finite, never NaN). */
export const SI_FLOOR = -99;
/** ln of the concentration reported for an absent component (finite). */
export const LN_ABSENT = -745;

export class Speciation {
  status: SolveStatus = 'empty';
  converged = true;
  iterations = 0;
  message = 'empty container';
  volume_L = 0;
  /** −log10 of the activity of H+. 7 for an empty container (defined, neutral). */
  pH = 7;
  ionicStrength_M = 0;
  /** the temperature it was solved at, °C */
  temperature_C = 25;
  /** chemical enthalpy: the heat its species and solids took up forming from the free components and water, J (thermo.ts) */
  enthalpy_J = 0;
  /** Concentration of every species (SYSTEM.speciesIds order), mol/L. */
  readonly species_M = new Float64Array(SYSTEM.nComp + SYSTEM.nSpecies);
  /** Precipitated amount of each solid (SYSTEM.solidIds order), mol. */
  readonly solids_mol = new Float64Array(SYSTEM.nSolids);
  readonly solids_mg = new Float64Array(SYSTEM.nSolids);
  readonly saturationIndex = new Float64Array(SYSTEM.nSolids);
  /** ln free concentration of each component (warm start), LN_ABSENT when absent. */
  readonly lnFree = new Float64Array(SYSTEM.nComp).fill(LN_ABSENT);

  /** Concentration of a species by id (mol/L); throws on an unknown id. */
  concentration(speciesId: string): number {
    const i = SYSTEM.speciesIndex.get(speciesId);
    if (i === undefined) throw new Error(`Unknown species "${speciesId}"`);
    return this.species_M[i];
  }

  /** Precipitated mass of a solid by id (mg). */
  solid_mg(solidId: string): number {
    const i = SYSTEM.solidIndex.get(solidId);
    if (i === undefined) throw new Error(`Unknown solid "${solidId}"`);
    return this.solids_mg[i];
  }

  /** Saturation index of a solid by id (log10 units). */
  si(solidId: string): number {
    const i = SYSTEM.solidIndex.get(solidId);
    if (i === undefined) throw new Error(`Unknown solid "${solidId}"`);
    return this.saturationIndex[i];
  }

  /** The species above `min_M`, largest first (for reports). Allocates; not for hot loops. */
  mainSpecies(min_M = 1e-6): Record<string, number> {
    const order = [...this.species_M.keys()].filter((i) => this.species_M[i] >= min_M);
    order.sort((a, b) => this.species_M[b] - this.species_M[a]);
    const out: Record<string, number> = {};
    for (const i of order) out[SYSTEM.speciesIds[i]] = this.species_M[i];
    return out;
  }

  /** Solids present (mg), for reports. Allocates. */
  solidsReport_mg(): Record<string, number> {
    const out: Record<string, number> = {};
    this.solids_mg.forEach((mg, i) => {
      if (mg > 0) out[SYSTEM.solidIds[i]] = mg;
    });
    return out;
  }

  /** Reset to the defined result for an empty container. */
  setEmpty(status: SolveStatus, message: string): void {
    this.status = status;
    this.converged = status === 'empty';
    this.iterations = 0;
    this.message = message;
    this.volume_L = 0;
    this.pH = 7;
    this.ionicStrength_M = 0;
    this.enthalpy_J = 0;
    this.species_M.fill(0);
    this.solids_mol.fill(0);
    this.solids_mg.fill(0);
    this.saturationIndex.fill(SI_FLOOR);
    this.lnFree.fill(LN_ABSENT);
  }
}
