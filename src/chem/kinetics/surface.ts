// Reactions at the surface of a solid in the liquid (docs/kinetics.md
// "Surface reactions"): a marble chip dissolving in acid and fizzing CO₂, a zinc granule or an
// iron nail in acid giving H₂, and zinc or iron taking copper out of a Cu²⁺ solution
// (displacement, the copper plated on the metal). One mol of extent consumes one mol
// of the solid's material (the lab takes it from the bodies of that kind in the glass, shared by
// wetted area: src/liquid/solids/solids.ts consume) and changes the liquid's components by ν.
// The rate is proportional to the wetted area A (m²) of the solid in the glass:
//     r = A · k(T) · a_H+^m · Π [X]^o          (mol of extent per s)
// with k in mol m⁻² s⁻¹ per unit of the concentration terms, [X] total concentrations (mol/L)
// and an Arrhenius factor exp(−Ea/R·(1/T − 1/298.15 K)). The extent is capped by the material
// left and, for an acid attack, by the free acid the dissolution neutralises (h·V/ν_H: the
// integrator re-solves as the acid is used, so a buffer's reserve comes in as it dissociates).
// Pure TypeScript, no DOM. Units: mol, m², mol/L, K, J/mol.

import * as pm from '../../liquid/math/portable';
import { SYSTEM } from '../database';
import type { OutsideTerm, RateProcess, RateState } from './rate-process';

const R_J_MOL_K = 8.314462618;
const T_REF = 298.15;

export interface SurfaceLaw {
  /** at 25 °C, mol m⁻² s⁻¹ per (mol/L)^(m + Σo) */
  readonly k25: number;
  /** order in the proton's activity a_H+ = 10^−pH (0 or absent: none) */
  readonly acidOrder?: number;
  /** orders in the total concentrations (mol/L) of these components */
  readonly orders?: Readonly<Record<string, number>>;
  readonly Ea_J_mol: number;
  readonly source: string;
}

export interface SurfaceReactionSpec {
  readonly id: string;
  /** the solid kind whose material one mol of extent consumes ('marble', 'zinc') */
  readonly solid: string;
  /** the solid's ΔH°f (kJ/mol) and oxygen atoms: its enthalpy enters the liquid as it reacts */
  readonly solidDHf_kJ: number;
  readonly solidOxygen: number;
  /** component → Δmol in the liquid per mol of extent */
  readonly stoich: Readonly<Record<string, number>>;
  /** a gas that leaves the liquid, 1 mol per mol of extent */
  readonly gas?: string;
  /** a metal plated on the solid's surface, 1 mol per mol of extent: its id and molar mass (kg/mol) */
  readonly deposit?: { readonly id: string; readonly molar_kg_mol: number };
  /** H⁺ the dissolution neutralises per mol (caps the extent at the free acid); absent: no cap */
  readonly acidPerMol?: number;
  readonly law: SurfaceLaw;
  /** components that must be in some primary of the run (default: none — the solid's presence is the condition) */
  readonly requires?: readonly string[];
}

export class SurfaceReaction implements RateProcess {
  readonly id: string;
  readonly solid: string;
  readonly stoich: Readonly<Record<string, number>>;
  readonly gas?: string;
  readonly requires: readonly string[];
  readonly outside: readonly OutsideTerm[];
  /** kg of metal plated per mol of extent (0: none) */
  readonly depositKgPerMol: number;
  readonly law: SurfaceLaw;
  private readonly acidPerMol: number;
  private readonly ordIdx: Int32Array;
  private readonly ord: Float64Array;

  constructor(spec: SurfaceReactionSpec) {
    this.id = spec.id;
    this.solid = spec.solid;
    this.stoich = spec.stoich;
    if (spec.gas) this.gas = spec.gas;
    this.requires = spec.requires ?? [];
    this.law = spec.law;
    this.acidPerMol = spec.acidPerMol ?? 0;
    this.depositKgPerMol = spec.deposit?.molar_kg_mol ?? 0;
    const out: OutsideTerm[] = [{ id: `${spec.solid}(s)`, nu: -1, dHf_kJ: spec.solidDHf_kJ, oxygen: spec.solidOxygen }];
    if (spec.deposit) out.push({ id: `${spec.deposit.id}(s)`, nu: 1, dHf_kJ: 0, oxygen: 0 });
    this.outside = out;
    const ords = Object.entries(spec.law.orders ?? {});
    this.ordIdx = Int32Array.from(ords, ([id]) => {
      const j = SYSTEM.componentIndex.get(id);
      if (j === undefined) throw new Error(`surface ${spec.id}: unknown component "${id}"`);
      return j;
    });
    this.ord = Float64Array.from(ords, ([, o]) => o);
  }

  /** Arrhenius factor k(T)/k(25 °C). */
  arrhenius(T_K: number): number {
    const T = T_K > 200 && Number.isFinite(T_K) ? T_K : T_REF;
    return T === T_REF ? 1 : pm.exp((-this.law.Ea_J_mol / R_J_MOL_K) * (1 / T - 1 / T_REF));
  }

  rate(s: RateState): number {
    const A = s.solidArea_m2?.(this.solid) ?? 0;
    const V = s.volume_L;
    if (!(A > 0) || !(V > 0) || !((s.solidMol?.(this.solid) ?? 0) > 0)) return 0;
    let r = A * this.law.k25 * this.arrhenius(s.T_K);
    const m = this.law.acidOrder ?? 0;
    if (m > 0) {
      const pH = s.speciation.pH;
      if (!Number.isFinite(pH)) return 0;
      r *= pm.exp(-m * pH * Math.LN10);
    }
    for (let a = 0; a < this.ordIdx.length; a++) {
      const c = s.totals_mol[this.ordIdx[a]] / V;
      if (!(c > 0)) return 0;
      r *= this.ord[a] === 1 ? c : pm.pow(c, this.ord[a]);
    }
    return r > 0 && Number.isFinite(r) ? r : 0;
  }

  /** The material left; for an acid attack no more than the free acid neutralises. */
  headroom(s: RateState): number {
    let h = s.solidMol?.(this.solid) ?? 0;
    if (this.acidPerMol > 0) {
      const hFree = s.speciation.species_M[SYSTEM.hIndex] * s.volume_L;
      h = Math.min(h, hFree > 0 ? hFree / this.acidPerMol : 0);
    }
    return h > 0 && Number.isFinite(h) ? h : 0;
  }

  /** Gas leaving as bubbles from the solid's surface: all of it. */
  bubbles(s: RateState): number {
    return this.gas ? this.rate(s) : 0;
  }
}

/**
 * CaCO₃(s) + 2 H⁺ → Ca²⁺ + CO₂(g) + H₂O: the H⁺ term of Plummer, Wigley & Parkhurst
 * (Am. J. Sci. 278 (1978) 179), log k₁ = 0.198 − 444/T (cm s⁻¹ = mmol cm⁻² s⁻¹ per mmol cm⁻³):
 * k₁ = 0.051 cm/s at 25 °C, i.e. 0.51 mol m⁻² s⁻¹ per mol/L of a_H+, first order; its
 * temperature law is an activation energy of 444·R·ln 10 = 8.5 kJ/mol (the attack is limited by
 * the acid's diffusion to the surface). A 10 mm chip in 1 M HCl fizzes ≈ 3 mL of CO₂ a second at
 * first. The CO₂ nucleates on the chip and leaves as bubbles from its surface (what a learner
 * sees at once), so the extent releases it as a gas; what a delivery tube leads into limewater
 * dissolves there by the CO₂ degassing run backwards (gases.ts). The water (k₃) and
 * carbonic-acid (k₂) terms, which matter only near neutral, are left out: a chip in water does
 * not dissolve here.
 */
export const MARBLE_ACID = new SurfaceReaction({
  id: 'marble-acid',
  solid: 'marble',
  solidDHf_kJ: -1206.92,
  solidOxygen: 3,
  stoich: { 'Ca+2': 1, 'H+': -2 },
  gas: 'CO2',
  acidPerMol: 2,
  law: { k25: 0.51, acidOrder: 1, Ea_J_mol: 8.5e3, source: 'Plummer, Wigley & Parkhurst 1978, k1 term' },
});

/**
 * Zn(s) + 2 H⁺ → Zn²⁺ + H₂(g): r = k·A·a_H+, k = 0.02 mol m⁻² s⁻¹ per mol/L at 25 °C — a model
 * value fitted to the classroom rate (about 1 g of granulated zinc, ≈ 3 cm², in 1 M HCl gives
 * ≈ 0.2 mL of H₂ a second; pure zinc is slow because of hydrogen's overpotential on it), Ea
 * 40 kJ/mol (assumed; the rate roughly doubles per 15 K, as the practical shows).
 */
export const ZINC_ACID = metalInAcid('zinc-acid', 'zinc', 'Zn+2', 0.02, 40e3, 'model value from the classroom rate (see comment)');

/** M(s) + 2 H⁺ → M²⁺ + H₂(g) on the metal's wetted area: r = k·A·a_H+, capped by the free acid. */
function metalInAcid(id: string, metal: string, ion: string, k25: number, Ea_J_mol: number, source: string): SurfaceReaction {
  return new SurfaceReaction({
    id,
    solid: metal,
    solidDHf_kJ: 0,
    solidOxygen: 0,
    stoich: { [ion]: 1, 'H+': -2 },
    gas: 'H2',
    acidPerMol: 2,
    law: { k25, acidOrder: 1, Ea_J_mol, source },
  });
}

/**
 * M(s) + Cu²⁺ → M²⁺ + Cu(s), the copper plated on the metal (zinc: E° 1.10 V, iron: 0.79 V, both
 * complete). Limited by the transport of Cu²⁺ to the surface: r = k_m·A·[Cu(II)] with the
 * mass-transfer coefficient of an unstirred glass, k_m ≈ 1e-5 m/s (natural convection at a small
 * body, Levich, Physicochemical Hydrodynamics, 1962), i.e. 0.01 mol m⁻² s⁻¹ per mol/L; Ea
 * 18 kJ/mol (diffusion). A zinc granule in 50 mL of 0.5 M CuSO₄ takes the blue out over about an
 * hour, and browns within seconds; an iron nail in 0.5 M CuSO₄ is coppered within a minute.
 */
function copperDisplacement(id: string, metal: string, ion: string): SurfaceReaction {
  return new SurfaceReaction({
    id,
    solid: metal,
    solidDHf_kJ: 0,
    solidOxygen: 0,
    stoich: { 'Cu+2': -1, [ion]: 1 },
    deposit: { id: 'Cu', molar_kg_mol: 0.063546 },
    requires: ['Cu+2'],
    law: { k25: 0.01, orders: { 'Cu+2': 1 }, Ea_J_mol: 18e3, source: 'mass transfer, k_m 1e-5 m/s (see comment)' },
  });
}

export const ZINC_COPPER = copperDisplacement('zinc-copper', 'zinc', 'Zn+2');
export const IRON_COPPER = copperDisplacement('iron-copper', 'iron', 'Fe+2');

/**
 * Fe(s) + 2 H⁺ → Fe²⁺ + H₂(g): an iron nail in dilute acid, a slow stream of small bubbles and a
 * pale green solution. r = k·A·a_H+, k = 0.005 mol m⁻² s⁻¹ per mol/L at 25 °C — a model value, a
 * quarter of zinc's (iron is the less reactive metal: a nail in 1 M HCl fizzes gently), Ea 50 kJ/mol
 * (assumed). The Fe²⁺ is not oxidised further by the air here.
 */
export const IRON_ACID = metalInAcid('iron-acid', 'iron', 'Fe+2', 0.005, 50e3, 'model value, a quarter of zinc (see comment)');

export const SURFACE_PROCESSES: readonly SurfaceReaction[] = [MARBLE_ACID, ZINC_ACID, ZINC_COPPER, IRON_ACID, IRON_COPPER];
