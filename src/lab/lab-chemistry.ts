// The chemistry of a whole LiquidWorld whose tracers 3.. are primary volumes (primaries.ts):
// one ContainerChemistry per container, set as that container's CellColourer so that the
// lattices' colours, the report's colour and the view follow the chemistry. Step it after
// each world step (the world itself stays chemistry-agnostic). Units: SI, mol.

import { SYSTEM } from '../chem/index';
import type { LiquidWorld } from '../liquid/world';
import { ContainerChemistry } from './container-chemistry';
import type { PrimaryTable } from './primaries';

export class LabChemistry {
  readonly containers: ContainerChemistry[] = [];
  private readonly byId = new Map<string, ContainerChemistry>();
  private readonly drift: Float64Array;

  constructor(
    readonly world: LiquidWorld,
    readonly table: PrimaryTable,
  ) {
    if (world.tracers !== table.tracers) throw new Error(`LabChemistry: the world carries ${world.tracers} tracers, the primaries need ${table.tracers}`);
    this.drift = new Float64Array(world.tracers);
    for (const c of world.containers) this.attach(c.id);
  }

  /** Adds chemistry to a container added to the world after construction. */
  attach(id: string): ContainerChemistry {
    const known = this.byId.get(id);
    if (known) return known;
    const c = this.world.container(id);
    const cc = new ContainerChemistry(c, this.table);
    c.mixing.colourer = cc;
    this.containers.push(cc);
    this.byId.set(id, cc);
    return cc;
  }

  container(id: string): ContainerChemistry {
    const cc = this.byId.get(id);
    if (!cc) throw new Error(`no chemistry for container ${JSON.stringify(id)}`);
    return cc;
  }

  /** After each world step. */
  step(dt = this.world.dt): void {
    for (const cc of this.containers) cc.step(dt);
  }

  /** Every container re-solved if its contents changed (before a report). */
  sync(): void {
    for (const cc of this.containers) cc.sync();
  }

  /**
   * Component moles not accounted for: (in containers + in flight + spilled + drained) −
   * (initial + sourced), from the primary-volume tracers, into out (mol, SYSTEM.componentIds order).
   */
  amountDrift(out: Float64Array = new Float64Array(SYSTEM.nComp)): Float64Array {
    this.world.tracerDrift(this.drift);
    this.table.amountsOf(this.drift, out);
    return out;
  }
}
