// The thin 3-D colour lattice under a container's free surface, MODEL.md §3 (the corrected,
// conservative reading of the paper's eq. 2–3). Cells are the surface grid's cells (square,
// side d metres, row-major i = ix + nx·iz, active where the caller's mask is 1) × L layers
// (layer 0 is the top, layer spacing h metres). Each cell holds a weight P (a proxy for the
// liquid it stands for; dimensionless, the container keeps ΣP ∝ volume) and K conserved
// colour masses Q_k = C_k·P (channels are generic tracers: linear RGB now, chemistry later).
//
// Diffusion (explicit FTCS, mirrored walls: an inactive or out-of-range neighbour is the cell
// itself, so no flux crosses a wall):
//   f⁺ = f + λx(f_E + f_W − 2f) + λz(f_N + f_S − 2f) + λy(f_U + f_D − 2f)   for f = P, Q_k
//   λx = DΔt/d², λz = DΔt/d_z² (d_z = d on the surface grid; the interior plane uses its row
//   height), λy = DΔt/h².
// Chosen stability rule: sub-steps so that 2·(λx + λy + λz) ≤ 0.8, i.e. 0.8 of the FTCS limit;
// with h = d this is λ ≤ 0.133, the "about 0.13" of MODEL.md. The checkerboard mode is multiplied
// by 1 − 4Σλ per sub-step: −0.6 at this bound (it decays), −1 at the limit (it would never decay).
// Advection (advectFaces/advect) is donor-cell, flux form, in m/s through cell faces, with
// sub-steps so that (max|u|/d + max|w|/d_z)·Δt ≤ 0.5: every cell sends out at most its content, so
// P, Q stay ≥ 0 and ΣP, ΣQ are conserved to floating point.
// Nothing leaves or enters except through inject / extract / scaleTo / fill, which are the
// explicit sources and sinks. Units: m, s, m²/s, m/s.

import { buildNeighbourTables, buildSegments, nearestFrom } from './lattice-tables';

/** 2·Σλ per sub-step (0.8 of the explicit stability limit 1) */
export const DIFFUSION_STABILITY = 0.8;
/** (max|u|/d + max|w|/d_z)·Δt per advection sub-step */
export const ADVECTION_CFL = 0.5;
/** a visual (eddy) diffusivity for colour, m²/s: molecular dye diffusion (~1e-9) would need
 * hours; this makes a poured colour visibly spread within tens of seconds in a beaker */
export const VISUAL_DIFFUSIVITY = 5e-5;
/** the most sub-steps one call takes (a hard cap per step). The examples' glassware
 * needs at most 4; a 2 mm capillary needs about 200 at 1/120 s. Beyond the cap time is dropped
 * (the colour spreads more slowly than it would) and lastCapped says so. */
export const MAX_LATTICE_SUBSTEPS = 16;
const MAX_SUBSTEPS = MAX_LATTICE_SUBSTEPS;
/** a spread of colour below this fraction of the colour itself is rounding, not a mix (mixedness) */
export const MIXEDNESS_COLOUR_TOL = 1e-4;

export interface SurfaceLatticeOptions {
  nx: number;
  nz: number;
  /** cell size along x, m */
  cell: number;
  /** cell size along z, m (defaults to cell: square cells, as on the surface grid) */
  cellZ?: number;
  /** 2–4 on the surface (1 for a plane) */
  layers: number;
  /** K ≥ 1 */
  channels: number;
  /** layer spacing, m (defaults to the cell size) */
  layerSpacing?: number;
  /** active cells, nx·nz (copied); all active if omitted */
  mask?: ArrayLike<number>;
}

export class SurfaceLattice {
  readonly nx: number;
  readonly nz: number;
  readonly layers: number;
  readonly channels: number;
  /** cell size d along x, m */
  readonly cell: number;
  /** cell size along z, m */
  readonly cellZ: number;
  /** layer spacing h, m */
  readonly layerSpacing: number;
  /** the current mask (own copy; change it through remask) */
  readonly mask: Uint8Array;
  /** nx·nz cells per layer */
  readonly n2: number;
  /** nx·nz·L cells */
  readonly n3: number;
  private p: Float64Array;
  private q: Float64Array;
  private pNext: Float64Array;
  private qNext: Float64Array;
  /** active 2-D cells and their E, W, N, S neighbours (self where mirrored) */
  private active: Int32Array;
  private nbr: Int32Array;
  activeCount = 0;
  /** the active list in segments (lattice-tables.ts buildSegments) */
  private readonly seg: Int32Array;
  private segCount = 0;
  /** the x-face (z-face) whose left (lower) cell is i, −1 when none */
  private readonly xFaceOf: Int32Array;
  private readonly zFaceOf: Int32Array;
  /** each active cell's faces, −x, +x, −z, +z (−1 where a wall is) */
  private readonly cellFaces: Int32Array;
  /** faces between two active cells: left cell of x-faces, lower cell of z-faces */
  private xFaces: Int32Array;
  private zFaces: Int32Array;
  xFaceCount = 0;
  zFaceCount = 0;
  /** nearest active cell of every 2-D cell (−1 when none) */
  private nearest: Int32Array;
  private readonly bfsQueue: Int32Array;
  private readonly bfsNearest: Int32Array;
  private readonly dependents: Int32Array;
  private readonly uScratch: Float64Array;
  private readonly wScratch: Float64Array;
  /** per-face Courant numbers of the current advection sub-step */
  private readonly cFx: Float64Array;
  private readonly cFz: Float64Array;
  /** weight and colour mass held while no cell is active (so nothing is lost) */
  private reserveP = 0;
  private readonly reserveQ: Float64Array;
  /** the per-channel range of every colour that has entered (for mixedness) */
  private readonly lo: Float64Array;
  private readonly hi: Float64Array;
  private readonly meanScratch: Float64Array;
  /** k·n3 of each live channel, for the current step */
  private readonly liveOff: Int32Array;
  /** sub-steps taken by the last step() / advect() */
  lastSubsteps = 0;
  lastAdvectSubsteps = 0;
  /** whether the last step() (diffusion) or advection hit MAX_SUBSTEPS: time was dropped */
  lastCapped = false;
  lastAdvectCapped = false;

  constructor(o: SurfaceLatticeOptions) {
    if (!(o.nx >= 1 && o.nz >= 1)) throw new Error('lattice needs nx, nz ≥ 1');
    if (!(o.layers >= 1 && o.layers <= 8)) throw new Error('lattice layers must be 1–8');
    if (!(o.channels >= 1)) throw new Error('lattice needs at least one channel');
    if (!(o.cell > 0)) throw new Error('lattice cell size must be > 0');
    this.nx = o.nx | 0;
    this.nz = o.nz | 0;
    this.layers = o.layers | 0;
    this.channels = o.channels | 0;
    this.cell = o.cell;
    this.cellZ = o.cellZ !== undefined && o.cellZ > 0 ? o.cellZ : o.cell;
    this.layerSpacing = o.layerSpacing !== undefined && o.layerSpacing > 0 ? o.layerSpacing : o.cell;
    this.n2 = this.nx * this.nz;
    this.n3 = this.n2 * this.layers;
    const { n2, n3, channels: K } = this;
    this.p = new Float64Array(n3);
    this.pNext = new Float64Array(n3);
    this.q = new Float64Array(n3 * K);
    this.qNext = new Float64Array(n3 * K);
    this.mask = new Uint8Array(n2);
    this.active = new Int32Array(n2);
    this.nbr = new Int32Array(4 * n2);
    this.seg = new Int32Array(3 * n2);
    this.xFaceOf = new Int32Array(n2);
    this.zFaceOf = new Int32Array(n2);
    this.cellFaces = new Int32Array(4 * n2);
    this.xFaces = new Int32Array(n2);
    this.zFaces = new Int32Array(n2);
    this.nearest = new Int32Array(n2).fill(-1);
    this.bfsQueue = new Int32Array(n2);
    this.bfsNearest = new Int32Array(n2);
    this.dependents = new Int32Array(n2);
    this.uScratch = new Float64Array(n2);
    this.wScratch = new Float64Array(n2);
    this.cFx = new Float64Array(n2);
    this.cFz = new Float64Array(n2);
    this.reserveQ = new Float64Array(K);
    this.lo = new Float64Array(K).fill(Number.POSITIVE_INFINITY);
    this.hi = new Float64Array(K).fill(Number.NEGATIVE_INFINITY);
    this.meanScratch = new Float64Array(K);
    this.liveOff = new Int32Array(K);
    for (let i = 0; i < n2; i++) this.mask[i] = o.mask === undefined || o.mask[i] ? 1 : 0;
    this.rebuild();
  }

  /** weights P, layer-major (j = ix + nx·iz + nx·nz·layer); the array is swapped by step/advect, so re-read it */
  get weights(): Float64Array {
    return this.p;
  }

  /** colour masses, channel-major (Q_k of cell j at k·n3 + j); swapped by step/advect, re-read it */
  get masses(): Float64Array {
    return this.q;
  }

  index(ix: number, iz: number, layer = 0): number {
    return ix + this.nx * iz + this.n2 * layer;
  }

  /** Sets every active cell to weight pPerCell and colour c (a reset: an explicit source). */
  fill(pPerCell: number, c: ArrayLike<number>): void {
    const w = finiteNonNeg(pPerCell);
    this.p.fill(0);
    this.q.fill(0);
    this.pNext.fill(0);
    this.qNext.fill(0);
    this.reserveP = 0;
    this.reserveQ.fill(0);
    this.lo.fill(Number.POSITIVE_INFINITY);
    this.hi.fill(Number.NEGATIVE_INFINITY);
    this.widenPalette(c);
    const { n2, n3, layers, channels: K, p, q } = this;
    if (this.activeCount === 0) {
      this.reserveP = w * n2 * layers;
      for (let k = 0; k < K; k++) this.reserveQ[k] = this.reserveP * channel(c, k);
      return;
    }
    for (let a = 0; a < this.activeCount; a++) {
      const i = this.active[a];
      for (let l = 0; l < layers; l++) {
        const j = i + n2 * l;
        p[j] = w;
        for (let k = 0; k < K; k++) q[k * n3 + j] = w * channel(c, k);
      }
    }
  }

  /** Adds weight dP ≥ 0 of colour cIn at a cell (P += dP, Q_k += dP·cIn_k). An inactive or
   * out-of-range cell redirects to the nearest active one. Returns the weight added. */
  inject(ix: number, iz: number, layer: number, dP: number, cIn: ArrayLike<number>): number {
    const w = finiteNonNeg(dP);
    if (w === 0) return 0;
    this.widenPalette(cIn);
    const K = this.channels;
    const i = this.resolve(ix, iz);
    if (i < 0) {
      this.reserveP += w;
      for (let k = 0; k < K; k++) this.reserveQ[k] += w * channel(cIn, k);
      return w;
    }
    const j = i + this.n2 * clampLayer(layer, this.layers);
    this.p[j] += w;
    for (let k = 0; k < K; k++) this.q[k * this.n3 + j] += w * channel(cIn, k);
    return w;
  }

  /** Removes weight dP where liquid leaves (the top cell at (ix, iz), then the column below it,
   * then the whole lattice in proportion) and writes the colour it carried into out.
   * Returns the weight removed (≤ ΣP). */
  extract(ix: number, iz: number, dP: number, out: Float64Array | number[]): number {
    let want = Math.min(finiteNonNeg(dP), this.totalP());
    const K = this.channels;
    const ms = this.meanScratch;
    ms.fill(0);
    let removed = 0;
    const i = this.resolve(ix, iz);
    if (i < 0) {
      if (want > 0 && this.reserveP > 0) {
        const f = Math.min(1, want / this.reserveP);
        removed = f * this.reserveP;
        for (let k = 0; k < K; k++) {
          ms[k] = f * this.reserveQ[k];
          this.reserveQ[k] -= ms[k];
        }
        this.reserveP -= removed;
      }
    } else {
      const { p, q, n2, n3 } = this;
      for (let l = 0; l < this.layers && want > 0; l++) {
        const j = i + n2 * l;
        if (!(p[j] > 0)) continue;
        const f = Math.min(1, want / p[j]);
        const dp = f * p[j];
        for (let k = 0; k < K; k++) {
          const dq = f * q[k * n3 + j];
          q[k * n3 + j] -= dq;
          ms[k] += dq;
        }
        p[j] = f === 1 ? 0 : p[j] - dp;
        removed += dp;
        want -= dp;
      }
      if (want > 0) {
        const total = this.latticeP();
        if (total > 0) {
          const f = Math.min(1, want / total);
          for (let j = 0; j < n3; j++) p[j] -= f * p[j];
          removed += f * total;
          for (let k = 0; k < K; k++) {
            let s = 0;
            for (let j = k * n3, e = j + n3; j < e; j++) {
              const dq = f * q[j];
              q[j] -= dq;
              s += dq;
            }
            ms[k] += s;
          }
        }
      }
    }
    if (removed > 0) for (let k = 0; k < K; k++) out[k] = ms[k] / removed;
    else if (i >= 0) this.colourAt(i % this.nx, (i / this.nx) | 0, out);
    else this.meanColour(out);
    return removed;
  }

  /** Multiplies every weight and colour mass so that ΣP = totalP (colours unchanged): the
   * container's way to keep ΣP ∝ volume. Returns false (and does nothing) when ΣP = 0. */
  scaleTo(totalP: number): boolean {
    const target = finiteNonNeg(totalP);
    const now = this.totalP();
    if (!(now > 0)) return false;
    const s = target / now;
    const { p, q } = this;
    for (let j = 0; j < p.length; j++) p[j] *= s;
    for (let j = 0; j < q.length; j++) q[j] *= s;
    this.reserveP *= s;
    for (let k = 0; k < this.channels; k++) this.reserveQ[k] *= s;
    return true;
  }

  /** Diffuses P and Q for dt seconds with diffusivity D (m²/s), sub-stepped for stability. */
  step(dt: number, D: number): void {
    this.lastSubsteps = 0;
    this.lastCapped = false;
    if (!(dt > 0) || !(D > 0) || !Number.isFinite(dt) || !Number.isFinite(D) || this.activeCount === 0) return;
    const lx0 = (D * dt) / (this.cell * this.cell);
    const lz0 = (D * dt) / (this.cellZ * this.cellZ);
    const ly0 = this.layers > 1 ? (D * dt) / (this.layerSpacing * this.layerSpacing) : 0;
    const need = (2 * (lx0 + lz0 + ly0)) / DIFFUSION_STABILITY;
    const n = Math.min(MAX_SUBSTEPS, Math.max(1, Math.ceil(need)));
    // beyond MAX_SUBSTEPS the sub-step is clamped to the stability limit (time is dropped)
    const scale = need > n ? n / need : 1;
    this.lastCapped = need > n;
    const lx = (lx0 / n) * scale;
    const lz = (lz0 / n) * scale;
    const ly = (ly0 / n) * scale;
    const live = this.liveOffsets();
    for (let s = 0; s < n; s++) {
      this.diffuse(live, lx, lz, ly);
      this.swap();
    }
    this.lastSubsteps = n;
  }

  /** The offsets k·n3 of the live channels into liveOff; returns how many. */
  private liveOffsets(): number {
    let n = 0;
    for (let k = 0; k < this.channels; k++) if (this.isLive(k)) this.liveOff[n++] = k * this.n3;
    return n;
  }

  /** One FTCS sub-step of P and the live Q channels (`live` offsets in liveOff). */
  private diffuse(live: number, lx: number, lz: number, ly: number): void {
    this.diffuseField(this.p, this.pNext, 0, lx, lz, ly);
    for (let f = 0; f < live; f++) this.diffuseField(this.q, this.qNext, this.liveOff[f], lx, lz, ly);
  }

  /** One FTCS sub-step of the field at src[off..] into dst: runs of cells away from the walls
   * index their neighbours directly, cells at a wall through the mirrored neighbour table
   * (the same neighbours, so the same values). */
  private diffuseField(src: Float64Array, dst: Float64Array, off: number, lx: number, lz: number, ly: number): void {
    if (this.layers === 3) {
      this.diffuseField3(src, dst, off, lx, lz, ly);
      return;
    }
    if (this.layers === 1) {
      this.diffuseField1(src, dst, off, lx, lz, ly);
      return;
    }
    const { active, nbr, seg, n2, nx } = this;
    const segs = this.segCount;
    const last = this.layers - 1;
    for (let l = 0; l <= last; l++) {
      const o = off + n2 * l;
      // mirrored top and bottom: the missing neighbour is the cell itself
      const up = l > 0 ? -n2 : 0;
      const dn = l < last ? n2 : 0;
      for (let s = 0; s < segs; s++) {
        const a0 = seg[3 * s];
        const a1 = seg[3 * s + 1];
        if (seg[3 * s + 2] === 1) {
          for (let j = o + active[a0], e = j + (a1 - a0); j < e; j++) {
            const c = src[j];
            dst[j] = c + lx * (src[j + 1] + src[j - 1] - 2 * c) + lz * (src[j + nx] + src[j - nx] - 2 * c) + ly * (src[j + up] + src[j + dn] - 2 * c);
          }
        } else {
          for (let a = a0, b = 4 * a0; a < a1; a++, b += 4) {
            const j = o + active[a];
            const c = src[j];
            dst[j] = c + lx * (src[o + nbr[b]] + src[o + nbr[b + 1]] - 2 * c) + lz * (src[o + nbr[b + 2]] + src[o + nbr[b + 3]] - 2 * c) + ly * (src[j + up] + src[j + dn] - 2 * c);
          }
        }
      }
    }
  }

  /** diffuseField for one layer (the interior plane's): both vertical neighbours are the cell itself. */
  private diffuseField1(src: Float64Array, dst: Float64Array, off: number, lx: number, lz: number, ly: number): void {
    const { active, nbr, seg, nx } = this;
    const segs = this.segCount;
    for (let s = 0; s < segs; s++) {
      const a0 = seg[3 * s];
      const a1 = seg[3 * s + 1];
      if (seg[3 * s + 2] === 1) {
        for (let j = off + active[a0], e = j + (a1 - a0); j < e; j++) {
          const c = src[j];
          dst[j] = c + lx * (src[j + 1] + src[j - 1] - 2 * c) + lz * (src[j + nx] + src[j - nx] - 2 * c) + ly * (c + c - 2 * c);
        }
      } else {
        for (let a = a0, b = 4 * a0; a < a1; a++, b += 4) {
          const j = off + active[a];
          const c = src[j];
          dst[j] = c + lx * (src[off + nbr[b]] + src[off + nbr[b + 1]] - 2 * c) + lz * (src[off + nbr[b + 2]] + src[off + nbr[b + 3]] - 2 * c) + ly * (c + c - 2 * c);
        }
      }
    }
  }

  /** diffuseField for three layers (the surface's), a column of three cells at a time: each
   * cell's value is read once for its own update and its vertical neighbours', and every
   * update is the expression above with the mirror (a missing layer is the cell itself). */
  private diffuseField3(src: Float64Array, dst: Float64Array, off: number, lx: number, lz: number, ly: number): void {
    const { active, nbr, seg, n2, nx } = this;
    const segs = this.segCount;
    const m = off + n2;
    const b2 = off + 2 * n2;
    for (let s = 0; s < segs; s++) {
      const a0 = seg[3 * s];
      const a1 = seg[3 * s + 1];
      if (seg[3 * s + 2] === 1) {
        // along the run, each layer's west, centre and east values slide one cell at a time
        let i = active[a0];
        let w0 = src[off + i - 1];
        let w1 = src[m + i - 1];
        let w2 = src[b2 + i - 1];
        let c0 = src[off + i];
        let c1 = src[m + i];
        let c2 = src[b2 + i];
        for (const e = i + (a1 - a0); i < e; i++) {
          const j0 = off + i;
          const j1 = m + i;
          const j2 = b2 + i;
          const e0 = src[j0 + 1];
          const e1 = src[j1 + 1];
          const e2 = src[j2 + 1];
          dst[j0] = c0 + lx * (e0 + w0 - 2 * c0) + lz * (src[j0 + nx] + src[j0 - nx] - 2 * c0) + ly * (c0 + c1 - 2 * c0);
          dst[j1] = c1 + lx * (e1 + w1 - 2 * c1) + lz * (src[j1 + nx] + src[j1 - nx] - 2 * c1) + ly * (c0 + c2 - 2 * c1);
          dst[j2] = c2 + lx * (e2 + w2 - 2 * c2) + lz * (src[j2 + nx] + src[j2 - nx] - 2 * c2) + ly * (c1 + c2 - 2 * c2);
          w0 = c0;
          w1 = c1;
          w2 = c2;
          c0 = e0;
          c1 = e1;
          c2 = e2;
        }
      } else {
        for (let a = a0, b = 4 * a0; a < a1; a++, b += 4) {
          const i = active[a];
          const e = nbr[b];
          const w = nbr[b + 1];
          const n = nbr[b + 2];
          const so = nbr[b + 3];
          const c0 = src[off + i];
          const c1 = src[m + i];
          const c2 = src[b2 + i];
          dst[off + i] = c0 + lx * (src[off + e] + src[off + w] - 2 * c0) + lz * (src[off + n] + src[off + so] - 2 * c0) + ly * (c0 + c1 - 2 * c0);
          dst[m + i] = c1 + lx * (src[m + e] + src[m + w] - 2 * c1) + lz * (src[m + n] + src[m + so] - 2 * c1) + ly * (c0 + c2 - 2 * c1);
          dst[b2 + i] = c2 + lx * (src[b2 + e] + src[b2 + w] - 2 * c2) + lz * (src[b2 + n] + src[b2 + so] - 2 * c2) + ly * (c1 + c2 - 2 * c2);
        }
      }
    }
  }

  private swap(): void {
    const p = this.p;
    this.p = this.pNext;
    this.pNext = p;
    const q = this.q;
    this.q = this.qNext;
    this.qNext = q;
  }

  /** Donor-cell advection of P and Q on all layers for dt s by face velocities (m/s) times
   * scale: uFace[i] through the +x face of cell i, wFace[i] through its +z face (faces touching
   * an inactive or out-of-range cell carry nothing). Non-finite velocities count as 0. Since the
   * Rankine field is linear in Ω, faces computed once for Ω = 1 can be reused with scale = Ω. */
  advectFaces(uFace: ArrayLike<number>, wFace: ArrayLike<number>, dt: number, scale = 1): void {
    this.lastAdvectSubsteps = 0;
    this.lastAdvectCapped = false;
    if (!(dt > 0) || !Number.isFinite(dt) || !Number.isFinite(scale) || this.activeCount === 0) return;
    const { xFaces, zFaces, cFx, cFz } = this;
    let umax = 0;
    let wmax = 0;
    for (let f = 0; f < this.xFaceCount; f++) {
      const v = scale * finite0(uFace[xFaces[f]]);
      cFx[f] = Number.isFinite(v) ? v : 0;
      umax = Math.max(umax, Math.abs(cFx[f]));
    }
    for (let f = 0; f < this.zFaceCount; f++) {
      const v = scale * finite0(wFace[zFaces[f]]);
      cFz[f] = Number.isFinite(v) ? v : 0;
      wmax = Math.max(wmax, Math.abs(cFz[f]));
    }
    const courant = (umax / this.cell + wmax / this.cellZ) * dt;
    if (!(courant > 0) || !Number.isFinite(courant)) return;
    const need = courant / ADVECTION_CFL;
    const n = Math.min(MAX_SUBSTEPS, Math.max(1, Math.ceil(need)));
    const sub = (dt / n) * (need > n ? n / need : 1);
    this.lastAdvectCapped = need > n;
    // velocities → Courant numbers per sub-step
    const kx = sub / this.cell;
    const kz = sub / this.cellZ;
    for (let f = 0; f < this.xFaceCount; f++) cFx[f] *= kx;
    for (let f = 0; f < this.zFaceCount; f++) cFz[f] *= kz;
    const live = this.liveOffsets();
    for (let s = 0; s < n; s++) {
      this.advectAll(live);
      this.swap();
    }
    this.lastAdvectSubsteps = n;
  }

  /** advectFaces with cell-centred velocities vx, vz (m/s, nx·nz), averaged onto the faces. */
  advect(vx: ArrayLike<number>, vz: ArrayLike<number>, dt: number): void {
    const { nx, uScratch: u, wScratch: w } = this;
    for (let f = 0; f < this.xFaceCount; f++) {
      const i = this.xFaces[f];
      u[i] = 0.5 * (finite0(vx[i]) + finite0(vx[i + 1]));
    }
    for (let f = 0; f < this.zFaceCount; f++) {
      const i = this.zFaces[f];
      w[i] = 0.5 * (finite0(vz[i]) + finite0(vz[i + nx]));
    }
    this.advectFaces(u, w, dt);
  }

  /** One donor-cell sub-step of P and the live Q channels (`live` offsets in liveOff). */
  private advectAll(live: number): void {
    this.advectField(this.p, this.pNext, 0);
    for (let f = 0; f < live; f++) this.advectField(this.q, this.qNext, this.liveOff[f]);
  }

  /**
   * One donor-cell sub-step of the field at src[off..] into dst. Each cell gathers the fluxes
   * through its own faces, flux = c·(the upwind cell), c the face's Courant number: it keeps
   * its content, gains the flux through its −x face, loses that through its +x face, gains
   * through −z and loses through +z — the order in which a pass over the x-faces and then the
   * z-faces would add them, so each sum is the same double. Faces into a wall carry nothing and
   * are skipped. In a run away from the walls the faces are consecutive in the face lists.
   */
  private advectField(src: Float64Array, dst: Float64Array, off: number): void {
    if (this.layers === 3) {
      this.advectField3(src, dst, off);
      return;
    }
    const { n2, layers, nx, active, seg, cellFaces, xFaceOf, zFaceOf, cFx, cFz } = this;
    const segs = this.segCount;
    for (let l = 0; l < layers; l++) {
      const o = off + n2 * l;
      for (let s = 0; s < segs; s++) {
        const a0 = seg[3 * s];
        const a1 = seg[3 * s + 1];
        if (seg[3 * s + 2] === 1) {
          const i0 = active[a0];
          let fw = xFaceOf[i0 - 1];
          let fs = zFaceOf[i0 - nx];
          let fn = zFaceOf[i0];
          for (let j = o + i0, e = j + (a1 - a0); j < e; j++, fw++, fs++, fn++) {
            let v = src[j];
            let c = cFx[fw];
            v += c * src[c > 0 ? j - 1 : j];
            c = cFx[fw + 1];
            v -= c * src[c > 0 ? j : j + 1];
            c = cFz[fs];
            v += c * src[c > 0 ? j - nx : j];
            c = cFz[fn];
            v -= c * src[c > 0 ? j : j + nx];
            dst[j] = v;
          }
        } else {
          for (let a = a0, b = 4 * a0; a < a1; a++, b += 4) {
            const j = o + active[a];
            let v = src[j];
            let f = cellFaces[b];
            if (f >= 0) {
              const c = cFx[f];
              v += c * src[c > 0 ? j - 1 : j];
            }
            f = cellFaces[b + 1];
            if (f >= 0) {
              const c = cFx[f];
              v -= c * src[c > 0 ? j : j + 1];
            }
            f = cellFaces[b + 2];
            if (f >= 0) {
              const c = cFz[f];
              v += c * src[c > 0 ? j - nx : j];
            }
            f = cellFaces[b + 3];
            if (f >= 0) {
              const c = cFz[f];
              v -= c * src[c > 0 ? j : j + nx];
            }
            dst[j] = v;
          }
        }
      }
    }
  }

  /** advectField for three layers (the surface's), a column at a time: a face's Courant number
   * and upwind cell are read once for the three cells above each other; each layer's value
   * takes the same additions in the same order as above. */
  private advectField3(src: Float64Array, dst: Float64Array, off: number): void {
    const { n2, nx, active, seg, cellFaces, xFaceOf, zFaceOf, cFx, cFz } = this;
    const segs = this.segCount;
    const m = off + n2;
    const b2 = off + 2 * n2;
    for (let s = 0; s < segs; s++) {
      const a0 = seg[3 * s];
      const a1 = seg[3 * s + 1];
      if (seg[3 * s + 2] === 1) {
        const i0 = active[a0];
        let fw = xFaceOf[i0 - 1];
        let fs = zFaceOf[i0 - nx];
        let fn = zFaceOf[i0];
        for (let i = i0, e = i0 + (a1 - a0); i < e; i++, fw++, fs++, fn++) {
          const cw = cFx[fw];
          const ce = cFx[fw + 1];
          const cs = cFz[fs];
          const cn = cFz[fn];
          const dw = cw > 0 ? i - 1 : i;
          const de = ce > 0 ? i : i + 1;
          const ds = cs > 0 ? i - nx : i;
          const dn = cn > 0 ? i : i + nx;
          let v = src[off + i];
          v += cw * src[off + dw];
          v -= ce * src[off + de];
          v += cs * src[off + ds];
          v -= cn * src[off + dn];
          dst[off + i] = v;
          v = src[m + i];
          v += cw * src[m + dw];
          v -= ce * src[m + de];
          v += cs * src[m + ds];
          v -= cn * src[m + dn];
          dst[m + i] = v;
          v = src[b2 + i];
          v += cw * src[b2 + dw];
          v -= ce * src[b2 + de];
          v += cs * src[b2 + ds];
          v -= cn * src[b2 + dn];
          dst[b2 + i] = v;
        }
      } else {
        for (let a = a0, b = 4 * a0; a < a1; a++, b += 4) {
          const i = active[a];
          let v0 = src[off + i];
          let v1 = src[m + i];
          let v2 = src[b2 + i];
          let f = cellFaces[b];
          if (f >= 0) {
            const c = cFx[f];
            const d = c > 0 ? i - 1 : i;
            v0 += c * src[off + d];
            v1 += c * src[m + d];
            v2 += c * src[b2 + d];
          }
          f = cellFaces[b + 1];
          if (f >= 0) {
            const c = cFx[f];
            const d = c > 0 ? i : i + 1;
            v0 -= c * src[off + d];
            v1 -= c * src[m + d];
            v2 -= c * src[b2 + d];
          }
          f = cellFaces[b + 2];
          if (f >= 0) {
            const c = cFz[f];
            const d = c > 0 ? i - nx : i;
            v0 += c * src[off + d];
            v1 += c * src[m + d];
            v2 += c * src[b2 + d];
          }
          f = cellFaces[b + 3];
          if (f >= 0) {
            const c = cFz[f];
            const d = c > 0 ? i : i + nx;
            v0 -= c * src[off + d];
            v1 -= c * src[m + d];
            v2 -= c * src[b2 + d];
          }
          dst[off + i] = v0;
          dst[m + i] = v1;
          dst[b2 + i] = v2;
        }
      }
    }
  }

  /** Colour C = Q/P of one cell (top layer by default) into out; a cell with no weight shows
   * the mean colour (`mean`, when a pass over many cells has worked it out once with
   * meanColour; else worked out here). Clamped to the range of colours that have entered. */
  colourAt(ix: number, iz: number, out: Float64Array | number[], layer = 0, mean: ArrayLike<number> | null = null): void {
    const i = this.resolve(ix, iz);
    const j = i < 0 ? -1 : i + this.n2 * clampLayer(layer, this.layers);
    if (j < 0 || !(this.p[j] > 1e-300)) {
      if (mean) for (let k = 0; k < this.channels; k++) out[k] = mean[k];
      else this.meanColour(out);
      return;
    }
    const pj = this.p[j];
    for (let k = 0; k < this.channels; k++) out[k] = this.clampToPalette(k, this.q[k * this.n3 + j] / pj);
  }

  /** Writes the top layer's colour of every cell, K values per cell interleaved (out[K·i + k],
   * i = ix + nx·iz), for a view texture; closed or empty cells show the mean colour. */
  writeTopColours(out: Float32Array | Float64Array): void {
    const K = this.channels;
    const mean = this.meanScratch;
    this.meanColour(mean);
    const { p, q, n3, mask } = this;
    for (let i = 0; i < this.n2; i++) {
      const pi = p[i];
      if (mask[i] && pi > 1e-300) for (let k = 0; k < K; k++) out[K * i + k] = this.clampToPalette(k, q[k * n3 + i] / pi);
      else for (let k = 0; k < K; k++) out[K * i + k] = mean[k];
    }
  }

  /** ΣP, including anything held while no cell was active */
  totalP(): number {
    return this.latticeP() + this.reserveP;
  }

  /** ΣQ_k */
  totalQ(k: number): number {
    const { q, n3 } = this;
    let s = 0;
    for (let j = k * n3, e = j + n3; j < e; j++) s += q[j];
    return s + this.reserveQ[k];
  }

  /**
   * Moves every cell's colour a fraction f (0..1) of the way to `mean` (per channel, per unit
   * weight): Q ← Q + f (mean·P − Q), the weights P unchanged. With `mean` the mean over every
   * lattice that shares the liquid, the sum of ΣQ over them is kept (inverting a stoppered flask).
   */
  relaxToward(mean: ArrayLike<number>, f: number): void {
    const { p, q, n3 } = this;
    for (let k = 0; k < this.channels; k++) {
      const m = mean[k];
      const o = k * n3;
      for (let j = 0; j < n3; j++) q[o + j] += f * (m * p[j] - q[o + j]);
      this.reserveQ[k] += f * (m * this.reserveP - this.reserveQ[k]);
    }
  }

  private latticeP(): number {
    let s = 0;
    for (let j = 0; j < this.n3; j++) s += this.p[j];
    return s;
  }

  /** ΣQ/ΣP into out (zeros when there is no weight) */
  meanColour(out: Float64Array | number[]): void {
    const P = this.totalP();
    for (let k = 0; k < this.channels; k++) out[k] = P > 0 ? this.clampToPalette(k, this.totalQ(k) / P) : 0;
  }

  /** 1 − σ/σ₀ ∈ [0, 1]: σ² = Σ_k Σ_j P_j (C_jk − C̄_k)² / ΣP, the weight-weighted variance of colour,
   * and σ₀² = Σ_k (hi_k − C̄_k)(C̄_k − lo_k), the variance of the fully segregated state with the
   * same mean, [lo, hi] being the range of the colours that have entered (Bhatia–Davis bound,
   * so σ ≤ σ₀). 1 for a uniform colour, 0 for unmixed blobs. */
  mixedness(): number {
    const P = this.latticeP();
    if (!(P > 0)) return 1;
    const { p, q, n3 } = this;
    let v = 0;
    let v0 = 0;
    for (let k = 0; k < this.channels; k++) {
      let qs = 0;
      for (let j = k * n3, e = j + n3; j < e; j++) qs += q[j];
      const m = qs / P;
      let s = 0;
      const o = k * n3;
      for (let j = 0; j < n3; j++) {
        const pj = p[j];
        if (pj > 1e-300) {
          const dq = q[o + j] - m * pj;
          s += (dq * dq) / pj;
        }
      }
      v += s / P;
      // The segregated variance, floored at an invisible spread (MIXEDNESS_COLOUR_TOL of the
      // colour's own size): rounding in the weights of one colour is not a mix.
      const bd = this.hi[k] > this.lo[k] ? Math.max(0, (this.hi[k] - m) * (m - this.lo[k])) : 0;
      const tol = MIXEDNESS_COLOUR_TOL * Math.max(Math.abs(this.hi[k]), Math.abs(this.lo[k]), Math.abs(m), 1e-9);
      v0 += Math.max(bd, tol * tol);
    }
    if (!(v0 > 0)) return 1;
    const ratio = Math.sqrt(v / v0);
    // below 1e-6 of the invisible spread (1e-10 of the colour) is rounding: a uniform colour is exactly 1
    if (!(ratio > 1e-6)) return 1;
    const r = 1 - ratio;
    return r > 0 ? Math.min(1, r) : 0;
  }

  /** Changes the active cells (level or cross-section changed), conserving ΣP and ΣQ exactly:
   * a cell that closes hands its P and Q to the nearest cell still open (same layer); a cell
   * that opens shares equally with its nearest previously open cell, so it starts with the
   * local colour and the local weight density. No weight is created: to follow a volume
   * change, call scaleTo / inject after this. */
  remask(newMask: ArrayLike<number>): void {
    const { n2, n3, layers, channels: K, p, q, mask } = this;
    const nearOld = this.bfsNearest;
    const hadActive = nearestFrom(mask, this.nx, this.nz, nearOld, this.bfsQueue);
    const dep = this.dependents;
    dep.fill(0);
    // cells that open: count how many share each old source
    let opening = 0;
    for (let i = 0; i < n2; i++) {
      if (newMask[i] && !mask[i]) {
        opening++;
        if (hadActive) dep[nearOld[i]]++;
      }
    }
    if (opening > 0 && hadActive) {
      for (let i = 0; i < n2; i++) {
        if (!(newMask[i] && !mask[i])) continue;
        const s = nearOld[i];
        const parts = dep[s] + 1;
        for (let l = 0; l < layers; l++) {
          const js = s + n2 * l;
          const ji = i + n2 * l;
          p[ji] = p[js] / parts;
          for (let k = 0; k < K; k++) q[k * n3 + ji] = q[k * n3 + js] / parts;
        }
      }
      // the sources keep the remainder (exact bookkeeping)
      for (let s = 0; s < n2; s++) {
        if (dep[s] === 0) continue;
        const parts = dep[s] + 1;
        for (let l = 0; l < layers; l++) {
          const js = s + n2 * l;
          p[js] -= (p[js] / parts) * (parts - 1);
          for (let k = 0; k < K; k++) q[k * n3 + js] -= (q[k * n3 + js] / parts) * (parts - 1);
        }
      }
    }
    for (let i = 0; i < n2; i++) mask[i] = newMask[i] ? 1 : 0;
    const hasActive = nearestFrom(mask, this.nx, this.nz, this.nearest, this.bfsQueue);
    // cells that closed hand everything to the nearest open cell (or the reserve)
    for (let i = 0; i < n2; i++) {
      if (mask[i]) continue;
      const t = this.nearest[i];
      for (let l = 0; l < layers; l++) {
        const ji = i + n2 * l;
        if (p[ji] === 0 && !this.anyQ(ji)) continue;
        if (hasActive) p[t + n2 * l] += p[ji];
        else this.reserveP += p[ji];
        p[ji] = 0;
        for (let k = 0; k < K; k++) {
          const o = k * n3;
          if (hasActive) q[o + t + n2 * l] += q[o + ji];
          else this.reserveQ[k] += q[o + ji];
          q[o + ji] = 0;
        }
      }
    }
    this.rebuild();
    // weight held while nothing was open spreads evenly over what has opened
    if (this.activeCount > 0 && (this.reserveP !== 0 || this.reserveQ.some((v) => v !== 0))) {
      const cells = this.activeCount * layers;
      for (let a = 0; a < this.activeCount; a++) {
        for (let l = 0; l < layers; l++) {
          const j = this.active[a] + n2 * l;
          p[j] += this.reserveP / cells;
          for (let k = 0; k < K; k++) q[k * n3 + j] += this.reserveQ[k] / cells;
        }
      }
      this.reserveP = 0;
      this.reserveQ.fill(0);
    }
  }

  private anyQ(j: number): boolean {
    for (let k = 0; k < this.channels; k++) if (this.q[k * this.n3 + j] !== 0) return true;
    return false;
  }

  private rebuild(): void {
    // the scratch time level must hold nothing in closed cells (the steps only write open ones)
    this.pNext.fill(0);
    this.qNext.fill(0);
    const t = buildNeighbourTables(this.mask, this.nx, this.nz, this.active, this.nbr, this.xFaces, this.zFaces);
    this.activeCount = t.active;
    this.xFaceCount = t.xFaces;
    this.zFaceCount = t.zFaces;
    this.segCount = buildSegments(this.active, this.nbr, t.active, this.nx, this.seg);
    const { xFaceOf, zFaceOf, cellFaces, active, nbr, nx } = this;
    xFaceOf.fill(-1);
    zFaceOf.fill(-1);
    for (let f = 0; f < t.xFaces; f++) xFaceOf[this.xFaces[f]] = f;
    for (let f = 0; f < t.zFaces; f++) zFaceOf[this.zFaces[f]] = f;
    for (let a = 0, b = 0; a < t.active; a++, b += 4) {
      const i = active[a];
      cellFaces[b] = nbr[b + 1] !== i ? xFaceOf[i - 1] : -1;
      cellFaces[b + 1] = nbr[b] !== i ? xFaceOf[i] : -1;
      cellFaces[b + 2] = nbr[b + 3] !== i ? zFaceOf[i - nx] : -1;
      cellFaces[b + 3] = nbr[b + 2] !== i ? zFaceOf[i] : -1;
    }
    nearestFrom(this.mask, this.nx, this.nz, this.nearest, this.bfsQueue);
  }

  /** the active 2-D cell for (ix, iz): itself, or the nearest active one; −1 if none */
  private resolve(ix: number, iz: number): number {
    if (this.activeCount === 0) return -1;
    const x = Math.min(this.nx - 1, Math.max(0, Number.isFinite(ix) ? Math.round(ix) : 0));
    const z = Math.min(this.nz - 1, Math.max(0, Number.isFinite(iz) ? Math.round(iz) : 0));
    const i = x + this.nx * z;
    return this.mask[i] ? i : this.nearest[i];
  }

  /** Widens the range of colours this lattice has seen by another lattice's (for colour that
   * arrives by exchange with it, e.g. the interior plane's couple()). */
  sharePaletteWith(other: SurfaceLattice): void {
    const K = Math.min(this.channels, other.channels);
    for (let k = 0; k < K; k++) {
      const lo = Math.min(this.lo[k], other.lo[k]);
      const hi = Math.max(this.hi[k], other.hi[k]);
      this.lo[k] = other.lo[k] = lo;
      this.hi[k] = other.hi[k] = hi;
    }
  }

  /** Whether channel k has ever held anything: a channel every entry had at 0 is 0 in both
   * buffers everywhere, so diffusion and advection skip it (a container holding 2 of 9
   * primaries moves 2 fraction fields, not 9). */
  isLive(k: number): boolean {
    return !(this.lo[k] >= 0 && this.hi[k] <= 0);
  }

  private widenPalette(c: ArrayLike<number>): void {
    for (let k = 0; k < this.channels; k++) {
      const v = channel(c, k);
      if (v < this.lo[k]) this.lo[k] = v;
      if (v > this.hi[k]) this.hi[k] = v;
    }
  }

  private clampToPalette(k: number, v: number): number {
    if (!Number.isFinite(v)) return this.lo[k] <= this.hi[k] ? this.lo[k] : 0;
    if (!(this.lo[k] <= this.hi[k])) return v;
    return Math.min(this.hi[k], Math.max(this.lo[k], v));
  }
}

function finiteNonNeg(v: number): number {
  return Number.isFinite(v) && v > 0 ? v : 0;
}

function finite0(v: number | undefined): number {
  return v !== undefined && Number.isFinite(v) ? v : 0;
}

/** channel k of a colour, 0 if missing or not finite */
export function channel(c: ArrayLike<number>, k: number): number {
  const v = k < c.length ? c[k] : 0;
  return Number.isFinite(v) ? v : 0;
}

function clampLayer(l: number, layers: number): number {
  return Number.isFinite(l) ? Math.min(layers - 1, Math.max(0, Math.round(l))) : 0;
}
