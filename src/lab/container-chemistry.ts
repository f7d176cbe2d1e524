// One container's chemistry (docs/chemistry-in-the-liquid.md): its Solution built from the
// primary-volume tracers (moles = Σ_j V_j·c_j), re-solved by its own Speciator (warm start)
// when the tracers changed — inside the step, at most every THROTTLE_STEPS steps, and when the
// model is built or restored, never because a reader asked (report() is a pure read) —, its
// Sediment (suspended vs settled precipitate; stirring resuspends), and, as the container's
// CellColourer, the colour of every lattice cell from the local mixture: dye transmittance ×
// the chemistry colour of the cell's mix looked up in a MixtureColourLUT whose first source is
// the bulk. Allocation-free per step; the LUT is rebuilt (lazily solved) when the bulk moves.

import * as pm from '../liquid/math/portable';
import { MAX_SOURCES, MixtureColourLUT, Sediment, Solution, Speciation, Speciator, SYSTEM, speciationColourInto } from '../chem/index';
import type { Container } from '../liquid/container';
import { EMPTY_GLASS_M3 } from '../liquid/thresholds';
import { COLOUR_CHANNELS, type CellColourer } from '../liquid/mixing';
import type { PrimaryTable } from './primaries';
import type { ChemistryReport } from './report';
import type { ContainerKinetics } from './container-kinetics';
import { ContainerHeat, type HeatChannel } from './heat';

/** re-solve a changed container at most every this many steps */
export const THROTTLE_STEPS = 3;
/** a primary below this volume fraction of the container is taken as absent */
export const PRESENT_FRACTION = 1e-9;
/** rebuild the colour table when a bulk fraction moved by more than this since it was built */
export const LUT_REBUILD_DRIFT = 1e-4;
/** |ω| (rad/s) above which a stirred container's precipitate is held in suspension */
export const RESUSPEND_OMEGA = 1;
/** how fast the memory of recent inflow fades (ranks which primaries get a colour-table axis), s */
const INFLOW_MEMORY_S = 20;
/** a change in the settling correction a view need not show (under half an 8-bit step) */
const REVISION_DELTA = 1 / 1024;

const NC = SYSTEM.nComp;

export class ContainerChemistry implements CellColourer {
  readonly speciator = new Speciator();
  readonly speciation = new Speciation();
  readonly solution = new Solution(0);
  readonly sediment = new Sediment();
  /** optical path for colours: the container's inner diameter, m */
  readonly pathLength_m: number;
  /** solves done (for tests and the bench) */
  solves = 0;
  lutBuilds = 0;
  private readonly P: number;
  private readonly last: Float64Array;
  private dirty = true;
  private sinceSolve = THROTTLE_STEPS;
  private lut: MixtureColourLUT | null = null;
  /** primaries on the LUT's axes 1.. (−1 unused), and the bulk fractions the LUT was built with */
  private readonly axes = new Int32Array(MAX_SOURCES - 1).fill(-1);
  private readonly lutF: Float64Array;
  private readonly fracNow: Float64Array;
  private readonly recent: Float64Array;
  private readonly order: Int32Array;
  private readonly w = new Float64Array(MAX_SOURCES);
  private readonly lutOut = new Float64Array(4);
  /** bulk displayed colour (linear RGB, dye × chemistry × sediment) and its turbidity */
  private readonly bulk = new Float64Array(3);
  private bulkTurbidity = 0;
  private bulkStale = true;
  /** displayed bulk − the LUT's bulk node (all solids suspended): the settling correction for cells */
  private readonly delta = new Float64Array(3);
  /** what revision() last counted as a change: the table build and the settling correction */
  private readonly seenDelta = new Float64Array(3).fill(Number.NaN);
  private seenBuilds = -1;
  private rev = 0;

  /** the liquid's temperature (null: no heat channel in the run) */
  readonly heat: ContainerHeat | null;
  private solveWarm = false;
  /** the next solve starts cold (after a restore: what follows depends on the restored tracers alone) */
  private cold = false;
  private readonly solveAtFn = (t: number): number => this.solveAt(t);
  /** tracer channels the kinetics writes every step (they alone ask for no re-solve) */
  private readonly quiet: Uint8Array;

  constructor(
    readonly container: Container,
    readonly table: PrimaryTable,
    /** the slow processes of this container (null: none in the run) */
    readonly kinetics: ContainerKinetics | null = null,
    /** the run's heat channel (heat.ts), and the world's sourced accounts its exchange is counted in */
    heatChannel: HeatChannel | null = null,
    sourced: Float64Array | null = null,
  ) {
    this.P = table.size;
    this.quiet = new Uint8Array(container.tracer.length);
    if (kinetics) for (const ch of kinetics.rates.channel) this.quiet[ch] = 1;
    this.heat = heatChannel ? new ContainerHeat(container, heatChannel, sourced ?? new Float64Array(container.tracer.length)) : null;
    // the heat channel changes every step (cooling); the temperature asks for a re-solve itself
    if (heatChannel) this.quiet[heatChannel.index] = 1;
    this.last = new Float64Array(container.tracer.length).fill(Number.NaN);
    this.lutF = new Float64Array(this.P);
    this.fracNow = new Float64Array(this.P);
    this.recent = new Float64Array(this.P);
    this.order = new Int32Array(this.P);
    const prof = container.shape.profile;
    this.pathLength_m = Math.min(0.12, Math.max(0.005, 2 * prof.maxRadius));
  }

  /** After a world step of dt seconds: note inflow, re-solve if due, settle or resuspend the precipitate. */
  step(dt: number): void {
    const c = this.container;
    const t = c.tracer;
    const decay = pm.exp(-dt / INFLOW_MEMORY_S);
    for (let j = 0; j < this.P; j++) this.recent[j] *= decay;
    const kin = this.kinetics;
    if (kin) {
      kin.step(dt);
      if (kin.wantsSolve) this.dirty = true;
    }
    if (this.heat?.step(dt)) this.dirty = true;
    const q = this.quiet;
    const P3 = COLOUR_CHANNELS + this.P;
    for (let k = 0; k < t.length; k++) {
      if (t[k] !== this.last[k]) {
        if (k >= COLOUR_CHANNELS && k < P3 && t[k] > this.last[k]) this.recent[k - COLOUR_CHANNELS] += (t[k] - this.last[k]) / Math.max(c.volume, 1e-12);
        if (q[k] === 0) this.dirty = true;
        this.last[k] = t[k];
      }
    }
    this.sinceSolve++;
    if (this.dirty && this.sinceSolve >= THROTTLE_STEPS) this.solve();
    if (Math.abs(c.stirring.detector.omega) > RESUSPEND_OMEGA) this.sediment.stir();
    this.sediment.update(this.speciation.solids_mol, dt);
    this.bulkStale = true;
  }

  /**
   * Re-solves now if the tracers changed since the last solve. This writes the model (the solve
   * is the next one's warm start, and settleFast moves extents into the tracers), so only the
   * model's own schedule calls it — when the lab is built and after a restore —, never a reader:
   * a solve at a time the view chose would make the run depend on when it looked.
   */
  sync(): void {
    const t = this.container.tracer;
    for (let k = 0; k < t.length; k++) if (t[k] !== this.last[k]) this.dirty = true;
    if (this.kinetics && (this.kinetics.pending || this.kinetics.wantsSolve)) this.dirty = true;
    if (this.dirty) {
      this.last.set(t);
      this.solve();
    }
    this.bulkStale = true;
  }

  /**
   * After a restore: solved again from the restored tracers alone, cold, so the state after a
   * restore is the same whatever the lab ran before it (a warm start from the pre-restore
   * equilibrium converges to other last bits).
   */
  restart(): void {
    this.cold = true;
    this.dirty = true;
    this.heat?.restart();
    this.kinetics?.clear();
    this.last.set(this.container.tracer);
    this.solve();
  }

  private solve(): void {
    this.solveOnce();
    // a process instant on the frame's scale is taken to its headroom now, then solved once more
    if (this.kinetics?.settleFast()) this.solveOnce();
    this.solves++;
    this.cold = false;
    this.dirty = false;
    this.sinceSolve = 0;
    this.bulkStale = true;
  }

  private solveOnce(): void {
    const c = this.container;
    const s = this.solution;
    s.volume_L = Math.max(0, c.volume * 1e3);
    this.table.amountsOf(c.tracer, s.amounts_mol);
    const spec = this.speciation;
    if (!(s.volume_L > 1e-12)) {
      spec.setEmpty('empty', 'empty container');
    } else {
      const heat = this.heat;
      this.solveWarm = !this.cold && this.solves > 0 && spec.converged && spec.status === 'ok';
      if (heat) heat.solve(this.solveAtFn);
      else this.solveAt(25);
    }
    this.kinetics?.onSolve(spec, s.amounts_mol);
  }

  /** One equilibrium solve of the container's solution at t °C (warm when the last one was good); returns its chemical enthalpy, J. */
  private solveAt(t: number): number {
    const s = this.solution;
    const spec = this.speciation;
    const warm = this.solveWarm ? spec : null;
    this.speciator.solve(s, spec, { warm, temperature_C: t });
    if (!spec.converged && warm) this.speciator.solve(s, spec, { temperature_C: t });
    this.solveWarm = spec.converged && spec.status === 'ok';
    return spec.enthalpy_J;
  }

  /** Displayed bulk colour (linear RGB) into out; returns the turbidity (0..1). */
  bulkColour(out: Float32Array | Float64Array | number[]): number {
    if (this.bulkStale) this.refreshBulk();
    out[0] = this.bulk[0];
    out[1] = this.bulk[1];
    out[2] = this.bulk[2];
    return this.bulkTurbidity;
  }

  private refreshBulk(): void {
    const c = this.container;
    const b = this.bulk;
    if (c.volume > EMPTY_GLASS_M3 && this.speciation.volume_L > 0) {
      this.bulkTurbidity = speciationColourInto(this.speciation, this.pathLength_m, b, this.sediment.suspended_mol);
      const inv = 1 / c.volume;
      for (let k = 0; k < COLOUR_CHANNELS; k++) b[k] *= pm.exp(-Math.max(0, c.tracer[k] * inv));
    } else {
      b[0] = b[1] = b[2] = 1;
      this.bulkTurbidity = 0;
    }
    this.bulkStale = false;
  }

  // ---- CellColourer -------------------------------------------------------------------

  mean(out: Float32Array | Float64Array | number[]): void {
    this.bulkColour(out);
  }

  /** Called before a pass over the cells: (re)builds the table if the bulk moved, and the settling correction. */
  begin(): void {
    const c = this.container;
    const f = this.fracNow;
    const inv = c.volume > 0 ? 1 / c.volume : 0;
    for (let j = 0; j < this.P; j++) f[j] = c.tracer[COLOUR_CHANNELS + j] * inv;
    if (!this.lutValid()) this.buildLut();
    const lut = this.lut;
    if (!lut) return;
    this.bulkColour(this.delta);
    const w = this.w;
    w.fill(0);
    w[0] = 1;
    lut.lookup(w, this.lutOut, 0);
    // the LUT's bulk node has no dye and all solids suspended: correct cells by what the bulk shows instead
    let dyeT = 0;
    for (let k = 0; k < 3; k++) {
      dyeT = pm.exp(-Math.max(0, c.tracer[k] * inv));
      this.delta[k] = dyeT > 1e-6 ? this.delta[k] / dyeT - this.lutOut[k] : 0;
    }
  }

  /**
   * A count that changes whenever liquid of the same tracer concentrations would show a
   * different colour: a new table, or the settling correction moved by more than an 8-bit
   * texel could show (1/1024). A view re-reads the cells only when this or the lattices'
   * revision moved. Calls begin().
   */
  revision(): number {
    this.begin();
    const d = this.delta;
    const s = this.seenDelta;
    if (this.lutBuilds !== this.seenBuilds || !(Math.abs(d[0] - s[0]) <= REVISION_DELTA) || !(Math.abs(d[1] - s[1]) <= REVISION_DELTA) || !(Math.abs(d[2] - s[2]) <= REVISION_DELTA)) {
      this.seenBuilds = this.lutBuilds;
      s.set(d);
      this.rev++;
    }
    return this.rev;
  }

  private lutValid(): boolean {
    if (!this.lut) return false;
    const f = this.fracNow;
    for (let j = 0; j < this.P; j++) {
      if (Math.abs(f[j] - this.lutF[j]) > LUT_REBUILD_DRIFT) return false;
      const present = f[j] > PRESENT_FRACTION;
      if (present !== this.lutF[j] > PRESENT_FRACTION) return false;
    }
    return true;
  }

  /** Axes: the bulk, then up to MAX_SOURCES − 1 present primaries, most recent inflow first (ties: larger share). */
  private buildLut(): void {
    const f = this.fracNow;
    this.lutF.set(f);
    let n = 0;
    for (let j = 0; j < this.P; j++) if (f[j] > PRESENT_FRACTION) this.order[n++] = j;
    const ord = Array.from(this.order.subarray(0, n)); // a rebuild allocates a little; never per step
    ord.sort((a, b) => this.recent[b] - this.recent[a] || f[b] - f[a] || a - b);
    this.axes.fill(-1);
    const sources: Solution[] = [];
    const bulk = new Solution(1);
    for (let j = 0; j < this.P; j++) if (f[j] > 0) bulk.add(this.table.list[j].perLitre, f[j]);
    bulk.volume_L = 1;
    sources.push(bulk);
    // a primary that is the whole bulk adds no axis
    for (let a = 0; a < ord.length && sources.length < MAX_SOURCES; a++) {
      if (ord.length === 1) break;
      this.axes[sources.length - 1] = ord[a];
      sources.push(this.table.list[ord[a]].perLitre);
    }
    if (this.lut) this.lut.setSources(sources);
    else this.lut = new MixtureColourLUT(sources, { pathLength_m: this.pathLength_m });
    this.lutBuilds++;
  }

  /**
   * A cell with tracer concentrations cc (dye densities, then primary fractions f_j): its mix is
   * written as α·bulk + Σ_j r_j·primary_j with α = min_j f_j/F_j and r_j = f_j − α·F_j ≥ 0 (exact),
   * residuals of primaries without an axis folded into the bulk weight (the fallback when more than
   * MAX_SOURCES − 1 are present). Colour = dye transmittance × (LUT colour + settling correction).
   */
  cell(cc: Float64Array, out: Float32Array | Float64Array, o: number): void {
    const lut = this.lut;
    // the dye's transmittance (1 exactly without dye, which most cells have: exp(−0) = 1)
    const t0 = cc[0] > 0 ? pm.exp(-cc[0]) : 1;
    const t1 = cc[1] > 0 ? pm.exp(-cc[1]) : 1;
    const t2 = cc[2] > 0 ? pm.exp(-cc[2]) : 1;
    if (!lut) {
      out[o] = t0;
      out[o + 1] = t1;
      out[o + 2] = t2;
      return;
    }
    const F = this.lutF;
    let alpha = 1;
    for (let j = 0; j < this.P; j++) {
      if (F[j] > PRESENT_FRACTION) {
        const r = Math.max(0, cc[COLOUR_CHANNELS + j]) / F[j];
        if (r < alpha) alpha = r;
      }
    }
    const w = this.w;
    w.fill(0);
    let folded = alpha;
    for (let j = 0; j < this.P; j++) {
      const r = Math.max(0, cc[COLOUR_CHANNELS + j] - alpha * F[j]);
      if (!(r > 0)) continue;
      let axis = -1;
      for (let a = 0; a < MAX_SOURCES - 1; a++) if (this.axes[a] === j) axis = a + 1;
      if (axis > 0) w[axis] += r;
      else folded += r;
    }
    w[0] = folded;
    const lo = this.lutOut;
    lut.lookup(w, lo, 0);
    const d = this.delta;
    out[o] = t0 * clamp01(lo[0] + d[0]);
    out[o + 1] = t1 * clamp01(lo[1] + d[1]);
    out[o + 2] = t2 * clamp01(lo[2] + d[2]);
  }

  /**
   * The report's chemistry fields (allocates; not for hot loops). A pure read of the last
   * scheduled solve: it changes nothing the step reads, so a report at any moment leaves the run
   * as it was. That solve lags a change of the tracers by at most THROTTLE_STEPS steps (25 ms),
   * and a slow process by less than RESOLVE_FRACTION of its extent (container-kinetics.ts) —
   * less than a learner can see, and the very equilibrium the model itself steps from. A fresher
   * solve into scratch storage would cost a cold solve per glass per report and still could not
   * show what settleFast would do without writing the tracers.
   */
  report(): ChemistryReport & { color_linear: [number, number, number] } {
    const s = this.speciation;
    const empty = !(this.container.volume > EMPTY_GLASS_M3);
    const rgb: [number, number, number] = [1, 1, 1];
    const turbidity = this.bulkColour(rgb);
    // every species above 1 µM, largest first: a lesson's species check reads this map, so a
    // species past the tenth (the excess MnO₄⁻ at a permanganate end point) must be in it
    const species: Record<string, number> = s.mainSpecies(1e-6);
    const settled = this.sediment.settledReport_mg();
    return {
      pH: empty ? null : s.pH,
      species_mol_L: species,
      solids_mg: s.solidsReport_mg(),
      solids_settled_mg: settled,
      ionic_strength: s.ionicStrength_M,
      temperature_C: empty ? null : Math.round((this.heat?.temperature_C ?? 25) * 100) / 100,
      turbidity,
      chem_status: s.status,
      color_linear: rgb,
    };
  }

  /** Component moles now in the container (from the tracers). */
  amounts(out: Float64Array = new Float64Array(NC)): Float64Array {
    this.table.amountsOf(this.container.tracer, out);
    return out;
  }
}

function clamp01(v: number): number {
  return Math.max(0, Math.min(1, v));
}
