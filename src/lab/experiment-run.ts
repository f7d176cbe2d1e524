// An experiment file run headless (`meniscus run`, the benches, the lessons' play-through): the
// LabModel built from a normalised Experiment — its glassware, droppers (as model dispensers),
// rods and, when the script runs it, a tap — with the ScriptDriver writing the script's poses
// and events through the model's inputs before every fixed step. Nothing here steps or writes
// the world itself. Every liquid is a mix of primary solutions (primaries.ts), carried as
// tracers 3 + j = volume of primary j (docs/chemistry-in-the-liquid.md). The same file gives
// the same bits every time. Units: SI inside.

import { compileExperiment, type CompiledExperiment, type Experiment } from '../experiment/index';
import { Vec3 } from '../liquid/math/vec3';
import type { LiquidWorld } from '../liquid/world';
import { LabModel } from './lab-model';
import type { LabChemistry } from './lab-chemistry';
import type { LabReport } from './report';
import { ScriptDriver } from './script-driver';

export interface RunOptions {
  /** fixed step, s */
  dt?: number;
  particleCapacity?: number;
  gridN?: number;
}

/** Where the experiment's tap stands (a headless bench has one), m. */
export const DEFAULT_FAUCET_POSITION: readonly [number, number, number] = [-0.3, 0.35, 0.2];

/** The bench of an experiment file as a LabModel (no script attached). */
export function experimentModel(experiment: Experiment, opts: RunOptions = {}): LabModel {
  return new LabModel({
    bench: experiment.title,
    containers: experiment.containers.map((c) => ({ id: c.id, shape: c.shape, position: c.pose.position, orientation: c.pose.quaternion, volume_m3: c.contents.volume, parts: c.contents.parts, color: c.contents.color, inflowColor: c.contents.inflowColor, gasTo: c.gasTo })),
    droppers: experiment.droppers.map((d) => ({ id: d.id, solution: d.solution, concM: d.concM, color: d.color, dropVolume: d.dropVolume, position: d.pose.position, orientation: d.pose.quaternion })),
    rods: experiment.rods.map((r) => ({ id: r.id, position: r.pose.position, orientation: r.pose.quaternion, radius: r.radius, length: r.length })),
    faucet: { position: new Vec3(...DEFAULT_FAUCET_POSITION), flow: 0 },
    // ice melts into the bench's water
    water: experiment.actions.some((a) => a.kind === 'faucet') || experiment.solids.some((s) => s.kind === 'ice'),
    solids: experiment.solids.map((s) => ({ id: s.id, kind: s.kind, size: s.size, position: s.position })),
    plates: experiment.hotplates.map((h) => ({ id: h.id, position: h.position })),
    instruments: experiment.instruments,
    dt: opts.dt,
    particleCapacity: opts.particleCapacity ?? 40000,
    gridN: opts.gridN,
  });
}

/** An experiment's model with its script driving it. */
export class ExperimentRun {
  readonly model: LabModel;
  readonly compiled: CompiledExperiment;
  readonly driver: ScriptDriver;

  constructor(
    readonly experiment: Experiment,
    opts: RunOptions = {},
  ) {
    this.compiled = compileExperiment(experiment);
    this.model = experimentModel(experiment, opts);
    this.driver = new ScriptDriver(this.compiled, this.model.dt);
    this.model.drive(this.driver);
  }

  get world(): LiquidWorld {
    return this.model.world;
  }

  get chemistry(): LabChemistry {
    return this.model.chemistry;
  }

  get time(): number {
    return this.model.time;
  }

  get untilS(): number {
    return this.compiled.untilS;
  }

  /** One fixed step of the model (the driver writes the script's inputs first). */
  step(): void {
    this.model.step();
  }

  /** Steps until lab time reaches `t` seconds. */
  runUntil(t: number): void {
    this.model.runUntil(t);
  }

  report(): LabReport {
    return this.model.report();
  }
}
