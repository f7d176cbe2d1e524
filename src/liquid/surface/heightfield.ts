// The free surface of MODEL.md §2: a grid of heights over the container's horizontal
// cross-section (cavity-local x–z, centred on the axis), walls masked out, stepped by the
// leapfrog 2-D wave equation
//   z⁺ = z + damp·(z − z⁻) + (vΔt/d)²·(z_E + z_W + z_N + z_S − 4z)
// with as many sub-steps as the CFL limit needs ((vΔt/d)² ≤ 0.3). Only the velocity
// (z − z⁻) is damped, walls mirror, and the mean over active cells is held at zero so waves
// never change the volume. Sloshing: the grid stores the deviation w from the equilibrium
// surface of the container's horizontal acceleration, z_eq = −(a·x)/g; when the acceleration
// changes, w is shifted in both time levels so the true surface stays continuous and then
// oscillates about the new equilibrium. Units: metres, seconds.

import { buildNeighbourTables, buildSegments } from '../colour/lattice-tables';
import * as pm from '../math/portable';

export const CFL_SQ_TARGET = 0.3;
/** the most wave sub-steps one step takes. Past it each sub-step is held at the CFL
 * limit and the waves fall behind real time (they slow, never blow up); `lastCapped` says so. */
export const MAX_WAVE_SUBSTEPS = 64;
/** e-folding time of the damping of the surface velocity of a bare heightfield, s (amplitudes decay
 * twice as slowly); a container sets its own, derived from its boundary layers (slosh-damping.ts) */
export const WAVE_DAMPING_TIME = 0.35;
/** steps between checks of whether the surface has come to rest */
const ENERGY_CHECK_STEPS = 8;
/** the largest equilibrium slope an acceleration may impose (|a_h|/g is clamped to this) */
const MAX_EQ_SLOPE = 0.8;

export class Heightfield {
  readonly nx: number;
  readonly nz: number;
  /** cell size, m */
  readonly cell: number;
  /** active cells (1 = liquid surface, 0 = wall) */
  readonly mask: Uint8Array;
  /** cell-centre coordinates, m */
  readonly xs: Float64Array;
  readonly zs: Float64Array;
  /** three buffers that take turns as w, w⁻ and the sub-step's output (see step) */
  private cur: Float64Array;
  private prev: Float64Array;
  /** composed output: w + z_eq + (extra fields added by the vortex), m, relative to the mean plane */
  readonly heights: Float64Array;
  /** an additive field (the vortex dip and spiral waves) written by the container each step */
  readonly extra: Float64Array;
  private next: Float64Array;
  /** the active cells in row-major order and their E, W, N, S neighbours (the cell itself
   * across a wall: the mirror), rebuilt with the mask, so a sub-step visits open cells only */
  private readonly act: Int32Array;
  private readonly nbr: Int32Array;
  private readonly xFaces: Int32Array;
  private readonly zFaces: Int32Array;
  /** the active list in runs away from the walls and cells at a wall (buildSegments) */
  private readonly seg: Int32Array;
  private segCount = 0;
  /** each active cell's column and row */
  private readonly col: Int32Array;
  private readonly row: Int32Array;
  /** the mask changed since heights last zeroed the walls */
  private wallsStale = true;
  activeCount = 0;
  /** radius of the active disc, m */
  radius = 0;
  /** wave speed, m/s */
  speed = 0.3;
  /** e-folding time of the damping of the surface velocity (z − z⁻), s */
  dampingTime = WAVE_DAMPING_TIME;
  /** amplitude bound, m (kept finite under violent input) */
  limit = 0.02;
  private eqX = 0;
  private eqZ = 0;
  /** sub-steps taken by the last step() */
  lastSubsteps = 0;
  /** whether the last step() hit MAX_WAVE_SUBSTEPS */
  lastCapped = false;
  sleeping = false;
  private quietTime = 0;
  private sinceEnergy = 0;

  constructor(n: number, halfWidth: number) {
    this.nx = n;
    this.nz = n;
    this.cell = (2 * halfWidth) / n;
    const N = n * n;
    this.mask = new Uint8Array(N);
    this.cur = new Float64Array(N);
    this.prev = new Float64Array(N);
    this.heights = new Float64Array(N);
    this.extra = new Float64Array(N);
    this.next = new Float64Array(N);
    this.act = new Int32Array(N);
    this.nbr = new Int32Array(4 * N);
    this.xFaces = new Int32Array(N);
    this.zFaces = new Int32Array(N);
    this.seg = new Int32Array(3 * N);
    this.col = new Int32Array(N);
    this.row = new Int32Array(N);
    this.xs = new Float64Array(n);
    this.zs = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      this.xs[i] = -halfWidth + (i + 0.5) * this.cell;
      this.zs[i] = this.xs[i];
    }
  }

  /** the wave deviation w, m (the array changes with each step: re-read it) */
  get w(): Float64Array {
    return this.cur;
  }

  /** w at the previous time level, m (re-read it after a step) */
  get wPrev(): Float64Array {
    return this.prev;
  }

  /** Re-masks the grid for a surface disc of radius r; waves on cells that close are dropped. */
  setRadius(r: number): void {
    if (Math.abs(r - this.radius) < this.cell * 0.05 && this.activeCount > 0) return;
    this.radius = r;
    const { nx, nz, xs, zs, mask, w, wPrev, next } = this;
    let count = 0;
    const r2 = r * r;
    for (let iz = 0; iz < nz; iz++) {
      for (let ix = 0; ix < nx; ix++) {
        const i = ix + nx * iz;
        const on = xs[ix] * xs[ix] + zs[iz] * zs[iz] <= r2 ? 1 : 0;
        if (!on) {
          w[i] = 0;
          wPrev[i] = 0;
          next[i] = 0; // it becomes w in a later sub-step: a cell that opens again starts still
        }
        mask[i] = on;
        count += on;
      }
    }
    // A tiny disc still has its centre cell, so the surface always exists while liquid does.
    if (count === 0) {
      const c = (nx >> 1) + nx * (nz >> 1);
      mask[c] = 1;
      count = 1;
    }
    this.activeCount = count;
    buildNeighbourTables(mask, nx, nz, this.act, this.nbr, this.xFaces, this.zFaces);
    this.segCount = buildSegments(this.act, this.nbr, count, nx, this.seg);
    for (let a = 0; a < count; a++) {
      this.col[a] = this.act[a] % nx;
      this.row[a] = (this.act[a] - this.col[a]) / nx;
    }
    this.wallsStale = true;
    this.removeMean();
  }

  /** Index of the cell holding local point (x, z), or −1 outside the grid or on a wall. */
  cellAt(x: number, z: number): number {
    const ix = Math.floor((x - this.xs[0]) / this.cell + 0.5);
    const iz = Math.floor((z - this.zs[0]) / this.cell + 0.5);
    if (ix < 0 || iz < 0 || ix >= this.nx || iz >= this.nz) return -1;
    const i = ix + this.nx * iz;
    return this.mask[i] ? i : -1;
  }

  /** A vertical velocity kick at cell i: the surface there moves by −dz per unit time step. */
  kick(i: number, dz: number): void {
    if (i < 0 || !Number.isFinite(dz)) return;
    this.wPrev[i] += dz;
    this.sleeping = false;
    this.quietTime = 0;
  }

  /**
   * Sets the horizontal acceleration (local x and z components, m/s²) the surface feels.
   * The change of equilibrium goes into both time levels, so the surface stays where it is.
   */
  setAcceleration(ax: number, az: number, g: number): void {
    let sx = Number.isFinite(ax) ? -ax / g : 0;
    let sz = Number.isFinite(az) ? -az / g : 0;
    const s = pm.hypot(sx, sz);
    if (s > MAX_EQ_SLOPE) {
      sx *= MAX_EQ_SLOPE / s;
      sz *= MAX_EQ_SLOPE / s;
    }
    const dx = sx - this.eqX;
    const dz = sz - this.eqZ;
    if (dx === 0 && dz === 0) return;
    this.eqX = sx;
    this.eqZ = sz;
    const { act, col, row, xs, zs, w, wPrev } = this;
    for (let a = 0; a < this.activeCount; a++) {
      const i = act[a];
      const shift = dx * xs[col[a]] + dz * zs[row[a]];
      w[i] -= shift;
      wPrev[i] -= shift;
    }
    if (Math.abs(dx) + Math.abs(dz) > 1e-9) {
      this.sleeping = false;
      this.quietTime = 0;
    }
  }

  /** Advances the waves by dt seconds, sub-stepping for the CFL limit. */
  step(dt: number): void {
    if (!(dt > 0)) return;
    const v = this.speed;
    const d = this.cell;
    const need = Math.ceil((v * dt) / (d * Math.sqrt(CFL_SQ_TARGET)));
    const subs = Math.max(1, Math.min(MAX_WAVE_SUBSTEPS, need));
    this.lastSubsteps = this.sleeping ? 0 : subs;
    this.lastCapped = !this.sleeping && !(need <= MAX_WAVE_SUBSTEPS);
    if (!this.sleeping) {
      const h = this.lastCapped ? (d * Math.sqrt(CFL_SQ_TARGET)) / v : dt / subs;
      const c2 = pm.pow((v * h) / d, 2);
      const damp = pm.exp(-h / Math.max(1e-3, this.dampingTime));
      this.substeps(subs, c2, damp); // composes the heights too
      // Falling asleep is checked every few steps (the energy is a full pass over the grid).
      if (++this.sinceEnergy >= ENERGY_CHECK_STEPS) {
        this.sinceEnergy = 0;
        const e = this.energy();
        if (e < 1e-14 && Math.abs(this.eqX) + Math.abs(this.eqZ) < 1e-9) {
          this.quietTime += dt * ENERGY_CHECK_STEPS;
          if (this.quietTime > 0.5) this.sleeping = true;
        } else this.quietTime = 0;
      }
    } else this.compose();
  }

  /**
   * `subs` leapfrog sub-steps. Each sub-step's output has the mean over the active cells taken
   * out of both time levels (w⁻ ← w − mean, w ← z⁺ − mean). Instead of a pass that writes
   * those, the buffers rotate and the shifts are applied where the values are read, in the
   * same order, so every value is the same double as with the pass: w is the buffer minus its
   * mean (mc), w⁻ the buffer minus its mean then minus the next one (mp, then mc). The last
   * shifts are written once at the end.
   */
  private substeps(subs: number, c2: number, damp: number): void {
    const { act, nbr, seg, nx } = this;
    const count = this.activeCount;
    const segs = this.segCount;
    const lim = this.limit;
    let mp = 0;
    let mc = 0;
    for (let s = 0; s < subs; s++) {
      const w = this.cur;
      const wPrev = this.prev;
      const next = this.next;
      let sum = 0;
      // segments in row-major order, so the sum is taken in the same order as over the grid
      for (let g = 0; g < segs; g++) {
        const a0 = seg[3 * g];
        const a1 = seg[3 * g + 1];
        if (seg[3 * g + 2] === 1) {
          // along the run, the west, centre and east values slide one cell at a time
          let i = act[a0];
          let zw = w[i - 1] - mc;
          let zc = w[i] - mc;
          for (const e = i + (a1 - a0); i < e; i++) {
            const ze = w[i + 1] - mc;
            const zp = wPrev[i] - mp - mc;
            let z = zc + damp * (zc - zp) + c2 * (ze + zw + (w[i + nx] - mc) + (w[i - nx] - mc) - 4 * zc);
            zw = zc;
            zc = ze;
            if (z > lim) z = lim;
            else if (z < -lim) z = -lim;
            else if (Number.isNaN(z)) z = 0;
            next[i] = z;
            sum += z;
          }
        } else {
          for (let a = a0, b = 4 * a0; a < a1; a++, b += 4) {
            const i = act[a];
            const zc = w[i] - mc;
            const zp = wPrev[i] - mp - mc;
            let z = zc + damp * (zc - zp) + c2 * (w[nbr[b]] - mc + (w[nbr[b + 1]] - mc) + (w[nbr[b + 2]] - mc) + (w[nbr[b + 3]] - mc) - 4 * zc);
            if (z > lim) z = lim;
            else if (z < -lim) z = -lim;
            else if (Number.isNaN(z)) z = 0;
            next[i] = z;
            sum += z;
          }
        }
      }
      const mean = sum / count;
      this.next = wPrev;
      this.prev = w;
      this.cur = next;
      mp = mc;
      mc = mean;
    }
    // the last shifts written, and the heights composed (as compose() does) in the same pass
    const w = this.cur;
    const wPrev = this.prev;
    const { col, row, xs, zs, heights, extra } = this;
    this.zeroWalls();
    const eqX = this.eqX;
    const eqZ = this.eqZ;
    let sum = 0;
    for (let a = 0; a < count; a++) {
      const i = act[a];
      wPrev[i] = wPrev[i] - mp - mc;
      const wi = w[i] - mc;
      w[i] = wi;
      const v = wi + eqX * xs[col[a]] + eqZ * zs[row[a]] + extra[i];
      heights[i] = v;
      sum += v;
    }
    this.removeHeightMean(sum);
  }

  /** Mean of w over active cells, removed from both time levels. */
  removeMean(): void {
    const { mask, w, wPrev } = this;
    let a = 0;
    let b = 0;
    for (let i = 0; i < w.length; i++) {
      if (!mask[i]) continue;
      a += w[i];
      b += wPrev[i];
    }
    a /= this.activeCount || 1;
    b /= this.activeCount || 1;
    for (let i = 0; i < w.length; i++) {
      if (!mask[i]) continue;
      w[i] -= a;
      wPrev[i] -= b;
    }
  }

  /** heights = w + z_eq + extra over active cells (0 on walls), with the mean held at zero. */
  compose(): void {
    const { act, col, row, xs, zs, w, heights, extra } = this;
    const count = this.activeCount;
    this.zeroWalls();
    const eqX = this.eqX;
    const eqZ = this.eqZ;
    let sum = 0;
    for (let a = 0; a < count; a++) {
      const i = act[a];
      const v = w[i] + eqX * xs[col[a]] + eqZ * zs[row[a]] + extra[i];
      heights[i] = v;
      sum += v;
    }
    this.removeHeightMean(sum);
  }

  /** walls read 0; only cells the last re-mask closed can hold anything else */
  private zeroWalls(): void {
    if (!this.wallsStale) return;
    this.heights.fill(0);
    this.wallsStale = false;
  }

  /** the composed heights' mean (sum / active cells) taken out */
  private removeHeightMean(sum: number): void {
    const { act, heights } = this;
    const count = this.activeCount;
    const mean = sum / (count || 1);
    for (let a = 0; a < count; a++) heights[act[a]] -= mean;
  }

  /** A discrete wave energy: kinetic (z − z⁻)² plus potential gradient terms, m². */
  energy(): number {
    const { act, w, wPrev } = this;
    let e = 0;
    for (let a = 0; a < this.activeCount; a++) {
      const i = act[a];
      const dv = w[i] - wPrev[i];
      e += dv * dv + w[i] * w[i] * 1e-3;
    }
    return e / (this.activeCount || 1);
  }

  /** Mean of the composed heights over active cells (zero up to rounding), m. */
  mean(): number {
    let s = 0;
    for (let i = 0; i < this.heights.length; i++) if (this.mask[i]) s += this.heights[i];
    return s / (this.activeCount || 1);
  }

  /** RMS of the composed heights over active cells, m. */
  rms(): number {
    let s = 0;
    for (let i = 0; i < this.heights.length; i++) if (this.mask[i]) s += this.heights[i] * this.heights[i];
    return Math.sqrt(s / (this.activeCount || 1));
  }

  /** Stills the surface: no waves (a restored container starts calm). */
  calm(): void {
    this.w.fill(0);
    this.wPrev.fill(0);
    this.compose();
  }

  wake(): void {
    this.sleeping = false;
    this.quietTime = 0;
  }
}
