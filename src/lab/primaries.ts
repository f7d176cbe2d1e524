// The primary solutions of an experiment (docs/chemistry-in-the-liquid.md): every liquid in a
// run is a mix of them — each container's initial contents, each dropper's solution, the
// faucet's water. The world carries K = 3 + P tracers: 0..2 the dye (dye.ts), 3 + j the volume
// (m³) of primary j. Component moles are linear in those volumes (reactions never change
// component totals), so a container's chemistry is Σ_j V_j · c_j. Equal primaries (same
// composition and dye) share one channel. Units: m³, mol/m³ (= mM), optical density.

import { makeStock, Solution, SYSTEM } from '../chem/index';
import { hexToDye } from '../liquid/dye';
import { COLOUR_CHANNELS } from '../liquid/mixing';

/** One ingredient of a primary: a stockroom id, its concentration (mol/L, null: the stockroom's) and volume (m³). */
export interface PrimaryPart {
  readonly solution: string;
  readonly concM: number | null;
  readonly volume: number;
}

export interface Primary {
  readonly index: number;
  /** who registered it first (a container, a dropper, the faucet), for reports */
  readonly label: string;
  /** one litre of it */
  readonly perLitre: Solution;
  /** component concentrations, mol per m³ (SYSTEM.componentIds order) */
  readonly conc_mol_m3: Float64Array;
  /** dye optical densities (0 where the file gave no colour: chemistry gives the colour) */
  readonly dye: readonly [number, number, number];
}

export class PrimaryTable {
  readonly list: Primary[] = [];
  private readonly byKey = new Map<string, number>();

  /** Registers the mix of `parts` with dye colour `color` ('#rrggbb' or null); returns its index. Empty parts (no volume) give −1. */
  add(label: string, parts: readonly PrimaryPart[], color: string | null): number {
    const mix = Solution.empty();
    for (const p of parts) if (p.volume > 0) mix.add(makeStock(p.solution, { volume_mL: p.volume * 1e6, conc_M: p.concM ?? undefined }));
    if (!(mix.volume_L > 0)) return -1;
    const perLitre = new Solution(1);
    for (let j = 0; j < SYSTEM.nComp; j++) perLitre.amounts_mol[j] = mix.amounts_mol[j] / mix.volume_L;
    const d = color ? hexToDye(color) : [0, 0, 0];
    const dye: [number, number, number] = [d[0], d[1], d[2]];
    const key = `${Array.from(perLitre.amounts_mol, (v) => v.toPrecision(12)).join(',')}|${dye.map((v) => v.toPrecision(12)).join(',')}`;
    const known = this.byKey.get(key);
    if (known !== undefined) return known;
    const index = this.list.length;
    const conc = new Float64Array(SYSTEM.nComp);
    for (let j = 0; j < SYSTEM.nComp; j++) conc[j] = perLitre.amounts_mol[j] * 1e3;
    this.list.push({ index, label, perLitre, conc_mol_m3: conc, dye });
    this.byKey.set(key, index);
    return index;
  }

  get size(): number {
    return this.list.length;
  }

  /** K = 3 + P tracers for the world. */
  get tracers(): number {
    return COLOUR_CHANNELS + this.list.length;
  }

  /** Per-m³ tracer concentrations of pure primary j (dye, then 1 at 3 + j), for spawns and initial contents; zeros for j < 0. */
  tracerConc(j: number, out: Float64Array = new Float64Array(this.tracers)): Float64Array {
    out.fill(0);
    if (j < 0) return out;
    const p = this.list[j];
    for (let k = 0; k < COLOUR_CHANNELS; k++) out[k] = p.dye[k];
    out[COLOUR_CHANNELS + j] = 1;
    return out;
  }

  /** Component moles of liquid holding primary volumes tracer[3 + j] (m³), into amounts (mol). */
  amountsOf(tracer: ArrayLike<number>, amounts: Float64Array): void {
    amounts.fill(0);
    const n = SYSTEM.nComp;
    for (let j = 0; j < this.list.length; j++) {
      const v = tracer[COLOUR_CHANNELS + j];
      if (v === 0) continue;
      const c = this.list[j].conc_mol_m3;
      for (let i = 0; i < n; i++) amounts[i] += v * c[i];
    }
  }
}
