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
 * γ per species as PHREEQC with minteq.v4.dat (activity.ts: WATEQ Debye–Hückel where the
 * database gives `-gamma`, else Davies), with I found by an outer safeguarded-secant loop.
 *
 * Method: positive-continued-fraction sweeps for a cold start (Carrayrou et al.,
 * AIChE J. 48 (2002) 894), then damped Newton–Raphson with a step cap and Armijo
 * backtracking on the row-scaled residual (PCF sweeps again when a Newton step cannot
 * descend); solids by an active set on the saturation index (add the most
 * supersaturated, drop any with p < 0). Warm start from a previous Speciation. Never
 * NaN: non-convergence returns status 'max-iterations'/'singular'. The kernels
 * (species, residual, Jacobian, PCF) live in tableau-kernel.ts.
 * Temperature: log K and log Ksp at the liquid's temperature by van 't Hoff with the ΔH of
 * each row (thermo.ts, data/enthalpy.ts); the result carries its chemical enthalpy.
 * Units: mol/L inside; °C at the options.
 */
import { SYSTEM } from './database';
import { solveInPlace } from './linalg';
import { LN_ABSENT, SI_FLOOR, Speciation } from './speciation';
import { MAX_STEP as KERNEL_MAX_STEP, TableauKernel } from './tableau-kernel';
import type { Solution } from './solution';
import { chemicalEnthalpy } from './thermo';

/** the temperatures the solver takes, °C (liquid water at 1 atm, a little beyond: supercooled or superheated input is clamped) */
export const TEMPERATURE_RANGE_C: readonly [number, number] = [-10, 110];

export interface SpeciateOptions {
  /** Previous result of the same container, for a warm start. */
  readonly warm?: Speciation | null;
  /** °C (default 25): the constants follow by van 't Hoff (thermo.ts); clamped to TEMPERATURE_RANGE_C, non-finite → 25. */
  readonly temperature_C?: number;
  readonly maxIterations?: number;
  /** false: never precipitate (saturation indices of the supersaturated solution). */
  readonly precipitate?: boolean;
}

// module-local copies: hot loops should not read another module's bindings
const NC = SYSTEM.nComp;
const NS = SYSTEM.nSpecies;
const NP = SYSTEM.nSolids;
const H = SYSTEM.hIndex;
const LN10 = Math.LN10;
const MAX_STEP = KERNEL_MAX_STEP;
const { start: SP_START, comp: SP_COMP } = SYSTEM.speciesRows;
const { start: SO_START, comp: SO_COMP, coef: SO_COEF } = SYSTEM.solidRows;

export class Speciator extends TableauKernel {
  /** Solve `solution` into `out` (reused; pass the previous result as opts.warm). */
  solve(solution: Solution, out: Speciation = new Speciation(), opts: SpeciateOptions = {}): Speciation {
    const V = solution.volume_L;
    if (!(V > 0)) {
      out.setEmpty('empty', 'empty container: no liquid');
      return out;
    }
    const warm = opts.warm?.converged && opts.warm.volume_L > 0 ? opts.warm : null;
    const tc = opts.temperature_C;
    const t = tc === undefined || !Number.isFinite(tc) ? 25 : Math.max(TEMPERATURE_RANGE_C[0], Math.min(TEMPERATURE_RANGE_C[1], tc));
    this.setTemperature(t);
    out.temperature_C = t;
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
    out.enthalpy_J = chemicalEnthalpy(out);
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
      this.gammas();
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
    this.gammas();
    if (cold) this.pcf(40);
    return true;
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
      const si = this.lnIAP(s, this.x) - this.lnKsp[s];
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



  private write(out: Speciation, V: number, ok: boolean): void {
    const { x, c, p } = this;
    this.gammas();
    this.species(x);
    out.status = ok ? 'ok' : this.singular ? 'singular' : 'max-iterations';
    out.converged = ok;
    out.iterations = this.iterations;
    out.message = ok ? 'converged' : out.status === 'singular' ? 'singular Jacobian' : 'did not converge';
    out.volume_L = V;
    out.ionicStrength_M = this.I;
    out.pH = -(x[H] + this.lnG[H]) / LN10;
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
      out.saturationIndex[s] = Math.max(SI_FLOOR, (this.lnIAP(s, x) - this.lnKsp[s]) / LN10);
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
