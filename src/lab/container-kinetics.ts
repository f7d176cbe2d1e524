// One container's slow processes (docs/kinetics.md §Integration): the extents of the
// run's RateProcesses (rate-channels.ts), advanced every fixed step and written into the
// container's extent tracers, with the gas released counted in the container's gas account.
//
// Scheme (exponential relaxation, semi-implicit): when the container's equilibrium is solved, each
// process gives its rate r₀ and headroom h₀ — the extent its own law would still take (for a gas
// (c − c_eq)·V, see gases.ts), cut to what the consumed components present allow
// (min_i n_i/|ν_i|). Between solves the law is taken as linear in the extent left,
// r = r₀·h/h₀ with h = h₀ − Δξ_applied, so one step of dt moves
//     Δξ = h·(1 − e^(−r₀·dt/h₀)),
// the closed form of dξ/dt = (r₀/h₀)·(h₀ − ξ): never past the headroom, never negative, exact for a
// first-order law whatever dt is, and no stiffness limit on dt. A re-solve is asked for when the
// extent moved since the last solve is RESOLVE_FRACTION of a consumed total (never for a report:
// solves run on the model's schedule alone), so a slow process (a beaker losing CO₂ to the air
// over hours) does not re-solve every few steps. Allocation-free per step; deterministic (portable exp). Units: mol, s, L, m², K.

import * as pm from '../liquid/math/portable';
import { SYSTEM, type Speciation } from '../chem/index';
import type { RateState } from '../chem/kinetics/index';
import type { Container } from '../liquid/container';
import type { RateChannels } from './rate-channels';
import { Degassing, P_ATM, R_GAS } from '../chem/kinetics/gases';

/** A container's gases in the report. */
export interface GasReport {
  /** mol of each gas this liquid released into the air above it (not led elsewhere by a tube) */
  gas_mol: Record<string, number>;
  /** mol of each gas this liquid released in all */
  gas_released_mol: Record<string, number>;
  /** gas rising as bubbles through the liquid now, mL/s at one atmosphere (its own, and what a tube brings) */
  bubbles_mL_s: number;
  /** how much the bubbles in the liquid lift its surface, mm (the gas hold-up) */
  surface_lift_mm: number;
  /** what a learner smells over the glass (e.g. "ammonia (pungent)"), or null */
  smell: string | null;
}

/** re-solve once a process moved this fraction of the smallest total it consumes (or of its headroom) */
export const RESOLVE_FRACTION = 0.01;
/** a process whose rate is below this (mol/s) is taken as stopped */
export const RATE_FLOOR = 1e-15;
/** the liquid's temperature until it carries its own, K */
export const ROOM_T_K = 298.15;
/** above this pH a gas bubbled in is taken up chemically as it arrives (CO₂ + OH⁻ → HCO₃⁻: phenolphthalein's end point) */
export const ALKALINE_PH = 8.3;
/**
 * the fraction of a bubble's gas that dissolves physically while it rises through a test tube of
 * liquid: 1 − exp(−k_L·a·t) with k_L ≈ 4e-4 m/s (a 3 mm bubble, Higbie penetration), a = 6/d =
 * 2000 m⁻¹ and t ≈ 0.2 s of rise: ≈ 0.15
 */
export const TUBE_PHYSICAL = 0.15;
/** a bubble's rise speed, m/s: air bubbles of 1–5 mm in water rise at 0.2–0.3 m/s (Clift, Grace & Weber, Bubbles, Drops and Particles, 1978, fig. 7.3) */
export const BUBBLE_RISE_M_S = 0.2;
/**
 * a process whose relaxation time h₀/r₀ is shorter than this is instant on the frame's scale: it is
 * taken to its headroom at the solve (settleFast), s
 */
export const FAST_TAU_S = 0.2;

const NC = SYSTEM.nComp;

/** The solids in one container's liquid, as its surface reactions see them (src/liquid/solids/solids.ts). */
export interface ContainerSolids {
  /** wetted area of the bodies of `kind` in the liquid, m² */
  area(kind: string): number;
  /** their material, mol */
  mol(kind: string): number;
  /** takes `mol` of their material (shared by wetted area), plating `depositKgPerMol`·mol of metal; returns the mol taken */
  consume(kind: string, mol: number, depositKgPerMol: number): number;
}

class MutableRateState implements RateState {
  speciation!: Speciation;
  volume_L = 0;
  T_K = ROOM_T_K;
  surfaceArea_m2 = 0;
  totals_mol = new Float64Array(NC);
  solids: ContainerSolids | null = null;
  solidArea_m2(kind: string): number {
    return this.solids ? this.solids.area(kind) : 0;
  }
  solidMol(kind: string): number {
    return this.solids ? this.solids.mol(kind) : 0;
  }
}

/** a surface reaction asks for a re-solve when its solid's wetted area moved this fraction since the solve (a chip dropped in, lifted out) */
export const AREA_RESOLVE_FRACTION = 0.1;

export class ContainerKinetics {
  /** mol of each gas released by this liquid and not (yet) led elsewhere (rates.gases order) */
  readonly gas_mol: Float64Array;
  /** mol of each gas released by this liquid in all (also what a tube led away) */
  readonly gasReleased_mol: Float64Array;
  /** bubbles rising through the liquid now, mol/s of gas (all gases: its own, and what a tube brings) */
  bubbleRate_mol_s = 0;
  /** of which brought by a delivery tube (they rise from its end), mol/s */
  tubeBubbleRate_mol_s = 0;
  /**
   * the gas hold-up: bubbles in the liquid now, m³ (gas volume rate × a bubble's rise time
   * level/BUBBLE_RISE_M_S), and how much it lifts the surface, m (hold-up / the surface's area);
   * the view draws the surface that much higher (docs/kinetics.md §Bubbles)
   */
  holdup_m3 = 0;
  surfaceLift_m = 0;
  /** gas a tube brought since the last step, mol */
  private delivered = 0;
  /** the extent moved since the last solve passed RESOLVE_FRACTION: the chemistry should re-solve */
  wantsSolve = false;
  private readonly R: number;
  private readonly r0: Float64Array;
  private readonly h0: Float64Array;
  private readonly b0: Float64Array;
  private readonly applied: Float64Array;
  private readonly scale: Float64Array;
  /** each surface reaction's wetted area at the last solve, m² (−1: not a surface reaction) */
  private readonly area0: Float64Array;
  private readonly state = new MutableRateState();

  constructor(
    readonly container: Container,
    readonly rates: RateChannels,
    /** the world's sourced tracer amounts: an extent is made in the liquid, so it is sourced there */
    private readonly sourced: Float64Array,
    /** the solids in this container's liquid (null: none can be) */
    private readonly solids: ContainerSolids | null = null,
  ) {
    this.state.solids = solids;
    const R = rates.size;
    this.R = R;
    this.r0 = new Float64Array(R);
    this.h0 = new Float64Array(R);
    this.b0 = new Float64Array(R);
    this.applied = new Float64Array(R);
    this.scale = new Float64Array(R);
    this.area0 = Float64Array.from(rates.processes, (p) => (p.solid === undefined ? -1 : 0));
    this.gas_mol = new Float64Array(rates.gases.length);
    this.gasReleased_mol = new Float64Array(rates.gases.length);
  }

  get size(): number {
    return this.R;
  }

  /** the extent moved since the last solve (any process) */
  get pending(): boolean {
    for (let r = 0; r < this.R; r++) if (this.applied[r] !== 0) return true;
    return false;
  }

  /** After an equilibrium solve of totals `totals` (mol) into `spec`: the rates and headrooms for the steps until the next. */
  onSolve(spec: Speciation, totals: Float64Array): void {
    const c = this.container;
    const st = this.state;
    st.speciation = spec;
    st.volume_L = Math.max(0, c.volume * 1e3);
    st.totals_mol.set(totals);
    st.T_K = 273.15 + (Number.isFinite(spec.temperature_C) ? spec.temperature_C : 25);
    const rs = c.volume > 0 ? c.shape.profile.radiusAt(c.level) : 0;
    st.surfaceArea_m2 = Math.PI * rs * rs;
    const ok = st.volume_L > 1e-9 && spec.status === 'ok';
    const rates = this.rates;
    for (let r = 0; r < this.R; r++) {
      this.applied[r] = 0;
      this.r0[r] = 0;
      this.h0[r] = 0;
      this.b0[r] = 0;
      const p = rates.processes[r];
      if (p.solid !== undefined) this.area0[r] = st.solidArea_m2(p.solid);
      if (!ok) continue;
      const rate = p.rate(st);
      if (!(rate > RATE_FLOOR) || !Number.isFinite(rate)) continue;
      // what the consumed components allow
      let avail = Number.POSITIVE_INFINITY;
      for (let i = 0; i < NC; i++) {
        const nu = rates.consumed[r * NC + i];
        if (nu > 0) avail = Math.min(avail, Math.max(0, totals[i]) / nu);
      }
      let h = p.headroom ? p.headroom(st) : avail;
      if (!(h >= 0) || !Number.isFinite(h)) h = 0;
      h = Math.min(h, avail);
      if (!(h > 0)) continue;
      this.r0[r] = rate;
      this.h0[r] = h;
      this.b0[r] = p.bubbles ? Math.max(0, Math.min(rate * rates.gasPerExtent[r], p.bubbles(st))) : 0;
      this.scale[r] = RESOLVE_FRACTION * Math.min(h, avail);
    }
    this.wantsSolve = false;
  }

  /** One step of dt: each process's extent into the container's tracer, its gas into the account. */
  step(dt: number): void {
    const c = this.container;
    if (!(c.volume > 0) || !(dt > 0)) {
      this.bubbleRate_mol_s = 0;
      this.tubeBubbleRate_mol_s = 0;
      this.holdup_m3 = 0;
      this.surfaceLift_m = 0;
      this.delivered = 0;
      return;
    }
    let bubbles = this.delivered / dt;
    this.tubeBubbleRate_mol_s = bubbles;
    this.delivered = 0;
    const procs = this.rates.processes;
    for (let r = 0; r < this.R; r++) {
      const a0 = this.area0[r];
      if (a0 >= 0) {
        const a = this.state.solidArea_m2(procs[r].solid!);
        if (Math.abs(a - a0) > AREA_RESOLVE_FRACTION * Math.max(a, a0)) this.wantsSolve = true;
      }
      const h0 = this.h0[r];
      if (!(h0 > 0)) continue;
      const h = h0 - this.applied[r];
      if (!(h > 0)) continue;
      const k = this.r0[r] / h0;
      const d = h * (1 - pm.exp(-k * dt));
      if (!(d > 0)) continue;
      const done = this.advance(r, d);
      if (done > 0) bubbles += (this.b0[r] * (h - d)) / h0;
      if (this.applied[r] >= this.scale[r]) this.wantsSolve = true;
    }
    this.bubbleRate_mol_s = bubbles;
    // hold-up: the bubbles' gas (ideal, one atmosphere) times their rise time through the liquid
    const q = (bubbles * R_GAS * this.state.T_K) / P_ATM;
    this.holdup_m3 = q > 0 ? (q * Math.max(0, c.level)) / BUBBLE_RISE_M_S : 0;
    const rs = c.shape.profile.radiusAt(c.level);
    this.surfaceLift_m = this.holdup_m3 > 0 && rs > 0 ? this.holdup_m3 / (Math.PI * rs * rs) : 0;
  }

  /**
   * Moves process r's extent on by d mol: its channel (counted as sourced), what it has applied
   * since the solve, and its gas; a surface reaction's material from the solids (no more than they
   * have: its extent is what they gave). Returns the extent moved.
   */
  private advance(r: number, d: number): number {
    const p = this.rates.processes[r];
    if (p.solid !== undefined) {
      d = this.solids ? this.solids.consume(p.solid, d, p.depositKgPerMol ?? 0) : 0;
      if (!(d > 0)) return 0;
    }
    const ch = this.rates.channel[r];
    this.container.tracer[ch] += d;
    this.sourced[ch] += d;
    this.applied[r] += d;
    const g = this.rates.gasOf[r];
    if (g >= 0) {
      const n = d * this.rates.gasPerExtent[r];
      this.gas_mol[g] += n;
      this.gasReleased_mol[g] += n;
    }
    return d;
  }

  /**
   * Right after onSolve: every process faster than FAST_TAU_S (h₀/r₀ below it) goes to its headroom
   * at once — the closed form of the step's relaxation for dt ≫ h₀/r₀ — so the liquid never shows a
   * reactant that arrived since the last solve and would be gone within the frame (the purple of
   * permanganate dripped into plenty of Fe²⁺, iodine into thiosulfate). Returns true when it moved an
   * extent: the caller re-solves once (and calls onSolve again). A slower process is left to step().
   */
  settleFast(): boolean {
    let moved = false;
    for (let r = 0; r < this.R; r++) {
      const h0 = this.h0[r];
      if (!(h0 > 0) || !(this.r0[r] * FAST_TAU_S > h0)) continue;
      const d = h0 - this.applied[r];
      if (!(d > 0)) continue;
      if (this.advance(r, d) > 0) moved = true;
    }
    return moved;
  }

  /**
   * Gas of process r arriving down a delivery tube (mol) bubbles through this liquid: the part
   * that dissolves is the negative extent of r here, the rest leaves into the air above this glass
   * (its gas account). A bubble's CO₂ dissolves as it rises while the liquid is below the gas's
   * one-atmosphere solubility c_b: all of it into an alkaline liquid (pH > ALKALINE_PH: the
   * hydroxide takes it up as fast as it arrives, chemical absorption), a fraction TUBE_PHYSICAL
   * of it otherwise (physical absorption during the rise), both × (1 − c/c_b). Returns the mol dissolved.
   */
  absorb(r: number, mol: number): number {
    if (!(mol > 0)) return 0;
    this.delivered += mol;
    const p = this.rates.processes[r];
    const st = this.state;
    // only a degassing process runs backwards as the gas dissolving; any other's gas (H₂ from a metal) passes through
    let f = p instanceof Degassing ? 1 : 0;
    if (p instanceof Degassing && st.speciation && st.speciation.status === 'ok') {
      const cb = p.solubility(st.T_K);
      const c = p.dissolved(st);
      f = Math.max(0, Math.min(1, 1 - c / cb)) * (st.speciation.pH > ALKALINE_PH ? 1 : TUBE_PHYSICAL);
    }
    const take = mol * f;
    const ch = this.rates.channel[r];
    this.container.tracer[ch] -= take;
    this.sourced[ch] -= take;
    const g = this.rates.gasOf[r];
    if (g >= 0) this.gas_mol[g] += mol - take;
    if (take > 0) this.wantsSolve = true;
    return take;
  }

  /** The report's gas fields (allocates; not for hot loops). */
  report(): GasReport {
    const gases = this.rates.gases;
    const gas_mol: Record<string, number> = {};
    const released: Record<string, number> = {};
    for (let g = 0; g < gases.length; g++) {
      gas_mol[gases[g]] = this.gas_mol[g];
      released[gases[g]] = this.gasReleased_mol[g];
    }
    const smells: string[] = [];
    const st = this.state;
    if (st.speciation && this.container.volume > 0 && st.speciation.status === 'ok') {
      for (const p of this.rates.processes) {
        const d = p instanceof Degassing ? p : null;
        if (d?.henry.smell_Pa != null && d.vapourPressure(st) > d.henry.smell_Pa && !smells.includes(d.henry.smell)) smells.push(d.henry.smell);
      }
    }
    // bubbles: the gas as an ideal gas at one atmosphere and the liquid's temperature
    const bubbles_mL_s = ((this.bubbleRate_mol_s * R_GAS * st.T_K) / P_ATM) * 1e6;
    return { gas_mol, gas_released_mol: released, bubbles_mL_s, surface_lift_mm: this.surfaceLift_m * 1e3, smell: smells.length ? smells.join(', ') : null };
  }

  /** The gas accounts for a snapshot: per gas, [in the air above, released in all], mol. */
  snapshot(): Record<string, [number, number]> {
    const out: Record<string, [number, number]> = {};
    this.rates.gases.forEach((g, i) => {
      out[g] = [this.gas_mol[i], this.gasReleased_mol[i]];
    });
    return out;
  }

  /** The gas accounts from a snapshot (a missing or malformed entry: nothing released). */
  restore(saved: unknown): void {
    const o = saved && typeof saved === 'object' ? (saved as Record<string, unknown>) : {};
    const ok = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x) && x >= 0;
    this.rates.gases.forEach((g, i) => {
      const v = o[g];
      const pair = Array.isArray(v) && v.length === 2 && ok(v[0]) && ok(v[1]) ? v : [0, 0];
      this.gas_mol[i] = pair[0];
      this.gasReleased_mol[i] = pair[1];
    });
    this.delivered = 0;
  }

  /** The bench reset: no gas released yet (the rates are the restored liquid's, from its solve). */
  reset(): void {
    this.gas_mol.fill(0);
    this.gasReleased_mol.fill(0);
    this.delivered = 0;
    this.tubeBubbleRate_mol_s = 0;
  }

  /** Forget the rates and the bubbles rising now (a restore: the next solve and step set them afresh). */
  clear(): void {
    this.r0.fill(0);
    this.h0.fill(0);
    this.applied.fill(0);
    this.bubbleRate_mol_s = 0;
    this.tubeBubbleRate_mol_s = 0;
    this.holdup_m3 = 0;
    this.surfaceLift_m = 0;
  }
}
