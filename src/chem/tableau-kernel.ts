/**
 * The numerical kernels of the tableau solver, over preallocated typed arrays: species
 * concentrations from the free-component unknowns, ionic strength, scaled mass-balance and
 * saturation residuals, the row-scaled Jacobian, and positive-continued-fraction sweeps.
 * speciator.ts drives them (Newton, active set, ionic-strength loop). Units: mol/L; ln c.
 * No allocation after construction.
 */
import { debyeHuckelA, debyeHuckelB, lnGammaInto } from './activity';
import { SYSTEM } from './database';
import { lnKAt } from './thermo';

const NC = SYSTEM.nComp;
const NS = SYSTEM.nSpecies;
const NP = SYSTEM.nSolids;
const ACTIVITY = SYSTEM.activity;
export const LNC_MAX = 25; // cap on ln c during iterations (c ≤ 7e10 M): keeps exp finite
export const TOL = 1e-10; // scaled mass-balance residual
export const SAT_TOL = 1e-9; // ln units
export const MAX_STEP = 4; // max |Δ ln c| per Newton step
const { start: SP_START, comp: SP_COMP, coef: SP_COEF } = SYSTEM.speciesRows;
const { start: SO_START, comp: SO_COMP, coef: SO_COEF } = SYSTEM.solidRows;
const Z2 = Float64Array.from(SYSTEM.speciesCharge, (z) => z * z);

export class TableauKernel {
  /** total of each component, mol/L */
  protected readonly T = new Float64Array(NC);
  /** unknowns: ln free concentration of each component (trial point in xTry) */
  protected readonly x = new Float64Array(NC);
  protected readonly xTry = new Float64Array(NC);
  /** concentration of every species (components first), mol/L */
  protected readonly c = new Float64Array(NC + NS);
  /** ln γ of every species, components first, at the current I (activity.ts) */
  protected readonly lnG = new Float64Array(NC + NS);
  /** components present (1/0), their list `comps[0..m)`, complexes present `spOn[0..nSp)` */
  protected readonly compOn = new Uint8Array(NC);
  protected readonly comps = new Int32Array(NC);
  protected readonly spOn = new Int32Array(NS);
  /** solids whose ions are all present, those in the active set, and those tried this round */
  protected readonly solidCand = new Int32Array(NP);
  protected readonly solidOn = new Uint8Array(NP);
  protected readonly solidBan = new Uint8Array(NP);
  /** solid amounts, mol/L (unknowns of the active solids), and their column scale */
  protected readonly p = new Float64Array(NP);
  protected readonly pTry = new Float64Array(NP);
  protected readonly pScale = new Float64Array(NP);
  protected readonly active = new Int32Array(NP);
  /** row scale of each mass balance: the gross amount over all species, mol/L */
  protected readonly scale = new Float64Array(NC);
  /** Jacobian (row-major, packed order) and −residual (mass rows by component, solid rows at NC + q) */
  protected readonly J = new Float64Array((NC + NP) * (NC + NP));
  protected readonly rhs = new Float64Array(NC + NP);
  protected m = 0;
  protected nSp = 0;
  protected nCand = 0;
  protected nAct = 0;
  protected I = 0;
  protected iterations = 0;
  protected singular = false;
  protected allowSolids = true;

  /** ln K of the complexes and ln Ksp of the solids at `temperatureC` (van 't Hoff, thermo.ts) */
  protected readonly lnK = Float64Array.from(SYSTEM.speciesLnK);
  protected readonly lnKsp = Float64Array.from(SYSTEM.solidLnKsp);
  protected temperatureC = 25;
  /** Debye–Hückel A and B at `temperatureC` (activity.ts) */
  protected dhA = debyeHuckelA(25);
  protected dhB = debyeHuckelB(25);

  protected readonly rhsPacked = new Float64Array(NC + NP);
  protected readonly posOf = new Int32Array(NC);
  /** Per-component scratch: mean reaction order in the PCF sweep. */
  protected readonly order = new Float64Array(NC);

  /** The constants at `t` °C (recomputed only when it changes). */
  protected setTemperature(t: number): void {
    if (t === this.temperatureC) return;
    lnKAt(t, this.lnK, this.lnKsp);
    this.dhA = debyeHuckelA(t);
    this.dhB = debyeHuckelB(t);
    this.temperatureC = t;
  }
  /** ln γ of the components and complexes present, at the current I (activity.ts). */
  protected gammas(): void {
    lnGammaInto(this.I, ACTIVITY, this.lnG, this.comps, this.m, 0, this.dhA, this.dhB);
    lnGammaInto(this.I, ACTIVITY, this.lnG, this.spOn, this.nSp, NC, this.dhA, this.dhB);
  }
  protected totalsIonicStrength(): number {
    let I = 1e-7;
    for (let a = 0; a < this.m; a++) {
      const j = this.comps[a];
      I += 0.5 * Math.abs(this.T[j]) * Z2[j];
    }
    return I;
  }
  protected rebuildActive(): void {
    let n = 0;
    for (let s = 0; s < NP; s++) if (this.solidOn[s]) this.active[n++] = s;
    this.nAct = n;
  }
  /** Species concentrations from x (fixed γ). */
  protected species(x: Float64Array): void {
    const { c, lnG } = this;
    for (let a = 0; a < this.m; a++) {
      const j = this.comps[a];
      c[j] = Math.exp(Math.min(x[j] , LNC_MAX));
    }
    for (let n = 0; n < this.nSp; n++) {
      const i = this.spOn[n];
      let lnc = this.lnK[i] - lnG[NC + i];
      for (let k = SP_START[i]; k < SP_START[i + 1]; k++) {
        const j = SP_COMP[k];
        lnc += SP_COEF[k] * (x[j] + lnG[j]);
      }
      c[NC + i] = Math.exp(Math.min(lnc , LNC_MAX));
    }
  }
  protected ionicStrength(): number {
    const { c } = this;
    let I = 0;
    for (let a = 0; a < this.m; a++) I += c[this.comps[a]] * Z2[this.comps[a]];
    for (let n = 0; n < this.nSp; n++) I += c[NC + this.spOn[n]] * Z2[NC + this.spOn[n]];
    return 0.5 * I;
  }
  /** Scaled residuals into rhs (negated), scales into `scale`; returns the merit Σ r². */
  protected residual(x: Float64Array, p: Float64Array): number {
    const { c, T, rhs, scale, m } = this;
    for (let a = 0; a < m; a++) {
      const j = this.comps[a];
      rhs[j] = c[j] - T[j];
      scale[j] = c[j] + Math.abs(T[j]);
    }
    for (let n = 0; n < this.nSp; n++) {
      const i = this.spOn[n];
      const ci = c[NC + i];
      for (let k = SP_START[i]; k < SP_START[i + 1]; k++) {
        const j = SP_COMP[k];
        rhs[j] += SP_COEF[k] * ci;
        scale[j] += Math.abs(SP_COEF[k]) * ci;
      }
    }
    for (let q = 0; q < this.nAct; q++) {
      const s = this.active[q];
      for (let k = SO_START[s]; k < SO_START[s + 1]; k++) {
        const j = SO_COMP[k];
        rhs[j] += SO_COEF[k] * p[s];
        scale[j] += Math.abs(SO_COEF[k] * p[s]);
      }
    }
    let merit = 0;
    for (let a = 0; a < m; a++) {
      const j = this.comps[a];
      const r = rhs[j] / scale[j];
      rhs[j] = -r;
      merit += r * r;
    }
    for (let q = 0; q < this.nAct; q++) {
      const s = this.active[q];
      const S = this.lnIAP(s, x) - this.lnKsp[s];
      rhs[NC + q] = -S;
      merit += S * S;
    }
    return merit;
  }
  protected lnIAP(s: number, x: Float64Array): number {
    let v = 0;
    for (let k = SO_START[s]; k < SO_START[s + 1]; k++) {
      const j = SO_COMP[k];
      v += SO_COEF[k] * (x[j] + this.lnG[j]);
    }
    return v;
  }
  protected isConverged(): boolean {
    for (let a = 0; a < this.m; a++) if (Math.abs(this.rhs[this.comps[a]]) > TOL) return false;
    for (let q = 0; q < this.nAct; q++) if (Math.abs(this.rhs[NC + q]) > SAT_TOL) return false;
    return true;
  }
  /** Row-scaled Jacobian in the packed order [comps (ln c)..., solids (p/pScale)...]. */
  protected jacobian(dim: number): void {
    const { J, c, m, scale } = this;
    J.fill(0, 0, dim * dim);
    const pos = this.posOf;
    for (let a = 0; a < m; a++) {
      const j = this.comps[a];
      pos[j] = a;
      J[a * dim + a] = c[j];
    }
    for (let n = 0; n < this.nSp; n++) {
      const i = this.spOn[n];
      const ci = c[NC + i];
      for (let k = SP_START[i]; k < SP_START[i + 1]; k++) {
        const rj = pos[SP_COMP[k]];
        const ak = SP_COEF[k] * ci;
        for (let l = SP_START[i]; l < SP_START[i + 1]; l++) J[rj * dim + pos[SP_COMP[l]]] += ak * SP_COEF[l];
      }
    }
    for (let a = 0; a < m; a++) {
      const inv = 1 / scale[this.comps[a]];
      for (let k = 0; k < m; k++) J[a * dim + k] *= inv;
    }
    for (let q = 0; q < this.nAct; q++) {
      const s = this.active[q];
      for (let k = SO_START[s]; k < SO_START[s + 1]; k++) {
        const a = pos[SO_COMP[k]];
        J[a * dim + m + q] = (SO_COEF[k] * this.pScale[s]) / scale[SO_COMP[k]];
        J[(m + q) * dim + a] = SO_COEF[k];
      }
    }
  }
  /** Positive-continued-fraction sweeps: a cheap, robust cold start (no solids). */
  protected pcf(sweeps: number): void {
    const { x, c, T } = this;
    const P = this.scale;
    const N = this.rhs;
    const W = this.order;
    for (let sweep = 0; sweep < sweeps; sweep++) {
      this.species(x);
      for (let a = 0; a < this.m; a++) {
        const j = this.comps[a];
        P[j] = c[j];
        N[j] = 0;
        W[j] = c[j];
      }
      for (let n = 0; n < this.nSp; n++) {
        const i = this.spOn[n];
        const ci = c[NC + i];
        for (let k = SP_START[i]; k < SP_START[i + 1]; k++) {
          const j = SP_COMP[k];
          const a = SP_COEF[k];
          if (a > 0) {
            P[j] += a * ci;
            W[j] += a * a * ci;
          } else N[j] -= a * ci;
        }
      }
      let worst = 0;
      for (let a = 0; a < this.m; a++) {
        const j = this.comps[a];
        const t = T[j];
        const ratio = (N[j] + (Math.max(t , 0))) / (P[j] + (t < 0 ? -t : 0));
        const d = Math.log(ratio > 0 ? ratio : 1e-300) / (W[j] / P[j]);
        x[j] += d > MAX_STEP ? MAX_STEP : Math.max(d , -MAX_STEP);
        worst = Math.max(worst, Math.abs(d));
      }
      if (worst < 0.05) break;
    }
  }
}
