/**
 * A Solution: a volume of water (L) and the amounts (mol) of the tableau components
 * dissolved in it, as a Float64Array indexed like SYSTEM.componentIds. Mixing adds
 * volumes and moles; taking a fraction scales both. Because every element and the
 * charge are linear in the component amounts, mixing conserves them exactly (up to
 * floating-point rounding of the sums). Volumes are taken as additive (no excess
 * volume of mixing); this is documented in docs/chemistry.md.
 * Units: volume_L in L, amounts_mol in mol, concentrations in mol/L.
 */
import { SYSTEM } from './database';

const N = SYSTEM.nComp;
const NE = SYSTEM.elements.length;

export class Solution {
  volume_L: number;
  readonly amounts_mol: Float64Array;

  constructor(volume_L = 0, amounts_mol?: Float64Array) {
    if (!(volume_L >= 0) || !Number.isFinite(volume_L)) throw new Error(`Solution: volume must be a finite number ≥ 0, got ${volume_L}`);
    this.volume_L = volume_L;
    this.amounts_mol = amounts_mol ? Float64Array.from(amounts_mol) : new Float64Array(N);
    if (this.amounts_mol.length !== N) throw new Error(`Solution: expected ${N} component amounts, got ${this.amounts_mol.length}`);
  }

  static empty(): Solution {
    return new Solution(0);
  }

  static water(volume_L: number): Solution {
    return new Solution(volume_L);
  }

  /** Build from a record of component id → mol. */
  static fromAmounts(volume_L: number, amounts: Readonly<Record<string, number>>): Solution {
    const s = new Solution(volume_L);
    for (const [id, n] of Object.entries(amounts)) {
      const j = SYSTEM.componentIndex.get(id);
      if (j === undefined) throw new Error(`Solution: unknown component "${id}"`);
      s.amounts_mol[j] += n;
    }
    return s;
  }

  clone(): Solution {
    return new Solution(this.volume_L, this.amounts_mol);
  }

  /** A new Solution holding a and b together. */
  static mix(a: Solution, b: Solution): Solution {
    return a.clone().add(b);
  }

  /** Pour `other` into this one (in place). Returns this. */
  add(other: Solution, fraction = 1): this {
    this.volume_L += other.volume_L * fraction;
    const a = this.amounts_mol;
    const o = other.amounts_mol;
    for (let j = 0; j < N; j++) a[j] += o[j] * fraction;
    return this;
  }

  /** A new Solution that is `fraction` (0..1) of this one; this one is unchanged. */
  portion(fraction: number): Solution {
    const f = clampFraction(fraction);
    return new Solution(0).add(this, f);
  }

  /** Remove `fraction` of this Solution and return it (mass is conserved: this + returned = before). */
  take(fraction: number): Solution {
    const f = clampFraction(fraction);
    const out = new Solution(this.volume_L * f);
    const a = this.amounts_mol;
    for (let j = 0; j < N; j++) {
      const moved = a[j] * f;
      out.amounts_mol[j] = moved;
      a[j] -= moved;
    }
    this.volume_L -= out.volume_L;
    return out;
  }

  /** Total concentrations (mol/L) into `out`; zeros for an empty solution. */
  concentrations(out: Float64Array = new Float64Array(N)): Float64Array {
    const v = this.volume_L;
    for (let j = 0; j < N; j++) out[j] = v > 0 ? this.amounts_mol[j] / v : 0;
    return out;
  }

  /** Amount of one component (mol) by id. */
  amountOf(componentId: string): number {
    const j = SYSTEM.componentIndex.get(componentId);
    if (j === undefined) throw new Error(`Solution: unknown component "${componentId}"`);
    return this.amounts_mol[j];
  }

  /** Net charge, mol of elementary charges (0 for anything made from the stockroom). */
  charge_mol(): number {
    let q = 0;
    for (let j = 0; j < N; j++) q += this.amounts_mol[j] * SYSTEM.componentCharge[j];
    return q;
  }

  /** mol of each element (relative to water: NaOH counts H −1), keyed by symbol. */
  elements_mol(): Record<string, number> {
    const out: Record<string, number> = {};
    for (let e = 0; e < NE; e++) {
      let n = 0;
      for (let j = 0; j < N; j++) n += this.amounts_mol[j] * SYSTEM.componentElements[j * NE + e];
      out[SYSTEM.elements[e]] = n;
    }
    return out;
  }
}

function clampFraction(f: number): number {
  if (!Number.isFinite(f)) throw new Error(`Solution: fraction must be finite, got ${f}`);
  return f < 0 ? 0 : Math.min(f , 1);
}
