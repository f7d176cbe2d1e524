// Spiral waves, MODEL.md §4 part 1: a polar grid (nr rings × nθ sectors) over the surface disc
// of radius R carries wave heights (m) that travel around each ring at the Rankine angular
// speed Ω(r) (Ω inside a, Ωa²/r² outside). Rings turn at different speeds, so a pattern shears
// into spiral arms that trail the way you stir.
// Scheme: each ring stores its heights in its own rotating frame plus a phase φ_i (lab angle =
// ring angle + φ_i); a step adds Ω(r_i)·dt to φ_i. This is the exact shift of a semi-Lagrangian
// rotation with no interpolation per step: unconditionally stable and free of numerical
// smearing; interpolation (bilinear in r, θ) happens only when resampling onto the grid.
// Sources: a steady seed, an m-armed pattern cos(m(θ − θ_s)) whose phase θ_s turns with the core,
// deposited at a rate that holds the arms at about SEED_FRACTION of the dip depth; and rod
// excitation (a Gaussian bump where the rod is). Heights decay as exp(−t/WAVE_DAMPING_TIME).
// Angles: θ = atan2(−z, x), growing counter-clockwise seen from above (see rankine.ts); grid
// cells have centres ((ix + ½)d, (iz + ½)d), the axis at (cx, cz). Units: m, s, rad.

import * as pm from '../math/portable';
import { dipDepth_m, rankineAngularSpeed } from './rankine';

/** e-folding time of spiral-wave heights, s */
export const WAVE_DAMPING_TIME = 2.0;
/** steady arm amplitude as a fraction of the dip depth */
export const SEED_FRACTION = 0.08;
/** number of arms of the seed pattern */
export const SEED_ARMS = 3;
/** heights are clamped to ±this, m (finite under any input) */
const MAX_AMPLITUDE = 0.01;
const TWO_PI = 2 * Math.PI;

export interface SpiralWaveOptions {
  /** surface radius R, m */
  radius: number;
  rings?: number;
  sectors?: number;
}

export class SpiralWaves {
  readonly rings: number;
  readonly sectors: number;
  private R: number;
  /** heights in each ring's own frame, ring-major (ring·sectors + sector), m */
  readonly heights: Float64Array;
  /** each ring's rotation so far, rad, in [0, 2π) */
  readonly phase: Float64Array;
  private seedPhase = 0;
  /** seed·cos(arms·(θ_j + off)) over the sectors for the ring offset patternOff (scratch) */
  private readonly pattern: Float64Array;
  private patternOff = Number.NaN;

  constructor(o: SpiralWaveOptions) {
    this.R = o.radius > 0 && Number.isFinite(o.radius) ? o.radius : 0.03;
    this.rings = Math.max(1, (o.rings ?? 16) | 0);
    this.sectors = Math.max(4, (o.sectors ?? 64) | 0);
    this.heights = new Float64Array(this.rings * this.sectors);
    this.phase = new Float64Array(this.rings);
    this.pattern = new Float64Array(this.sectors);
  }

  get radius(): number {
    return this.R;
  }

  /** the surface radius changed; the pattern is kept, stretched to the new disc */
  setRadius(R: number): void {
    if (R > 0 && Number.isFinite(R)) this.R = R;
  }

  reset(): void {
    this.heights.fill(0);
    this.phase.fill(0);
    this.seedPhase = 0;
  }

  /** the radius of ring i's centre, m */
  ringRadius(i: number): number {
    return ((i + 0.5) * this.R) / this.rings;
  }

  /** Advances dt s under a vortex of signed vorticity omega (1/s, + = ccw) and core radius a (m). */
  step(dt: number, omega: number, a: number): void {
    if (!(dt > 0) || !Number.isFinite(dt)) return;
    const w = Number.isFinite(omega) ? omega : 0;
    const aa = a > 0 && Number.isFinite(a) ? Math.min(a, this.R) : 0;
    const Omega = 0.5 * w;
    const { rings, sectors, heights, phase } = this;
    const decay = pm.exp(-dt / WAVE_DAMPING_TIME);
    // seed rate so that the coherent (core) amplitude settles at SEED_FRACTION of the dip
    const amp = aa > 0 ? SEED_FRACTION * dipDepth_m(w, aa, this.R) : 0;
    const seed = Math.min(MAX_AMPLITUDE, amp) * (1 - decay);
    this.seedPhase = wrap(this.seedPhase + Omega * dt);
    const dTheta = TWO_PI / sectors;
    this.patternOff = Number.NaN; // the seed changes with every step
    // one pass per ring: decay, then the seed, then the clamp, for each height
    for (let i = 0; i < rings; i++) {
      if (aa > 0) phase[i] = wrap(phase[i] + rankineAngularSpeed(this.ringRadius(i), Omega, aa) * dt);
      const row = i * sectors;
      if (seed > 0) {
        const off = phase[i] - this.seedPhase;
        // the rings inside the core turn together: a ring at the same phase as the last one
        // has the same seed pattern, already worked out
        const pattern = this.pattern;
        if (!(off === this.patternOff)) {
          for (let j = 0; j < sectors; j++) pattern[j] = seed * pm.cos(SEED_ARMS * (j * dTheta + off));
          this.patternOff = off;
        }
        for (let j = 0; j < sectors; j++) {
          const h = heights[row + j] * decay + pattern[j];
          heights[row + j] = Math.min(MAX_AMPLITUDE, Math.max(-MAX_AMPLITUDE, h));
        }
      } else {
        for (let j = 0; j < sectors; j++) heights[row + j] = Math.min(MAX_AMPLITUDE, Math.max(-MAX_AMPLITUDE, heights[row + j] * decay));
      }
    }
  }

  /** Adds a Gaussian bump of height amount (m) and width sigma (m) at (x, z) m from the axis:
   * the rod's disturbance, which the rings then wind into a spiral arc. */
  excite(x: number, z: number, amount: number, sigma: number): void {
    if (!Number.isFinite(x) || !Number.isFinite(z) || !Number.isFinite(amount) || !(sigma > 0) || !Number.isFinite(sigma)) return;
    const r0 = pm.hypot(x, z);
    const th0 = pm.atan2(-z, x);
    const { rings, sectors, heights, phase } = this;
    const dTheta = TWO_PI / sectors;
    const inv = 1 / (sigma * sigma);
    for (let i = 0; i < rings; i++) {
      const r = this.ringRadius(i);
      const drr = r - r0;
      if (drr * drr * inv > 9) continue;
      for (let j = 0; j < sectors; j++) {
        let dth = j * dTheta + phase[i] - th0;
        dth -= TWO_PI * Math.round(dth / TWO_PI);
        const arc = r * dth;
        const e = (drr * drr + arc * arc) * inv;
        if (e < 9) {
          const k = i * sectors + j;
          const h = heights[k] + amount * pm.exp(-e);
          heights[k] = Math.min(MAX_AMPLITUDE, Math.max(-MAX_AMPLITUDE, h));
        }
      }
    }
  }

  /** the height at radius r (m) and lab angle theta (rad), bilinear in (r, θ) */
  sample(r: number, theta: number): number {
    if (!Number.isFinite(r) || !Number.isFinite(theta)) return 0;
    const fr = (Math.abs(r) * this.rings) / this.R - 0.5;
    const last = this.rings - 1;
    const i0 = fr <= 0 ? 0 : fr >= last ? last : Math.floor(fr);
    const i1 = i0 < last ? i0 + 1 : last;
    const t = fr <= 0 ? 0 : fr >= last ? 0 : fr - i0;
    const h0 = this.ringValue(i0, theta);
    return t > 0 ? h0 + (this.ringValue(i1, theta) - h0) * t : h0;
  }

  private ringValue(i: number, theta: number): number {
    const n = this.sectors;
    let f = (wrap(theta - this.phase[i]) * n) / TWO_PI;
    if (f >= n) f -= n;
    const j0 = Math.floor(f);
    const t = f - j0;
    const j1 = j0 + 1 < n ? j0 + 1 : 0;
    const row = i * n;
    return this.heights[row + j0] + (this.heights[row + j1] - this.heights[row + j0]) * t;
  }

  /** each cell's radius and lab angle on the last surface grid resampled onto (fixed per glass: computed once) */
  private polarR = new Float64Array(0);
  private polarT = new Float64Array(0);
  private readonly polarKey = [Number.NaN, 0, 0, 0, 0];
  /** counts the polar grid's recomputations */
  private polarVersion = 0;

  private polarGrid(nx: number, nz: number, d: number, cx: number, cz: number): void {
    const k = this.polarKey;
    if (k[0] === nx && k[1] === nz && k[2] === d && k[3] === cx && k[4] === cz) return;
    k[0] = nx;
    k[1] = nz;
    k[2] = d;
    k[3] = cx;
    k[4] = cz;
    this.polarVersion++;
    if (this.polarR.length !== nx * nz) {
      this.polarR = new Float64Array(nx * nz);
      this.polarT = new Float64Array(nx * nz);
    }
    for (let iz = 0; iz < nz; iz++) {
      const z = (iz + 0.5) * d - cz;
      for (let ix = 0; ix < nx; ix++) {
        const x = (ix + 0.5) * d - cx;
        this.polarR[ix + nx * iz] = Math.sqrt(x * x + z * z);
        this.polarT[ix + nx * iz] = pm.atan2(-z, x);
      }
    }
  }

  /** each cell's two rings and the weight of the outer one in sample() (−1: sample gives 0) */
  private ringA = new Int32Array(0);
  private ringB = new Int32Array(0);
  private ringT = new Float64Array(0);
  private ringsFor = Number.NaN;
  private ringsGrid = -1;

  /** sample()'s ring indices and weight for every cell of the polar grid, as sample works them out */
  private ringWeights(): void {
    const pr = this.polarR;
    const pt = this.polarT;
    if (this.ringsFor === this.R && this.ringsGrid === this.polarVersion) return;
    this.ringsFor = this.R;
    this.ringsGrid = this.polarVersion;
    if (this.ringA.length !== pr.length) {
      this.ringA = new Int32Array(pr.length);
      this.ringB = new Int32Array(pr.length);
      this.ringT = new Float64Array(pr.length);
    }
    const last = this.rings - 1;
    for (let i = 0; i < pr.length; i++) {
      const r = pr[i];
      if (!Number.isFinite(r) || !Number.isFinite(pt[i])) {
        this.ringA[i] = -1;
        continue;
      }
      const fr = (Math.abs(r) * this.rings) / this.R - 0.5;
      const i0 = fr <= 0 ? 0 : fr >= last ? last : Math.floor(fr);
      this.ringA[i] = i0;
      this.ringB[i] = i0 < last ? i0 + 1 : last;
      this.ringT[i] = fr <= 0 ? 0 : fr >= last ? 0 : fr - i0;
    }
  }

  /** Adds the waves onto an orthogonal surface grid's active cells (out, m), with the mean over
   * the active cells removed so that they add no volume. Returns the count of active cells. */
  resampleOnto(mask: ArrayLike<number>, nx: number, nz: number, d: number, cx: number, cz: number, out: Float64Array): number {
    this.polarGrid(nx, nz, d, cx, cz);
    this.ringWeights();
    const pt = this.polarT;
    const { ringA, ringB, ringT } = this;
    let sum = 0;
    let count = 0;
    for (let i = 0; i < nx * nz; i++) {
      if (!mask[i]) continue;
      // sample(r, θ) with its rings and weight looked up (they depend on r and R alone)
      const i0 = ringA[i];
      let v = 0;
      if (i0 >= 0) {
        const theta = pt[i];
        const t = ringT[i];
        const h0 = this.ringValue(i0, theta);
        v = t > 0 ? h0 + (this.ringValue(ringB[i], theta) - h0) * t : h0;
      }
      out[i] += v;
      sum += v;
      count++;
    }
    if (count === 0) return 0;
    const mean = sum / count;
    for (let i = 0; i < nx * nz; i++) if (mask[i]) out[i] -= mean;
    return count;
  }
}

function wrap(a: number): number {
  if (!Number.isFinite(a)) return 0;
  const r = a - TWO_PI * Math.floor(a / TWO_PI);
  return r >= TWO_PI ? 0 : r;
}
