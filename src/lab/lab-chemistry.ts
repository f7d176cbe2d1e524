// The chemistry of a whole LiquidWorld whose tracers 3.. are primary volumes (primaries.ts):
// one ContainerChemistry per container, set as that container's CellColourer so that the
// lattices' colours, the report's colour and the view follow the chemistry. Step it after
// each world step (the world itself stays chemistry-agnostic). With slow processes
// (rate-channels.ts) each container also gets a ContainerKinetics, and the delivery tubes
// (gas_to) lead the gas one container releases into another liquid, where it dissolves.
// Units: SI, mol.

import { SYSTEM } from '../chem/index';
import type { LiquidWorld } from '../liquid/world';
import { ContainerChemistry } from './container-chemistry';
import { type ContainerSolids, ContainerKinetics } from './container-kinetics';
import { isSolidKind } from '../liquid/solids/kinds';
import type { Container } from '../liquid/container';
import type { PrimaryTable } from './primaries';
import type { RateChannels } from './rate-channels';
import type { HeatChannel } from './heat';
import { PuddleChemistry } from './puddle-chemistry';

export class LabChemistry {
  readonly containers: ContainerChemistry[] = [];
  private readonly byId = new Map<string, ContainerChemistry>();
  private readonly drift: Float64Array;
  /** delivery tubes: the gas released by `from` is led into `into` (gas_to), by from's container index */
  private readonly tubes: (ContainerChemistry | null)[] = [];
  /** the bench's puddle, each wet cell a well-mixed pseudo-container (puddle-chemistry.ts) */
  readonly puddle: PuddleChemistry;

  constructor(
    readonly world: LiquidWorld,
    readonly table: PrimaryTable,
    /** the run's slow processes (null: none) */
    readonly rates: RateChannels | null = null,
    /** the heat channel (null: every liquid at the room's temperature, no heat carried) */
    readonly heat: HeatChannel | null = null,
  ) {
    if (world.tracers !== table.tracers) throw new Error(`LabChemistry: the world carries ${world.tracers} tracers, the primaries need ${table.tracers}`);
    this.drift = new Float64Array(world.tracers);
    for (const c of world.containers) this.attach(c.id);
    this.puddle = new PuddleChemistry(world.wet.puddle, table);
  }

  /** Adds chemistry to a container added to the world after construction. */
  attach(id: string): ContainerChemistry {
    const known = this.byId.get(id);
    if (known) return known;
    const c = this.world.container(id);
    const kin = this.rates && this.rates.size > 0 ? new ContainerKinetics(c, this.rates, this.world.sourcedTracer, this.solidsOf(c)) : null;
    const cc = new ContainerChemistry(c, this.table, kin, this.heat, this.world.sourcedTracer);
    c.mixing.colourer = cc;
    this.containers.push(cc);
    this.tubes.push(null);
    this.byId.set(id, cc);
    // solved as it is built, so a report before the first step reads a real equilibrium (reports never solve)
    cc.sync();
    return cc;
  }

  /** The solids in container c's liquid, for its surface reactions. */
  private solidsOf(c: Container): ContainerSolids {
    const S = this.world.solids;
    const host = this.world.containers.indexOf(c);
    return {
      area: (kind) => (isSolidKind(kind) ? S.wettedArea(host, kind) : 0),
      mol: (kind) => (isSolidKind(kind) ? S.wettedMol(host, kind) : 0),
      consume: (kind, mol, dep) => (isSolidKind(kind) ? S.consume(host, kind, mol, dep) : 0),
    };
  }

  container(id: string): ContainerChemistry {
    const cc = this.byId.get(id);
    if (!cc) throw new Error(`no chemistry for container ${JSON.stringify(id)}`);
    return cc;
  }

  /** After each world step: every container's chemistry, then the tubes carry the gas released. */
  step(dt = this.world.dt): void {
    for (const cc of this.containers) cc.step(dt);
    for (let i = 0; i < this.tubes.length; i++) {
      const into = this.tubes[i];
      if (into) this.lead(this.containers[i], into);
    }
  }

  /**
   * Leads the gas `from` releases into `into` from now on (a delivery tube from a stoppered flask,
   * gas_to), with what it released so far and has not led elsewhere; into null: the tube removed.
   * False for a container without chemistry, a tube into itself, or a run without gases.
   */
  setTube(from: string, into: string | null): boolean {
    const a = this.byId.get(from);
    const b = into === null ? null : this.byId.get(into);
    if (!a || b === undefined || a === b || !a.kinetics || a.kinetics.gas_mol.length === 0) return false;
    this.tubes[this.containers.indexOf(a)] = b;
    if (b) this.lead(a, b);
    return true;
  }

  /** the container a tube leads `from`'s gas into, or null */
  tubeOf(from: string): string | null {
    const a = this.byId.get(from);
    return a ? (this.tubes[this.containers.indexOf(a)]?.container.id ?? null) : null;
  }

  /** All of from's gas account dissolves in into (the negative extent of the process that releases it there). */
  private lead(from: ContainerChemistry, into: ContainerChemistry): void {
    const ka = from.kinetics;
    const kb = into.kinetics;
    const rates = this.rates;
    if (!ka || !kb || !rates) return;
    for (let g = 0; g < ka.gas_mol.length; g++) {
      const n = ka.gas_mol[g];
      if (!(n > 0) || !(into.container.volume > 0)) continue;
      const r = rates.processOfGas(rates.gases[g]);
      if (r < 0) continue;
      ka.gas_mol[g] = 0;
      kb.absorb(r, n);
    }
  }

  /** mol of each gas (rates.gases order) in the air: released by a liquid and not dissolved elsewhere. */
  gasTotals(out: Float64Array = new Float64Array(this.rates?.gases.length ?? 0)): Float64Array {
    out.fill(0);
    for (const cc of this.containers) {
      const k = cc.kinetics;
      if (k) for (let g = 0; g < out.length; g++) out[g] += k.gas_mol[g];
    }
    return out;
  }

  /** Every container re-solved now if its contents changed: a model write (ContainerChemistry.sync), never a reader's. */
  sync(): void {
    for (const cc of this.containers) cc.sync();
  }

  /** After a restore: every container solved cold from its restored tracers (ContainerChemistry.restart). */
  restart(): void {
    for (const cc of this.containers) cc.restart();
  }

  /**
   * Component moles not accounted for: (in containers + in flight + spilled + drained) −
   * (initial + sourced), from the primary-volume tracers, into out (mol, SYSTEM.componentIds order).
   */
  amountDrift(out: Float64Array = new Float64Array(SYSTEM.nComp)): Float64Array {
    this.world.tracerDrift(this.drift);
    this.table.amountsOf(this.drift, out, false);
    return out;
  }
}
