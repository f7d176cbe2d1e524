// The primary solutions of an experiment (docs/chemistry-in-the-liquid.md): every liquid in a
// run is a mix of them — each container's initial contents, each dropper's solution, the
// faucet's water. The world carries K = 3 + P + N tracers: 0..2 the dye (dye.ts), 3 + j the volume
// (m³) of primary j, then N named channels registered after the primaries (addChannel: a slow
// process's extent, mol, docs/kinetics.md; other well-mixed quantities). Equilibrium
// never changes component totals; a slow process does, by ν per mol of its extent ξ, so a
// container's chemistry is Σ_j V_j · c_j + Σ_r ξ_r · ν_r. Only the dye and the primaries ride on
// the colour lattices (latticeChannels); named channels are carried well mixed. Equal primaries
// (same composition and dye) share one channel. Units: m³, mol/m³ (= mM), optical density, mol.

import { makeStock, Solution, SYSTEM } from '../chem/index';
import { hexToDye } from '../liquid/dye';
import { COLOUR_CHANNELS } from '../liquid/mixing';

const H_INDEX = SYSTEM.componentIndex.get('H+') ?? -1;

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

/** A tracer channel after the primaries: its index, and ν (mol of each component per unit, SYSTEM order) or null. */
export interface NamedChannel {
  readonly name: string;
  readonly index: number;
  readonly nu: Float64Array | null;
}

export class PrimaryTable {
  readonly list: Primary[] = [];
  /** the named channels (extents first as registered), in index order */
  readonly channels: NamedChannel[] = [];
  private readonly byKey = new Map<string, number>();
  private readonly byName = new Map<string, NamedChannel>();
  /** the channels with a stoichiometry (extents), for amountsOf */
  private readonly extents: NamedChannel[] = [];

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
    if (this.channels.length) throw new Error(`PrimaryTable: primary ${JSON.stringify(label)} registered after the named channels`);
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

  /** K = 3 + P + N tracers for the world. */
  get tracers(): number {
    return COLOUR_CHANNELS + this.list.length + this.channels.length;
  }

  /** the channels the colour lattices carry: the dye and the primaries (3 + P) */
  get latticeChannels(): number {
    return COLOUR_CHANNELS + this.list.length;
  }

  /**
   * Registers a named channel after the primaries (before the world is built); `stoich`
   * (component id → mol per unit of the channel) makes it count in the component totals.
   * Returns its tracer index; a name registered twice returns the first.
   */
  addChannel(name: string, stoich: Readonly<Record<string, number>> | null = null): number {
    const known = this.byName.get(name);
    if (known) return known.index;
    let nu: Float64Array | null = null;
    if (stoich) {
      nu = new Float64Array(SYSTEM.nComp);
      for (const [id, v] of Object.entries(stoich)) {
        const i = SYSTEM.componentIndex.get(id);
        if (i === undefined) throw new Error(`PrimaryTable: channel ${JSON.stringify(name)} names an unknown component ${JSON.stringify(id)}`);
        nu[i] += v;
      }
    }
    const ch: NamedChannel = { name, index: this.tracers, nu };
    this.channels.push(ch);
    this.byName.set(name, ch);
    if (nu) this.extents.push(ch);
    return ch.index;
  }

  /** the tracer index of a named channel, or −1 */
  channel(name: string): number {
    return this.byName.get(name)?.index ?? -1;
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

  /**
   * Component moles of liquid holding primary volumes tracer[3 + j] (m³) and extents (mol), into
   * amounts (mol): Σ_j V_j·c_j + Σ_r ξ_r·ν_r. With extents, a total other than the proton
   * component's (which may be negative: an excess of OH⁻) is never below zero — a pour that takes
   * its primaries from a lattice region and its extents well mixed can leave a sliver of rounding.
   * `clamp` false: the raw sum (for drift accounts, which are differences).
   */
  amountsOf(tracer: ArrayLike<number>, amounts: Float64Array, clamp = true): void {
    amounts.fill(0);
    const n = SYSTEM.nComp;
    for (let j = 0; j < this.list.length; j++) {
      const v = tracer[COLOUR_CHANNELS + j];
      if (v === 0) continue;
      const c = this.list[j].conc_mol_m3;
      for (let i = 0; i < n; i++) amounts[i] += v * c[i];
    }
    const ext = this.extents;
    if (ext.length === 0) return;
    for (let r = 0; r < ext.length; r++) {
      const x = tracer[ext[r].index];
      if (x === 0) continue;
      const nu = ext[r].nu!;
      for (let i = 0; i < n; i++) amounts[i] += x * nu[i];
    }
    if (clamp) for (let i = 0; i < n; i++) if (i !== H_INDEX && amounts[i] < 0) amounts[i] = 0;
  }
}
