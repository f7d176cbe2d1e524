/**
 * Per-container colour lookup for the liquid lattice ("local colour").
 *
 * The lattice transports conserved mixing fractions f_k of up to four source
 * solutions (Σ f_k = 1), never RGB. The local composition of a cell is
 *   c(f) = Σ_k f_k · c_k        (c_k = source k's amounts / volume, mol/L),
 * and its colour is the full chemistry (speciate → spectrum → sRGB) of that mixture.
 * Solving per cell per frame is too dear, so this table samples the colour on a grid
 * over (f_1 … f_{n−1}) (f_0 = 1 − Σ) and interpolates multilinearly. Nodes are
 * geometric near 0 and 1 (from 1e-4) and linear between, because the chemistry is
 * sharpest where a little of one source meets a lot of another:
 * the last drop of titrant is a fraction ~1e-3 of the beaker, and at the endpoint
 * that fraction decides pink or colourless. Nodes are solved lazily on first use
 * (warm-started from the previous node), so a rebuild costs nothing up front.
 * Output per lookup: linear sRGB r, g, b and turbidity t (all 0..1), with the
 * precipitate taken as fully suspended at the local equilibrium.
 */
import { speciationColourInto } from './colour';
import { SYSTEM } from './database';
import { Solution } from './solution';
import { Speciation } from './speciation';
import { Speciator } from './speciator';

export const MAX_SOURCES = 4;
/** Default node count per axis by number of sources (1..4). */
const DEFAULT_NODES = [1, 65, 25, 13];
const END_MIN = 1e-4; // smallest non-zero node: a drop in ~0.5 L
const END_MAX = 0.05; // geometric nodes up to here, linear from 0.1 to 0.9

/**
 * Node fractions along one axis (n ≥ 2): 0, geometric from 1e-4 to 0.05, linear from 0.1 to
 * 0.9, the mirror image towards 1, and 1. Dense where the chemistry is sharp (a little
 * of one source in a lot of another), even in the middle.
 */
export function lutNodes(n: number): Float64Array {
  const out = new Float64Array(n);
  if (n < 6) {
    for (let i = 0; i < n; i++) out[i] = i / (n - 1);
    return out;
  }
  const k = Math.max(1, Math.floor((n - 1) / 4)); // geometric nodes per end
  const m = n - 2 - 2 * k; // linear nodes in the middle
  const geo = (i: number) => (k === 1 ? 0.01 : END_MIN * (END_MAX / END_MIN) ** (i / (k - 1)));
  let w = 0;
  out[w++] = 0;
  for (let i = 0; i < k; i++) out[w++] = geo(i);
  for (let i = 0; i < m; i++) out[w++] = m === 1 ? 0.5 : 0.1 + (0.8 * i) / (m - 1);
  for (let i = k - 1; i >= 0; i--) out[w++] = 1 - geo(i);
  out[w] = 1;
  return out;
}

export interface MixtureLutOptions {
  /** Optical path for the colour, m (e.g. the container's diameter). */
  readonly pathLength_m: number;
  /** Nodes per fraction axis (default 65 / 25 / 13 for 2 / 3 / 4 sources). */
  readonly nodes?: number;
}

export class MixtureColourLUT {
  readonly pathLength_m: number;
  private nSources = 0;
  private dims = 0;
  private nodes = 1;
  private axis: Float64Array = new Float64Array(1);
  private conc: Float64Array = new Float64Array(0);
  private table: Float32Array = new Float32Array(0);
  private done: Uint8Array = new Uint8Array(0);
  private readonly opts: MixtureLutOptions;
  private readonly speciator = new Speciator();
  private readonly spec = new Speciation();
  private readonly mix = new Solution(1);
  private readonly rgb = new Float64Array(3);
  private readonly base = new Int32Array(MAX_SOURCES);
  private readonly frac = new Float64Array(MAX_SOURCES);
  private readonly nodeFrac = new Float64Array(MAX_SOURCES);
  /** Nodes solved since the last setSources (for budgeting and tests). */
  solvedNodes = 0;

  constructor(sources: readonly Solution[], opts: MixtureLutOptions) {
    this.opts = opts;
    this.pathLength_m = opts.pathLength_m;
    this.setSources(sources);
  }

  /** Replace the sources (e.g. when a new solution enters the container); clears the table. */
  setSources(sources: readonly Solution[]): void {
    const n = sources.length;
    if (n < 1 || n > MAX_SOURCES) throw new Error(`MixtureColourLUT: 1 to ${MAX_SOURCES} sources, got ${n}`);
    this.nSources = n;
    this.dims = n - 1;
    this.nodes = this.dims === 0 ? 1 : Math.max(2, this.opts.nodes ?? DEFAULT_NODES[this.dims]);
    this.axis = lutNodes(Math.max(2, this.nodes));
    const nc = SYSTEM.nComp;
    this.conc = new Float64Array(n * nc);
    sources.forEach((s, k) => {
      s.concentrations(this.conc.subarray(k * nc, (k + 1) * nc));
    });
    const count = this.nodes ** this.dims;
    this.table = new Float32Array(count * 4);
    this.done = new Uint8Array(count);
    this.solvedNodes = 0;
  }

  /**
   * Colour of the local mixture with fractions f (length = number of sources; they are
   * normalised by their sum). Writes [r, g, b, turbidity] (linear) at out[offset..].
   */
  lookup(fractions: ArrayLike<number>, out: Float32Array | Float64Array | number[], offset = 0): void {
    const d = this.dims;
    let sum = 0;
    for (let k = 0; k < this.nSources; k++) sum += Math.max(fractions[k] , 0);
    const axis = this.axis;
    const t = this.frac;
    for (let a = 0; a < d; a++) {
      const f = sum > 0 && fractions[a + 1] > 0 ? Math.min(1, fractions[a + 1] / sum) : 0;
      let lo = 0;
      let hi = this.nodes - 1;
      while (hi - lo > 1) {
        const mid = (lo + hi) >> 1;
        if (axis[mid] <= f) lo = mid;
        else hi = mid;
      }
      this.base[a] = lo;
      t[a] = (f - axis[lo]) / (axis[hi] - axis[lo]);
    }
    out[offset] = 0;
    out[offset + 1] = 0;
    out[offset + 2] = 0;
    out[offset + 3] = 0;
    const corners = 1 << d;
    for (let c = 0; c < corners; c++) {
      let w = 1;
      let idx = 0;
      for (let a = d - 1; a >= 0; a--) {
        const hi = (c >> a) & 1;
        w *= hi ? t[a] : 1 - t[a];
        idx = idx * this.nodes + this.base[a] + hi;
      }
      if (w === 0) continue;
      if (!this.done[idx]) this.solveNode(idx);
      const o = idx * 4;
      out[offset] += w * this.table[o];
      out[offset + 1] += w * this.table[o + 1];
      out[offset + 2] += w * this.table[o + 2];
      out[offset + 3] += w * this.table[o + 3];
    }
  }

  /** Solve every node now (e.g. during a loading screen). */
  prefill(): void {
    for (let i = 0; i < this.done.length; i++) if (!this.done[i]) this.solveNode(i);
  }

  private solveNode(idx: number): void {
    const nc = SYSTEM.nComp;
    const fk = this.nodeFrac;
    let rest = idx;
    let sum = 0;
    for (let a = 0; a < this.dims; a++) {
      const i = rest % this.nodes;
      rest = (rest - i) / this.nodes;
      fk[a + 1] = this.axis[i];
      sum += fk[a + 1];
    }
    if (sum > 1) for (let a = 1; a <= this.dims; a++) fk[a] /= sum; // outside the simplex: clamp to its face
    fk[0] = Math.max(0, 1 - Math.min(1, sum));
    const amounts = this.mix.amounts_mol;
    amounts.fill(0);
    for (let k = 0; k < this.nSources; k++) {
      const w = fk[k];
      if (w === 0) continue;
      for (let j = 0; j < nc; j++) amounts[j] += w * this.conc[k * nc + j];
    }
    const warm = this.solvedNodes > 0 && this.spec.converged ? this.spec : null;
    this.speciator.solve(this.mix, this.spec, { warm });
    if (!this.spec.converged && warm) this.speciator.solve(this.mix, this.spec);
    const rgb = this.rgb;
    const turb = speciationColourInto(this.spec, this.pathLength_m, rgb);
    const o = idx * 4;
    this.table[o] = rgb[0];
    this.table[o + 1] = rgb[1];
    this.table[o + 2] = rgb[2];
    this.table[o + 3] = turb;
    this.done[idx] = 1;
    this.solvedNodes++;
  }
}
