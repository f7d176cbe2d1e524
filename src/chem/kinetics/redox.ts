// Electron transfer as rate processes (docs/chemistry.md "Redox"). Each
// reaction pairs an oxidant couple with a reductant couple (data/redox-couples.ts); its
// stoichiometry ν over the components follows from the two half-reactions (scaled to a common
// number of electrons n), its equilibrium constant from their potentials,
//     ln K(T) = n F (E°ox − E°red) / (R T)      (E° at 25 °C; their temperature slope neglected),
// and its rate from a simple documented law on the total concentrations (mol/L) of the reactants,
//     r = V · (k + k_cat·[cat] + k_H·a_H+) · Π [A]^a · (1 − Q/K)     (mol of extent per s),
// each k with an Arrhenius factor exp(−Ea/R · (1/T − 1/298.15 K)). Q is the reaction quotient of
// the components' free activities (speciation × γ), so the extent is capped by the equilibrium:
// `headroom` is the extent that would bring Q to K, found by safeguarded Newton with each component's free
// fraction and the proton activity held at their present values; the lab's integrator never moves
// further (src/chem/kinetics/rate-process.ts). Only the forward direction runs (Q > K: rate 0):
// the reverse reactions matter only for Fe³⁺/I⁻ (K ≈ 1e5), and are not modelled.
// Units: mol, mol/L, mol/s, L, K, V, J/mol. Allocation-free after construction; portable math.

import * as pm from '../../liquid/math/portable';
import { debyeHuckelA, debyeHuckelB, lnGammaInto } from '../activity';
import { REDOX_COUPLES, type RedoxCouple } from '../data/redox-couples';
import { SYSTEM } from '../database';
import type { Speciation } from '../speciation';
import type { RateProcess, RateState } from './rate-process';

const NC = SYSTEM.nComp;
/** ln γ of every species at ionic strength gammaI and gammaT °C (activity.ts), shared by all reactions */
const LN_GAMMA = new Float64Array(SYSTEM.nComp + SYSTEM.nSpecies);
let gammaI = Number.NaN;
let gammaT = Number.NaN;
const { start: SP_START, comp: SP_COMP, coef: SP_COEF } = SYSTEM.speciesRows;

export const FARADAY_C_MOL = 96485.33212;
export const R_J_MOL_K = 8.314462618;
const T_REF = 298.15;
/** ln of the floor put on a concentration that reaches 0 (mol/L) */
const LN_FLOOR = -700;
const ROOT_ITER = 60;
/** |ln Q − ln K| at which the headroom's root is taken as found */
const ROOT_TOL = 1e-10;

export interface RedoxRateLaw {
  /** k at 25 °C, in (mol/L)^(1−order) s⁻¹ */
  readonly k25: number;
  /** reaction orders in the total concentrations of these components */
  readonly orders: Readonly<Record<string, number>>;
  /** activation energy of every term, J/mol */
  readonly Ea_J_mol: number;
  /** autocatalysis or catalysis: + k·[component] (its total concentration) */
  readonly catalyst?: { readonly component: string; readonly k25: number };
  /** acid catalysis: + k·a(H+) */
  readonly acid_k25?: number;
  readonly source: string;
}

export interface RedoxReactionSpec {
  readonly id: string;
  readonly oxidant: string;
  readonly reductant: string;
  readonly law: RedoxRateLaw;
  /** components that must be in some primary of the run (default: what it consumes, but H+) */
  readonly requires?: readonly string[];
  /** a gas the reaction frees (it leaves the liquid: the reductant couple's oxidised form, O₂), mol per mol of extent */
  readonly gas?: { readonly id: string; readonly perExtent: number };
}

const coupleById = new Map(REDOX_COUPLES.map((c) => [c.id, c]));
function couple(id: string): RedoxCouple {
  const c = coupleById.get(id);
  if (!c) throw new Error(`redox: unknown couple "${id}"`);
  return c;
}
function gcd(a: number, b: number): number {
  return b === 0 ? a : gcd(b, a % b);
}
function compIndex(id: string, what: string): number {
  const j = SYSTEM.componentIndex.get(id);
  if (j === undefined) throw new Error(`redox ${what}: unknown component "${id}"`);
  return j;
}

/** The stoichiometry (component → mol per mol of extent) and electrons of oxidant + reductant. */
export function combineCouples(ox: RedoxCouple, red: RedoxCouple): { stoich: Record<string, number>; n: number } {
  const n = (ox.n * red.n) / gcd(ox.n, red.n);
  const a = n / ox.n;
  const b = n / red.n;
  const st: Record<string, number> = {};
  const add = (r: Readonly<Record<string, number>>, f: number) => {
    for (const [id, v] of Object.entries(r)) st[id] = (st[id] ?? 0) + f * v;
  };
  add(ox.ox, -a);
  add(ox.red, a);
  add(red.red, -b);
  add(red.ox, b);
  for (const id of Object.keys(st)) if (st[id] === 0) delete st[id];
  return { stoich: st, n };
}

export class RedoxReaction implements RateProcess {
  readonly id: string;
  readonly stoich: Readonly<Record<string, number>>;
  readonly requires?: readonly string[];
  readonly gas?: string;
  readonly gasPerExtent?: number;
  /** electrons transferred per mol of extent */
  readonly n: number;
  /** E°ox − E°red, V */
  readonly dE0_V: number;
  readonly law: RedoxRateLaw;
  // involved components (SYSTEM index) and their ν; the proton apart
  private readonly idx: Int32Array;
  private readonly nu: Float64Array;
  private readonly nuH: number;
  private readonly ordIdx: Int32Array;
  private readonly ord: Float64Array;
  private readonly catIdx: number;
  private readonly monoStart: Int32Array;
  private readonly mono: Int32Array;
  // scratch
  private readonly tot = new Float64Array(8);
  private readonly frac = new Float64Array(8);
  private readonly lnGc = new Float64Array(8);
  private lnAH = 0;
  private V = 0;

  constructor(spec: RedoxReactionSpec) {
    const ox = couple(spec.oxidant);
    const red = couple(spec.reductant);
    const { stoich, n } = combineCouples(ox, red);
    this.id = spec.id;
    this.stoich = stoich;
    this.n = n;
    this.dE0_V = ox.E0_V - red.E0_V;
    this.law = spec.law;
    if (spec.requires) this.requires = spec.requires;
    if (spec.gas) {
      this.gas = spec.gas.id;
      this.gasPerExtent = spec.gas.perExtent;
    }
    const ids = Object.keys(stoich).filter((id) => id !== 'H+');
    if (ids.length > this.tot.length) throw new Error(`redox ${spec.id}: too many components`);
    this.idx = Int32Array.from(ids, (id) => compIndex(id, spec.id));
    this.nu = Float64Array.from(ids, (id) => stoich[id]);
    this.nuH = stoich['H+'] ?? 0;
    const ords = Object.entries(spec.law.orders);
    this.ordIdx = Int32Array.from(ords, ([id]) => compIndex(id, spec.id));
    this.ord = Float64Array.from(ords, ([, o]) => o);
    this.catIdx = spec.law.catalyst ? compIndex(spec.law.catalyst.component, spec.id) : -1;
    // per involved component: the species that hold exactly one of it
    const start = [0];
    const mono: number[] = [];
    for (const j of this.idx) {
      for (let i = 0; i < SYSTEM.nSpecies; i++) {
        for (let k = SP_START[i]; k < SP_START[i + 1]; k++) if (SP_COMP[k] === j && SP_COEF[k] === 1) mono.push(NC + i);
      }
      start.push(mono.length);
    }
    this.monoStart = Int32Array.from(start);
    this.mono = Int32Array.from(mono);
  }

  /** ln K of the reaction as written at T (K). */
  lnK(T_K: number): number {
    return (this.n * FARADAY_C_MOL * this.dE0_V) / (R_J_MOL_K * safeT(T_K));
  }

  /** Arrhenius factor k(T)/k(25 °C). */
  arrhenius(T_K: number): number {
    const T = safeT(T_K);
    return T === T_REF ? 1 : pm.exp((-this.law.Ea_J_mol / R_J_MOL_K) * (1 / T - 1 / T_REF));
  }

  /** Load totals, free fractions and ln γ of the involved components; false when nothing can react. */
  private load(s: RateState): boolean {
    const V = s.volume_L;
    const sp = s.speciation;
    if (!(V > 0) || !(sp.volume_L > 0)) return false;
    this.V = V;
    // γ depends on I and the temperature alone: one shared table, refilled when either changes
    const tC = Number.isFinite(sp.temperature_C) ? sp.temperature_C : 25;
    if (sp.ionicStrength_M !== gammaI || tC !== gammaT) {
      lnGammaInto(sp.ionicStrength_M, SYSTEM.activity, LN_GAMMA, undefined, LN_GAMMA.length, 0, debyeHuckelA(tC), debyeHuckelB(tC));
      gammaI = sp.ionicStrength_M;
      gammaT = tC;
    }
    for (let a = 0; a < this.idx.length; a++) {
      const j = this.idx[a];
      const T = s.totals_mol[j];
      const t = T > 0 && Number.isFinite(T) ? T : 0;
      this.tot[a] = t;
      // present: the speciation's own free share; absent so far (a product): the estimate
      const f = t > 0 ? (sp.species_M[j] * V) / t : this.freeFraction(a, sp);
      this.frac[a] = f > 0 ? Math.min(1, f) : 0;
      this.lnGc[a] = LN_GAMMA[j];
    }
    const h = sp.species_M[SYSTEM.hIndex];
    this.lnAH = (h > 0 ? pm.log(h) : LN_FLOOR) + LN_GAMMA[SYSTEM.hIndex];
    return true;
  }

  /**
   * Free share of an absent component a (a product not formed yet): 1/(1 + Σ_i c_i/c_j) over the
   * species i holding one j, at the speciation's free concentrations of the other components.
   */
  private freeFraction(a: number, sp: Speciation): number {
    const j = this.idx[a];
    const lnG = LN_GAMMA;
    let sum = 0;
    for (let q = this.monoStart[a]; q < this.monoStart[a + 1]; q++) {
      const i = this.mono[q];
      let lr = SYSTEM.speciesLnK[i - NC] + lnG[j] - lnG[i];
      let absent = false;
      for (let k = SP_START[i - NC]; k < SP_START[i - NC + 1]; k++) {
        const m = SP_COMP[k];
        if (m === j) continue;
        const c = sp.species_M[m];
        if (!(c > 0)) {
          absent = true;
          break;
        }
        lr += SP_COEF[k] * (pm.log(c) + lnG[m]);
      }
      if (!absent) sum += lr > 700 ? 1e300 : pm.exp(lr);
    }
    return 1 / (1 + sum);
  }

  /** ln Q − ln K at extent ξ (mol) from the loaded state. */
  private gap(xi: number, lnK: number): number {
    let lnQ = this.nuH * this.lnAH;
    for (let a = 0; a < this.idx.length; a++) {
      const c = (this.frac[a] * (this.tot[a] + this.nu[a] * xi)) / this.V;
      const lnc = c > 0 ? pm.log(c) : LN_FLOOR;
      lnQ += this.nu[a] * (Math.max(lnc, LN_FLOOR) + this.lnGc[a]);
    }
    return lnQ - lnK;
  }

  /** The most extent the consumed components allow (H+ apart), mol. */
  private maxExtent(): number {
    let m = Number.POSITIVE_INFINITY;
    for (let a = 0; a < this.idx.length; a++) {
      if (this.nu[a] < 0) {
        const x = this.tot[a] / -this.nu[a];
        if (x < m) m = x;
      }
    }
    return Number.isFinite(m) ? m : 0;
  }

  rate(s: RateState): number {
    if (!this.load(s)) return 0;
    const g = this.gap(0, this.lnK(s.T_K));
    if (!(g < 0)) return 0;
    const L = this.law;
    const arr = this.arrhenius(s.T_K);
    let k = L.k25;
    if (this.catIdx >= 0 && L.catalyst) {
      const c = s.totals_mol[this.catIdx] / this.V;
      if (c > 0) k += L.catalyst.k25 * c;
    }
    if (L.acid_k25) k += L.acid_k25 * pm.exp(this.lnAH);
    let r = this.V * k * arr;
    for (let a = 0; a < this.ordIdx.length; a++) {
      const c = s.totals_mol[this.ordIdx[a]] / this.V;
      if (!(c > 0)) return 0;
      r *= this.ord[a] === 1 ? c : this.ord[a] === 2 ? c * c : pm.pow(c, this.ord[a]);
    }
    const cap = g < -40 ? 1 : 1 - pm.exp(g);
    r *= cap;
    return r > 0 && Number.isFinite(r) ? r : 0;
  }

  /** A freed gas leaves as bubbles, all of it (O₂ is barely soluble), mol/s of gas. */
  bubbles(s: RateState): number {
    return this.gas ? this.rate(s) * (this.gasPerExtent ?? 1) : 0;
  }

  /** The extent (mol) that brings Q to K at fixed free fractions and proton activity. */
  headroom(s: RateState): number {
    if (!this.load(s)) return 0;
    const lnK = this.lnK(s.T_K);
    let g = this.gap(0, lnK);
    if (!(g < 0)) return 0;
    const hi0 = this.maxExtent();
    if (!(hi0 > 0)) return 0;
    if (this.gap(hi0 * (1 - 1e-15), lnK) < 0) return hi0;
    // safeguarded Newton on the bracket [lo, hi] (g(lo) < 0 < g(hi)): g' = Σ ν²/(T + νξ)
    let lo = 0;
    let hi = hi0;
    let x = 0;
    for (let i = 0; i < ROOT_ITER; i++) {
      const d = this.slope(x);
      let xn = d > 0 ? x - g / d : Number.NaN;
      if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
      const gn = this.gap(xn, lnK);
      if (Math.abs(gn) < ROOT_TOL) return xn;
      if (gn < 0) lo = xn;
      else hi = xn;
      if (hi - lo <= 1e-14 * hi0) break;
      x = xn;
      g = gn;
    }
    return lo;
  }

  /** d(ln Q)/dξ at ξ from the loaded state (the proton held). */
  private slope(xi: number): number {
    let d = 0;
    for (let a = 0; a < this.idx.length; a++) {
      const t = this.tot[a] + this.nu[a] * xi;
      if (t > 0) d += (this.nu[a] * this.nu[a]) / t;
    }
    return d;
  }

}

function safeT(T_K: number): number {
  return T_K > 200 && Number.isFinite(T_K) ? T_K : T_REF;
}

// --- The reactions -----------------------------------------------------------------------------

/**
 * MnO₄⁻ + 5 Fe²⁺ + 8 H⁺ → Mn²⁺ + 5 Fe³⁺ (log K ≈ 62): fast in acid — the permanganate titration.
 * r = k [MnO₄⁻][Fe(II)], k = 1e4 M⁻¹ s⁻¹: a model value, not a measured constant, chosen so that a
 * drop's purple vanishes within a frame while Fe²⁺ is plentiful (0.05 M: 1/500 s) and lingers about
 * a second one drop before the end point (Fe²⁺ ~1e-4 M), as at the bench, where the end point is
 * taken as the first faint pink that persists (Vogel, Quantitative Chemical Analysis, permanganate
 * titrations). Ea 40 kJ/mol (assumed).
 */
export const MNO4_FE2 = new RedoxReaction({
  id: 'mno4-fe2',
  oxidant: 'MnO4-/Mn+2',
  reductant: 'Fe+3/Fe+2',
  law: {
    k25: 1e4,
    orders: { 'MnO4-': 1, 'Fe+2': 1 },
    Ea_J_mol: 40e3,
    source: 'model value (fast; see comment), second order',
  },
});

/**
 * 2 MnO₄⁻ + 5 C₂O₄²⁻ + 16 H⁺ → 2 Mn²⁺ + 10 CO₂ (CO₂ as CO₃²⁻ + 2 H⁺ in the components): slow when
 * cold, needs ~60 °C, autocatalysed by Mn²⁺ (Harris, Quantitative Chemical Analysis, ch. 16;
 * the standardisation of KMnO₄ against sodium oxalate is done at 55–60 °C).
 * r = (k₀ + k₁[Mn²⁺]) [MnO₄⁻][oxalate], k₀ = 0.05 M⁻¹ s⁻¹, k₁ = 2000 M⁻² s⁻¹ at 25 °C, Ea 75 kJ/mol:
 * model values that give the textbook behaviour — at 25 °C the first drop into 0.05 M oxalate
 * takes minutes to fade (1/(k₀·0.05) = 400 s), at 60 °C (×24) about 17 s, and once ~1 mM Mn²⁺ has
 * formed each drop fades forty times faster. Not a mechanism (Kovács et al., J. Phys. Chem. A 109 (2005) 5860).
 */
export const MNO4_OX = new RedoxReaction({
  id: 'mno4-ox',
  oxidant: 'MnO4-/Mn+2',
  reductant: 'CO2/C2O4-2',
  law: {
    k25: 0.05,
    orders: { 'MnO4-': 1, 'C2O4-2': 1 },
    Ea_J_mol: 75e3,
    catalyst: { component: 'Mn+2', k25: 2000 },
    source: 'model values (see comment): slow cold, fast at 60 °C, Mn2+ autocatalysis',
  },
});

/**
 * 2 Fe³⁺ + 2 I⁻ → 2 Fe²⁺ + I₂ (log K ≈ 5.1; the iodine goes on to I₃⁻): third order,
 * −d[Fe³⁺]/dt = k [Fe(III)][I⁻]² (Fudge & Sykes, J. Chem. Soc. 1952, 119), so the extent rate is
 * k/2 ·[Fe(III)][I⁻]²; k/2 = 10 M⁻² s⁻¹ at 25 °C (order of magnitude), Ea 52 kJ/mol (assumed).
 */
export const FE3_I = new RedoxReaction({
  id: 'fe3-i',
  oxidant: 'Fe+3/Fe+2',
  reductant: 'I2/I-',
  law: {
    k25: 10,
    orders: { 'Fe+3': 1, 'I-': 2 },
    Ea_J_mol: 52e3,
    source: 'Fudge & Sykes 1952 rate law, k order of magnitude',
  },
});

/**
 * I₂ + 2 S₂O₃²⁻ → 2 I⁻ + S₄O₆²⁻ (log K ≈ 18): very fast — the iodometric titration.
 * r = k [I₂ total (I₂, I₃⁻, starch–I₃⁻)][S₂O₃²⁻], k = 1e6 M⁻¹ s⁻¹ (the measured I₃⁻ + S₂O₃²⁻ step
 * is faster still, ~1e9, Awtrey & Connick, J. Am. Chem. Soc. 73 (1951) 1341; 1e6 is already
 * instant on a frame's scale). Ea 20 kJ/mol (assumed).
 */
export const I2_S2O3 = new RedoxReaction({
  id: 'i2-s2o3',
  oxidant: 'I2/I-',
  reductant: 'S4O6-2/S2O3-2',
  // the iodine is often made in the glass (Fe³⁺ or H₂O₂ + I⁻): a run with thiosulfate carries it
  requires: ['S2O3-2'],
  law: {
    k25: 1e6,
    orders: { I2: 1, 'S2O3-2': 1 },
    Ea_J_mol: 20e3,
    source: 'fast (Awtrey & Connick 1951), model k 1e6',
  },
});

/**
 * H₂O₂ + 2 I⁻ + 2 H⁺ → I₂ + 2 H₂O (log K ≈ 39): the slow step of the iodine clock,
 * r = (k₁ + k₂ a_H⁺) [H₂O₂][I⁻], k₁ = 0.0115 M⁻¹ s⁻¹, k₂ = 0.175 M⁻² s⁻¹ at 25 °C
 * (Liebhafsky & Mohammad, J. Am. Chem. Soc. 55 (1933) 3977), Ea 56 kJ/mol.
 */
export const H2O2_I = new RedoxReaction({
  id: 'h2o2-i',
  oxidant: 'H2O2/H2O',
  reductant: 'I2/I-',
  law: {
    k25: 0.0115,
    orders: { H2O2: 1, 'I-': 1 },
    Ea_J_mol: 56e3,
    acid_k25: 0.175,
    source: 'Liebhafsky & Mohammad 1933',
  },
});

/**
 * 2 MnO₄⁻ + 5 H₂O₂ + 6 H⁺ → 2 Mn²⁺ + 5 O₂ + 8 H₂O (log K ≈ 137): the permanganate assay of
 * hydrogen peroxide, self-indicating, the O₂ fizzing off. Autocatalysed by Mn²⁺ like the oxalate
 * reaction: r = (k₀ + k₁[Mn²⁺]) [MnO₄⁻][H₂O₂], k₀ = 2 M⁻¹ s⁻¹, k₁ = 2e4 M⁻² s⁻¹, Ea 50 kJ/mol:
 * model values that give what the bench shows — the first drops into 0.1 M H₂O₂ take several
 * seconds to fade, once ~1 mM Mn²⁺ has formed each fades within half a second, at room
 * temperature (Vogel, Quantitative Chemical Analysis, "hydrogen peroxide by permanganate").
 */
export const MNO4_H2O2 = new RedoxReaction({
  id: 'mno4-h2o2',
  oxidant: 'MnO4-/Mn+2',
  reductant: 'O2/H2O2',
  gas: { id: 'O2', perExtent: 5 },
  law: {
    k25: 2,
    orders: { 'MnO4-': 1, H2O2: 1 },
    Ea_J_mol: 50e3,
    catalyst: { component: 'Mn+2', k25: 2e4 },
    source: 'model values (see comment): an induction, then Mn2+ autocatalysis',
  },
});

export const REDOX_PROCESSES: readonly RedoxReaction[] = [MNO4_FE2, MNO4_OX, FE3_I, I2_S2O3, H2O2_I, MNO4_H2O2];
