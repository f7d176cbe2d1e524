// Which slow processes a run carries (docs/kinetics.md): of the registry
// (src/chem/kinetics RATE_PROCESSES), those whose required components some primary of the run
// holds, each given one extent tracer channel (mol) on the PrimaryTable, named 'extent:<id>'.
// A bench without carbonate, ammonia, … carries no extra channel. Also the gases those processes
// release, each with its own account (gas_mol). Units: mol.

import { SYSTEM } from '../chem/index';
import { RATE_PROCESSES, type RateProcess, requiredComponents } from '../chem/kinetics/index';
import type { PrimaryTable } from './primaries';

/** the id of a gas's degassing process (gases.ts: 'co2-degas') */
const degasId = (gas: string) => `${gas.toLowerCase()}-degas`;

export class RateChannels {
  /** the processes with a channel, in registry order */
  readonly processes: readonly RateProcess[];
  /** tracer index of each process's extent */
  readonly channel: Int32Array;
  /** the gases released (distinct, in order of first process) */
  readonly gases: readonly string[];
  /** gas index of each process (−1: none) */
  readonly gasOf: Int32Array;
  /** mol of its gas per mol of each process's extent */
  readonly gasPerExtent: Float64Array;
  /** consumed components of each process: SYSTEM indices and |ν|, R × NC (0: not consumed or H+) */
  readonly consumed: Float64Array;

  private constructor(processes: readonly RateProcess[], table: PrimaryTable) {
    this.processes = processes;
    const R = processes.length;
    const NC = SYSTEM.nComp;
    this.channel = new Int32Array(R);
    this.gasOf = new Int32Array(R).fill(-1);
    this.gasPerExtent = Float64Array.from(processes, (p) => p.gasPerExtent ?? 1);
    this.consumed = new Float64Array(R * NC);
    const gases: string[] = [];
    const h = SYSTEM.componentIndex.get('H+');
    processes.forEach((p, r) => {
      this.channel[r] = table.addChannel(`extent:${p.id}`, p.stoich);
      if (p.gas) {
        if (!gases.includes(p.gas)) gases.push(p.gas);
        this.gasOf[r] = gases.indexOf(p.gas);
      }
      for (const [id, v] of Object.entries(p.stoich)) {
        const i = SYSTEM.componentIndex.get(id)!;
        if (v < 0 && i !== h) this.consumed[r * NC + i] = -v;
      }
    });
    this.gases = gases;
  }

  /**
   * Registers on `table` (after its primaries) a channel for each process of `registry` whose
   * reactants some primary holds; a surface reaction also needs its solid's kind in `solidKinds`,
   * and what it makes counts as present for the rest (marble frees carbonate: its CO₂ degasses).
   */
  static register(table: PrimaryTable, registry: readonly RateProcess[] = RATE_PROCESSES, solidKinds: ReadonlySet<string> = new Set()): RateChannels {
    const ids = new Set(registry.map((p) => p.id));
    if (ids.size !== registry.length) throw new Error('rate processes: duplicate id');
    const present = new Set<string>();
    for (const pr of table.list) for (let i = 0; i < SYSTEM.nComp; i++) if (pr.conc_mol_m3[i] > 0) present.add(SYSTEM.componentIds[i]);
    const feeds = (p: RateProcess) => (p.solid === undefined || solidKinds.has(p.solid)) && requiredComponents(p).every((id) => present.has(id));
    for (const p of registry) if (p.solid !== undefined && feeds(p)) for (const [id, v] of Object.entries(p.stoich)) if (v > 0) present.add(id);
    const fed = registry.filter(feeds);
    // a gas made by another process (marble + acid, a metal) can dissolve again (a delivery tube): its degassing comes too
    const gases = new Set(fed.map((p) => p.gas).filter((g) => g !== undefined));
    const active = registry.filter((p) => fed.includes(p) || (p.gas !== undefined && gases.has(p.gas) && p.id === degasId(p.gas)));
    return new RateChannels(active, table);
  }

  get size(): number {
    return this.processes.length;
  }

  /** index of a gas in `gases`, or −1 */
  gasIndex(gas: string): number {
    return this.gases.indexOf(gas);
  }

  /** the degassing process of `gas` (its channel takes the gas back when it dissolves), else the first releasing it, or −1 */
  processOfGas(gas: string): number {
    const g = this.gasIndex(gas);
    if (g < 0) return -1;
    for (let r = 0; r < this.size; r++) if (this.processes[r].id === degasId(gas)) return r;
    for (let r = 0; r < this.size; r++) if (this.gasOf[r] === g) return r;
    return -1;
  }
}
