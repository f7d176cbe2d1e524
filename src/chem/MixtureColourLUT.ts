/**
 * Per-container colour lookup for the liquid lattice ("local colour").
 *
 * The lattice transports conserved mixing fractions f_k of up to four source
 * solutions (Σ f_k = 1), never RGB. The local composition of a cell is
 *   c(f) = Σ_k f_k · c_k        (c_k = source k's amounts / volume, mol/L),
 * and its colour is the full chemistry (speciate → spectrum → sRGB) of that mixture.
 * Solving per cell per frame is too dear, so this table samples the colour on a grid
 * over (f_1 … f_{n−1}) (f_0 = 1 − Σ) and interpolates multilinearly. Nodes are
 * logit-spaced, dense near 0 and 1, because the chemistry is most nonlinear there:
 * the last drop of titrant is a fraction ~1e-3 of the beaker, and at the endpoint
 * that fraction decides pink or colourless. Nodes are solved lazily on first use
 * (warm-started from the previous node), so a rebuild costs nothing up front.
 * Output per lookup: linear sRGB r, g, b and turbidity t (all 0..1), with the
 * precipitate taken as fully suspended at the local equilibrium.
 */
import { speciationColourInto } from './colour';
import { SYSTEM } from './database';
import { Solution } from './Solution';
import { Speciation } from './Speciation';
import { Speciator } from './Speciator';

export const MAX_SOURCES = 4;
/** Default node count per axis by number of sources (1..4). */
const DEFAULT_NODES = [1, 65, 25, 13];
const LOGIT_SPAN = 9; // nodes span f ≈ 1e-4 … 1 − 1e-4 between the exact ends 0 and 1
const SIG_LO = 1 / (1 + Math.exp(LOGIT_SPAN));
const SIG_RANGE = 1 - 2 * SIG_LO;

/** Node coordinate s ∈ [0, 1] → fraction f ∈ [0, 1]. */
export function nodeFraction(s: number): number {
  const sig = 1 / (1 + Math.exp(-LOGIT_SPAN * (2 * s - 1)));
  return Math.min(1, Math.max(0, (sig - SIG_LO) / SIG_RANGE));
}

/** Inverse of nodeFraction. */
export function fractionNode(f: number): number {
  const sig = Math.min(1 - 1e-300, Math.max(1e-300, f * SIG_RANGE + SIG_LO));
  return Math.min(1, Math.max(0, (Math.log(sig / (1 - sig)) / LOGIT_SPAN + 1) / 2));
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
    const last = this.nodes - 1;
    const t = this.frac;
    for (let a = 0; a < d; a++) {
      const f = sum > 0 && fractions[a + 1] > 0 ? fractions[a + 1] / sum : 0;
      const u = fractionNode(f) * last;
      const i = Math.min(last - 1, Math.floor(u));
      this.base[a] = i;
      t[a] = u - i;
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
      fk[a + 1] = nodeFraction(i / (this.nodes - 1));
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
