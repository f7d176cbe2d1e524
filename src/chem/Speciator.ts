/**
 * Chemical equilibrium of one Solution: a general tableau solver (MINEQL/PHREEQC
 * style), not a formula per case.
 *
 * Unknowns: x_j = ln [free component j] (mol/L) for the components present, plus
 * the amount p_s (mol/L) of each solid in the active set.
 *   species   ln c_i = ln K_i + Σ_j a_ij (x_j + ln γ_j) − ln γ_i
 *   mass      R_j = c_j + Σ_i a_ij c_i + Σ_s b_sj p_s − T_j = 0
 *   solids    S_s = Σ_j b_sj (x_j + ln γ_j) − ln Ksp_s = 0   (saturation, SI = 0)
 * H+ is the proton component (TOTH); its mass balance is the proton condition, and
 * the charge balance then holds identically because every stockroom input is neutral.
 * γ from Davies (activity.ts), with I re-evaluated every iteration.
 *
 * Method: positive-continued-fraction sweeps for a cold start (Carrayrou et al.,
 * AIChE J. 48 (2002) 894), then damped Newton–Raphson with a step cap and Armijo
 * backtracking on the row-scaled residual; solids by an active set on the saturation
 * index (add the most supersaturated, drop any with p < 0). Warm start from a previous
 * Speciation. Never NaN: non-convergence returns status 'max-iterations'/'singular'.
 * Units: mol/L inside; temperature 25 °C only (other values flagged in the status).
 */
import { daviesLnGamma } from './activity';
import { SYSTEM } from './database';
import { solveInPlace } from './linalg';
import { LN_ABSENT, SI_FLOOR, Speciation } from './Speciation';
import type { Solution } from './Solution';

export interface SpeciateOptions {
  /** Previous result of the same container, for a warm start. */
  readonly warm?: Speciation | null;
  /** °C; only 25 is implemented (other values solve at 25 °C and flag the status). */
  readonly temperature_C?: number;
  readonly maxIterations?: number;
  /** false: never precipitate (saturation indices of the supersaturated solution). */
  readonly precipitate?: boolean;
}

const NC = SYSTEM.nComp;
const NS = SYSTEM.nSpecies;
const NP = SYSTEM.nSolids;
const H = SYSTEM.hIndex;
const LN10 = Math.LN10;
const LNC_MAX = 25; // cap on ln c during iterations (c ≤ 7e10 M): keeps exp finite
const TOL = 1e-10; // scaled mass-balance residual
const SAT_TOL = 1e-9; // ln units
const MAX_STEP = 4; // max |Δ ln c| per Newton step
const { start: SP_START, comp: SP_COMP, coef: SP_COEF } = SYSTEM.speciesRows;
const { start: SO_START, comp: SO_COMP, coef: SO_COEF } = SYSTEM.solidRows;
const Z2 = Float64Array.from(SYSTEM.speciesCharge, (z) => z * z);

export class Speciator {
  private readonly T = new Float64Array(NC);
  private readonly x = new Float64Array(NC);
  private readonly xTry = new Float64Array(NC);
  private readonly c = new Float64Array(NC + NS);
  private readonly lngZ2 = new Float64Array(26);
  private readonly compOn = new Uint8Array(NC);
  private readonly comps = new Int32Array(NC);
  private readonly spOn = new Int32Array(NS);
  private readonly solidCand = new Int32Array(NP);
  private readonly solidOn = new Uint8Array(NP);
  private readonly solidBan = new Uint8Array(NP);
  private readonly p = new Float64Array(NP);
  private readonly pTry = new Float64Array(NP);
  private readonly pScale = new Float64Array(NP);
  private readonly active = new Int32Array(NP);
  private readonly scale = new Float64Array(NC);
  private readonly J = new Float64Array((NC + NP) * (NC + NP));
  private readonly rhs = new Float64Array(NC + NP);
  private m = 0;
  private nSp = 0;
  private nCand = 0;
  private nAct = 0;
  private I = 0;
  private iterations = 0;
  private singular = false;
  private allowSolids = true;

  /** Solve `solution` into `out` (reused; pass the previous result as opts.warm). */
  solve(solution: Solution, out: Speciation = new Speciation(), opts: SpeciateOptions = {}): Speciation {
    const V = solution.volume_L;
    if (!(V > 0)) {
      out.setEmpty('empty', 'empty container: no liquid');
      return out;
    }
    const warm = opts.warm?.converged && opts.warm.volume_L > 0 ? opts.warm : null;
    this.allowSolids = opts.precipitate !== false;
    if (!this.setup(solution, warm)) {
      out.setEmpty('invalid-input', 'component amounts must be finite and non-negative (H+ may be negative)');
      return out;
    }
    const maxIt = opts.maxIterations ?? 200;
    this.iterations = 0;
    this.singular = false;
    const ok = this.solveIonicStrength(maxIt);
    this.write(out, V, ok);
    const t = opts.temperature_C ?? 25;
    if (ok && t !== 25) {
      out.status = 'temperature-not-implemented';
      out.message = `solved at 25 °C; ${t} °C is not implemented`;
    }
    return out;
  }

  /**
   * Outer loop on the ionic strength: solve at fixed γ(I), recompute I from the
   * species, and find the fixed point I = I(species) by a safeguarded secant
   * (bisection inside a bracket once the sign of the update has changed).
   */
  private solveIonicStrength(maxIt: number): boolean {
    let prevI = 0;
    let prevG = 0;
    let lo = 0;
    let hi = Number.POSITIVE_INFINITY;
    for (let outer = 0; outer < 60; outer++) {
      daviesLnGamma(this.I, this.lngZ2);
      this.solidBan.fill(0);
      if (!this.solveFixedGamma(maxIt)) return false;
      const I = this.I;
      const g = this.ionicStrength() - I;
      if (Math.abs(g) <= 1e-9 * I + 1e-15) return true;
      if (g > 0) lo = Math.max(lo, I);
      else hi = Math.min(hi, I);
      let next = outer === 0 || g === prevG ? I + g : I - (g * (I - prevI)) / (g - prevG);
      if (!(next > lo && next < hi)) next = Number.isFinite(hi) ? 0.5 * (lo + hi) : Math.max(lo, I + g);
      prevI = I;
      prevG = g;
      this.I = next;
    }
    return false;
  }

  /** Newton plus the solids' active set, at fixed activity coefficients. */
  private solveFixedGamma(maxIt: number): boolean {
    let ok = this.newton(maxIt);
    for (let round = 0; ok && round < 3 * this.nCand + 4; round++) {
      if (!this.updateActiveSet()) break;
      ok = this.newton(maxIt);
    }
    return ok;
  }

  private setup(solution: Solution, warm: Speciation | null): boolean {
    const { T, x } = this;
    const V = solution.volume_L;
    let m = 0;
    for (let j = 0; j < NC; j++) {
      let t = solution.amounts_mol[j] / V;
      if (!Number.isFinite(t)) return false;
      if (j !== H && t < 0) {
        if (t < -1e-12) return false;
        t = 0;
      }
      T[j] = t;
      const on = j === H || t > 0;
      this.compOn[j] = on ? 1 : 0;
      if (on) this.comps[m++] = j;
    }
    this.m = m;
    let n = 0;
    for (let i = 0; i < NS; i++) {
      let on = true;
      for (let k = SP_START[i]; k < SP_START[i + 1]; k++) if (!this.compOn[SP_COMP[k]]) on = false;
      if (on) this.spOn[n++] = i;
    }
    this.nSp = n;
    let nc = 0;
    this.nAct = 0;
    for (let s = 0; s < NP; s++) {
      let on = true;
      let cap = Number.POSITIVE_INFINITY;
      for (let k = SO_START[s]; k < SO_START[s + 1]; k++) {
        const j = SO_COMP[k];
        if (!this.compOn[j]) on = false;
        else if (SO_COEF[k] > 0) cap = Math.min(cap, T[j] / SO_COEF[k]);
      }
      this.solidOn[s] = 0;
      this.solidBan[s] = 0;
      this.p[s] = 0;
      if (!on) continue;
      this.solidCand[nc++] = s;
      this.pScale[s] = cap > 0 && Number.isFinite(cap) ? cap : 1e-10;
      if (this.allowSolids && warm && warm.solids_mol[s] > 0) {
        this.solidOn[s] = 1;
        this.p[s] = warm.solids_mol[s] / V;
      }
    }
    this.nCand = nc;
    this.rebuildActive();
    // initial guess
    let cold = !warm;
    for (let a = 0; a < m; a++) {
      const j = this.comps[a];
      const w = warm ? warm.lnFree[j] : LN_ABSENT;
      if (w > LN_ABSENT) x[j] = w;
      else {
        cold = true;
        x[j] = j === H ? coldLnH(T[H]) : Math.log(T[j]);
      }
    }
    this.I = warm ? warm.ionicStrength_M : this.totalsIonicStrength();
    daviesLnGamma(this.I, this.lngZ2);
    if (cold) this.pcf(40);
    return true;
  }

  private totalsIonicStrength(): number {
    let I = 1e-7;
    for (let a = 0; a < this.m; a++) {
      const j = this.comps[a];
      I += 0.5 * Math.abs(this.T[j]) * Z2[j];
    }
    return I;
  }

  private rebuildActive(): void {
    let n = 0;
    for (let s = 0; s < NP; s++) if (this.solidOn[s]) this.active[n++] = s;
    this.nAct = n;
  }

  /** Species concentrations from x (fixed γ). */
  private species(x: Float64Array): void {
    const { c, lngZ2 } = this;
    for (let a = 0; a < this.m; a++) {
      const j = this.comps[a];
      c[j] = Math.exp(Math.min(x[j] , LNC_MAX));
    }
    for (let n = 0; n < this.nSp; n++) {
      const i = this.spOn[n];
      let lnc = SYSTEM.speciesLnK[i] - lngZ2[Z2[NC + i]];
      for (let k = SP_START[i]; k < SP_START[i + 1]; k++) {
        const j = SP_COMP[k];
        lnc += SP_COEF[k] * (x[j] + lngZ2[Z2[j]]);
      }
      c[NC + i] = Math.exp(Math.min(lnc , LNC_MAX));
    }
  }

  private ionicStrength(): number {
    const { c } = this;
    let I = 0;
    for (let a = 0; a < this.m; a++) I += c[this.comps[a]] * Z2[this.comps[a]];
    for (let n = 0; n < this.nSp; n++) I += c[NC + this.spOn[n]] * Z2[NC + this.spOn[n]];
    return 0.5 * I;
  }

  /** Scaled residuals into rhs (negated), scales into `scale`; returns the merit Σ r². */
  private residual(x: Float64Array, p: Float64Array): number {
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
      const S = this.lnIAP(s, x) - SYSTEM.solidLnKsp[s];
      rhs[NC + q] = -S;
      merit += S * S;
    }
    return merit;
  }

  private lnIAP(s: number, x: Float64Array): number {
    let v = 0;
    for (let k = SO_START[s]; k < SO_START[s + 1]; k++) {
      const j = SO_COMP[k];
      v += SO_COEF[k] * (x[j] + this.lngZ2[Z2[j]]);
    }
    return v;
  }

  /** Damped Newton on the current active set. Returns false when it cannot converge. */
  private newton(maxIt: number): boolean {
    const { x, p, xTry, pTry, m } = this;
    const dim = m + this.nAct;
    for (let it = 0; it < maxIt; it++) {
      this.iterations++;
      this.species(x);
      const merit = this.residual(x, p);
      if (this.isConverged()) return true;
      this.jacobian(dim);
      // compact rhs into the solve vector order [comps..., solids...]
      const b = this.rhsPacked;
      for (let a = 0; a < m; a++) b[a] = this.rhs[this.comps[a]];
      for (let q = 0; q < this.nAct; q++) b[m + q] = this.rhs[NC + q];
      if (!solveInPlace(this.J, b, dim, dim, 1e-14)) {
        this.singular = true;
        return false;
      }
      let maxDx = 0;
      for (let a = 0; a < m; a++) maxDx = Math.max(maxDx, Math.abs(b[a]));
      let lambda = maxDx > MAX_STEP ? MAX_STEP / maxDx : 1;
      let descended = false;
      for (let tries = 0; tries < 8 && !descended; tries++, lambda *= 0.5) {
        for (let a = 0; a < m; a++) xTry[this.comps[a]] = x[this.comps[a]] + lambda * b[a];
        for (let q = 0; q < this.nAct; q++) {
          const s = this.active[q];
          pTry[s] = p[s] + lambda * b[m + q] * this.pScale[s];
        }
        this.species(xTry);
        descended = this.residual(xTry, pTry) <= (1 - 1e-4 * lambda) * merit;
      }
      if (!descended) {
        // Newton direction useless here (far from the answer, clamped species): fall back
        // on a few positive-continued-fraction sweeps, which always move toward balance.
        this.pcf(3);
        continue;
      }
      for (let a = 0; a < m; a++) x[this.comps[a]] = xTry[this.comps[a]];
      for (let q = 0; q < this.nAct; q++) p[this.active[q]] = pTry[this.active[q]];
    }
    return false;
  }

  private readonly rhsPacked = new Float64Array(NC + NP);

  private isConverged(): boolean {
    for (let a = 0; a < this.m; a++) if (Math.abs(this.rhs[this.comps[a]]) > TOL) return false;
    for (let q = 0; q < this.nAct; q++) if (Math.abs(this.rhs[NC + q]) > SAT_TOL) return false;
    return true;
  }

  /** Row-scaled Jacobian in the packed order [comps (ln c)..., solids (p/pScale)...]. */
  private jacobian(dim: number): void {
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

  private readonly posOf = new Int32Array(NC);

  /** One active-set change; returns false when the set is final. */
  private updateActiveSet(): boolean {
    let worst = -1;
    let worstP = 0;
    for (let q = 0; q < this.nAct; q++) {
      const s = this.active[q];
      if (this.p[s] < worstP) {
        worstP = this.p[s];
        worst = s;
      }
    }
    if (worst >= 0) {
      this.solidOn[worst] = 0;
      this.solidBan[worst] = 1;
      this.p[worst] = 0;
      this.rebuildActive();
      return true;
    }
    if (!this.allowSolids) return false;
    let best = -1;
    let bestSI = 1e-9;
    for (let n = 0; n < this.nCand; n++) {
      const s = this.solidCand[n];
      if (this.solidOn[s] || this.solidBan[s]) continue;
      const si = this.lnIAP(s, this.x) - SYSTEM.solidLnKsp[s];
      if (si > bestSI) {
        bestSI = si;
        best = s;
      }
    }
    if (best < 0) return false;
    this.solidOn[best] = 1;
    this.solidBan[best] = 1; // added at most once per solve: no cycling
    this.p[best] = 0;
    this.rebuildActive();
    return true;
  }

  /** Positive-continued-fraction sweeps: a cheap, robust cold start (no solids). */
  private pcf(sweeps: number): void {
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

  /** Per-component scratch: mean reaction order in the PCF sweep. */
  private readonly order = new Float64Array(NC);

  private write(out: Speciation, V: number, ok: boolean): void {
    const { x, c, p } = this;
    daviesLnGamma(this.I, this.lngZ2);
    this.species(x);
    out.status = ok ? 'ok' : this.singular ? 'singular' : 'max-iterations';
    out.converged = ok;
    out.iterations = this.iterations;
    out.message = ok ? 'converged' : out.status === 'singular' ? 'singular Jacobian' : 'did not converge';
    out.volume_L = V;
    out.ionicStrength_M = this.I;
    out.pH = -(x[H] + this.lngZ2[1]) / LN10;
    out.species_M.fill(0);
    out.lnFree.fill(LN_ABSENT);
    for (let a = 0; a < this.m; a++) {
      const j = this.comps[a];
      out.species_M[j] = c[j];
      out.lnFree[j] = x[j];
    }
    for (let n = 0; n < this.nSp; n++) out.species_M[NC + this.spOn[n]] = c[NC + this.spOn[n]];
    for (let s = 0; s < NP; s++) {
      const mol = this.solidOn[s] && p[s] > 0 ? p[s] * V : 0;
      out.solids_mol[s] = mol;
      out.solids_mg[s] = mol * SYSTEM.solidMolarMass[s] * 1e3;
      out.saturationIndex[s] = SI_FLOOR;
    }
    for (let n = 0; n < this.nCand; n++) {
      const s = this.solidCand[n];
      out.saturationIndex[s] = Math.max(SI_FLOOR, (this.lnIAP(s, x) - SYSTEM.solidLnKsp[s]) / LN10);
    }
    if (!Number.isFinite(out.pH)) {
      out.pH = 7;
      out.converged = false;
      out.status = 'singular';
    }
  }
}

/** Cold guess for ln[H+] from the proton total (mol/L). */
function coldLnH(TH: number): number {
  if (TH > 1e-7) return Math.log(TH);
  if (TH < -1e-7) return Math.log(1e-14 / -TH);
  return Math.log(1e-7);
}
