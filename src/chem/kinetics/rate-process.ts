// Slow processes of a liquid (docs/kinetics.md): a reaction or a gas leaving, whose
// progress is an *extent* ξ (mol) carried as one tracer channel of the liquid, so that a
// container's component totals are Σ_j V_j·c_j + Σ_r ξ_r·ν_r (src/lab/primaries.ts). Each process
// says what one mole of extent does to the components (ν, `stoich`) and how fast it goes now
// (`rate`, mol of extent per second, from the container's last equilibrium solve). The lab's
// chemistry step integrates them (src/lab/rate-integrator.ts: exponential relaxation over the
// step, so a fast process never overshoots its equilibrium or takes more than is present).
// Pure TypeScript, no DOM. Units: mol, mol/s, L, K, m².

import type { Speciation } from '../speciation';

/** What a rate law may read about one container's liquid. */
export interface RateState {
  /** the container's last equilibrium solve (species in mol/L, SYSTEM order) */
  readonly speciation: Speciation;
  /** liquid volume, L */
  readonly volume_L: number;
  /** liquid temperature, K */
  readonly T_K: number;
  /** free surface area of the liquid (its surface to the air, or a solid's wetted area), m² */
  readonly surfaceArea_m2: number;
  /** component totals now, mol (SYSTEM.componentIds order) */
  readonly totals_mol: Float64Array;
  /** the wetted area of the solids of this kind in the liquid, m² (a surface reaction's area; absent or 0: none) */
  solidArea_m2?(kind: string): number;
  /** the material of those solids, mol */
  solidMol?(kind: string): number;
}

/**
 * A phase outside the liquid that a process makes or takes, for its heat (thermo.extentHeat):
 * mol per mol of extent (positive: made outside, as a gas leaving or a metal plated; negative:
 * taken from outside, as a solid dissolving), its ΔH°f and its oxygen atoms.
 */
export interface OutsideTerm {
  readonly id: string;
  readonly nu: number;
  readonly dHf_kJ: number;
  readonly oxygen: number;
}

export interface RateProcess {
  /** 'co2-degas', 'mno4-fe2', … (unique; names the tracer channel) */
  readonly id: string;
  /** component id → Δmol per mol of extent (negative: consumed) */
  readonly stoich: Readonly<Record<string, number>>;
  /** set when the extent leaves the liquid as this gas ('CO2', 'NH3', 'H2'): its own account */
  readonly gas?: string;
  /** mol of that gas per mol of extent (default 1; MnO₄⁻ + H₂O₂ frees 5 O₂ per 2 MnO₄⁻) */
  readonly gasPerExtent?: number;
  /** a surface reaction: the solid kind whose material one mol of extent consumes */
  readonly solid?: string;
  /** and the metal it plates on that solid, kg per mol of extent */
  readonly depositKgPerMol?: number;
  /** phases outside the liquid, other than the gas, that the extent makes or takes (their heat) */
  readonly outside?: readonly OutsideTerm[];
  /** extent rate, mol/s (≥ 0 for gases; a gas that dissolves back arrives by `gas_to`, not here) */
  rate(s: RateState): number;
  /**
   * Optional: the extent (mol) that would bring the process to its own equilibrium if nothing
   * re-supplied it (for a gas: (c − c_sat)·V). The integrator never moves further than this,
   * nor further than the consumed components present allow; without it only the latter limits.
   */
  headroom?(s: RateState): number;
  /** Optional: the part of the rate that leaves as bubbles through the liquid, mol/s (drawn; lifts the surface). */
  bubbles?(s: RateState): number;
  /**
   * Optional: components that must be present in some primary of the run for the process to need
   * a channel (default: every component it consumes, except the proton component H+).
   */
  readonly requires?: readonly string[];
}

/** The components a process needs present for a channel (its `requires`, else what it consumes but H+). */
export function requiredComponents(p: RateProcess): readonly string[] {
  if (p.requires) return p.requires;
  return Object.keys(p.stoich).filter((id) => id !== 'H+' && p.stoich[id] < 0);
}
