// Gases leaving a liquid (docs/kinetics.md): dissolved CO₂ (the H2CO3 species,
// CO₂(aq) + H₂CO₃) and free NH₃ above their Henry's-law solubility leave as RateProcesses.
// Henry's law c = H·p with H(T) = H°·exp(B·(1/T − 1/298.15 K)), H° and B from Sander's compilation
// (R. Sander, "Compilation of Henry's law constants (version 4.0) for water as solvent", Atmos.
// Chem. Phys. 15, 4399–4981, 2015). Two routes out, both first order in the excess:
//  - bubbles: above the solubility against the gas at one atmosphere (c_b = H·p°), bubbles nucleate
//    on the glass and grow: the excess leaves at k_b·V·(c − c_b), k_b = 1/TAU_BUBBLE_S;
//  - the surface: to the room's air (partial pressure p_air) through the two films,
//    K_L·A·(c − H·p_air) with 1/K_L = 1/k_l + H·R·T/k_g (liquid film k_l, air film k_g; the air
//    film limits a very soluble gas like NH₃, the liquid film CO₂).
// A process's headroom is rate/k_eff (the extent its linearised law would still take), so the
// lab's integrator (exponential relaxation) follows the closed form exactly while one route holds.
// Units: mol, mol/L, mol/s, Pa, K, m, m², s.

import * as pm from '../../liquid/math/portable';
import { SYSTEM } from '../database';
import type { RateProcess, RateState } from './rate-process';

export interface HenryData {
  /** gas id, as in the report's gas_mol */
  readonly gas: string;
  /** the dissolved species (SYSTEM species id) that leaves */
  readonly species: string;
  /** H° at 298.15 K, mol m⁻³ Pa⁻¹ (Sander 2015, H^cp) */
  readonly Hcp: number;
  /** d ln H / d(1/T), K (Sander 2015) */
  readonly B_K: number;
  /** the gas's partial pressure in the room's air, Pa */
  readonly pAir_Pa: number;
  /** its odour threshold as a partial pressure over the liquid, Pa (null: odourless) */
  readonly smell_Pa: number | null;
  /** what a learner smells above the threshold ('' when odourless) */
  readonly smell: string;
  readonly source: string;
}

/** Henry's-law constants (Sander 2015, Table 6, the recommended value of each). */
export const HENRY: readonly HenryData[] = [
  // 420 ppm of 101 325 Pa; odourless
  { gas: 'CO2', species: 'H2CO3', Hcp: 3.3e-4, B_K: 2400, pAir_Pa: 42.6, smell_Pa: null, smell: '', source: 'Sander 2015: carbon dioxide, Hcp 3.3e-4 mol/(m³ Pa), 2400 K' },
  // no ammonia in the room; odour threshold about 5 ppm (0.5 Pa), NIOSH/AIHA odour threshold range 1–50 ppm
  { gas: 'NH3', species: 'NH3', Hcp: 5.9e-1, B_K: 4200, pAir_Pa: 0, smell_Pa: 0.5, smell: 'ammonia (pungent)', source: 'Sander 2015: ammonia, Hcp 5.9e-1 mol/(m³ Pa), 4200 K' },
];

/** the gases a liquid can release (the report's gas_mol keys) */
export const GAS_IDS: readonly string[] = HENRY.map((h) => h.gas);

/** one standard atmosphere, Pa: the pressure of the gas in a bubble */
export const P_ATM = 101325;
export const R_GAS = 8.314462618;
/** bubble nucleation and growth: time constant of the excess above c_b, s (a model choice: a fizzing carbonate + acid in a beaker settles in seconds) */
export const TAU_BUBBLE_S = 3;
/** liquid-film mass-transfer coefficient of a still lab surface, m/s (Liss & Slater 1974, order 2e-5 for calm water) */
export const K_LIQUID_FILM = 2e-5;
/** air-film mass-transfer coefficient over a still beaker, m/s (D_air/δ ≈ 2e-5 m²/s / 4 mm) */
export const K_AIR_FILM = 5e-3;

/** Henry's constant of `h` at temperature T_K, mol m⁻³ Pa⁻¹. */
export function henryConstant(h: HenryData, T_K: number): number {
  const T = T_K > 200 && Number.isFinite(T_K) ? T_K : 298.15;
  return h.Hcp * pm.exp(h.B_K * (1 / T - 1 / 298.15));
}

/** A gas leaving by bubbles (above its one-atmosphere solubility) and through the surface. */
export class Degassing implements RateProcess {
  readonly id: string;
  readonly gas: string;
  readonly stoich: Readonly<Record<string, number>>;
  private readonly si: number;
  /** scratch of law(): k_eff, 1/s, and the bubble part, mol/s */
  private k = 0;
  private b = 0;

  constructor(
    readonly henry: HenryData,
    stoich: Readonly<Record<string, number>>,
  ) {
    this.id = `${henry.gas.toLowerCase()}-degas`;
    this.gas = henry.gas;
    this.stoich = stoich;
    const i = SYSTEM.speciesIndex.get(henry.species);
    if (i === undefined) throw new Error(`gases: no species ${henry.species}`);
    this.si = i;
  }

  /** dissolved gas, mol/L */
  dissolved(s: RateState): number {
    const c = s.speciation.species_M[this.si];
    return c > 0 && Number.isFinite(c) ? c : 0;
  }

  /** solubility against the gas at partial pressure p_Pa, mol/L */
  solubility(T_K: number, p_Pa = P_ATM): number {
    return henryConstant(this.henry, T_K) * p_Pa * 1e-3;
  }

  /** overall surface mass-transfer coefficient, m/s (two films in series) */
  surfaceK(T_K: number): number {
    const Hcc = henryConstant(this.henry, T_K) * R_GAS * T_K;
    return 1 / (1 / K_LIQUID_FILM + Hcc / K_AIR_FILM);
  }

  /** k_eff (1/s) and the bubble part (mol/s) of the law at s, into this.k / this.b; returns the rate, mol/s */
  private law(s: RateState): number {
    this.k = 0;
    this.b = 0;
    const V = s.volume_L;
    if (!(V > 0)) return 0;
    const c = this.dissolved(s);
    const cb = this.solubility(s.T_K);
    const ca = this.solubility(s.T_K, this.henry.pAir_Pa);
    let r = 0;
    if (c > cb) {
      this.b = (V * (c - cb)) / TAU_BUBBLE_S;
      r += this.b;
      this.k += 1 / TAU_BUBBLE_S;
    }
    if (c > ca && s.surfaceArea_m2 > 0) {
      const ks = (this.surfaceK(s.T_K) * s.surfaceArea_m2) / (V * 1e-3);
      r += ks * V * (c - ca);
      this.k += ks;
    }
    return r;
  }

  rate(s: RateState): number {
    return this.law(s);
  }

  /** rate/k_eff: the extent the linearised law would still take before it stops. */
  headroom(s: RateState): number {
    const r = this.law(s);
    return this.k > 0 ? r / this.k : 0;
  }

  /** the part of the rate that leaves as bubbles, mol/s */
  bubbles(s: RateState): number {
    this.law(s);
    return this.b;
  }

  /** partial pressure of the gas over the liquid (Henry), Pa */
  vapourPressure(s: RateState): number {
    return (this.dissolved(s) * 1e3) / henryConstant(this.henry, s.T_K);
  }
}

/** CO₂(aq) = CO3-2 + 2 H+ (relative to water): one mol of extent takes one CO₃²⁻ and two H⁺. */
export const CO2_DEGAS = new Degassing(HENRY[0], { 'CO3-2': -1, 'H+': -2 });
/** NH₃(aq) leaves as NH₃. */
export const NH3_DEGAS = new Degassing(HENRY[1], { NH3: -1 });

export const GAS_PROCESSES: readonly Degassing[] = [CO2_DEGAS, NH3_DEGAS];
