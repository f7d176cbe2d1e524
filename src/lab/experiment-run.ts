// Runs an experiment headless: builds the LiquidWorld from a normalised Experiment, and at
// every fixed step writes each object's pose from its compiled track (the same path the
// interaction layer takes in the browser), fires timed events (drops, the faucet), then steps
// the world and its chemistry. Every liquid is a mix of primary solutions (primaries.ts: each
// container's initial contents, each dropper's solution, the faucet's water), carried as
// tracers 3 + j = volume of primary j; see docs/chemistry-in-the-liquid.md. The same file gives
// the same bits every time. Units: SI inside.

import { compileExperiment, type CompiledExperiment, type Experiment, type TimedEvent } from '../experiment/index';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { WorldReport } from '../liquid/report';
import type { LiquidWorld } from '../liquid/world';
import { buildLabBench, labReport, WATER_PRIMARY } from './lab-builder';
import type { LabChemistry } from './lab-chemistry';
import type { PrimaryTable } from './primaries';

export interface RunOptions {
  /** fixed step, s */
  dt?: number;
  particleCapacity?: number;
  gridN?: number;
}

/** Where the experiment's tap stands (a headless bench has one), m. */
export const DEFAULT_FAUCET_POSITION: readonly [number, number, number] = [-0.3, 0.35, 0.2];

const _p = new Vec3();
const _q = new Quat();
const _zero = new Vec3();

export class ExperimentRun {
  readonly world: LiquidWorld;
  readonly compiled: CompiledExperiment;
  readonly primaries: PrimaryTable;
  readonly chemistry: LabChemistry;
  private nextEvent = 0;
  /** per dropper: tracer concentrations of its drops (per m³) */
  private readonly dropperConc = new Map<string, Float64Array>();
  /** primary index of each dropper, container (−1: empty) and the faucet */
  readonly primaryOf = new Map<string, number>();

  constructor(
    readonly experiment: Experiment,
    opts: RunOptions = {},
  ) {
    this.compiled = compileExperiment(experiment);
    const hasFaucet = experiment.actions.some((a) => a.kind === 'faucet');
    const bench = buildLabBench({
      containers: experiment.containers.map((c) => ({ id: c.id, shape: c.shape, position: c.pose.position, orientation: c.pose.quaternion, volume_m3: c.contents.volume, parts: c.contents.parts, color: c.contents.color, inflowColor: c.contents.inflowColor })),
      droppers: experiment.droppers,
      rods: experiment.rods.map((r) => ({ id: r.id, position: r.pose.position, orientation: r.pose.quaternion, radius: r.radius, length: r.length })),
      faucet: { position: new Vec3(...DEFAULT_FAUCET_POSITION), flow: 0 },
      water: hasFaucet,
      dt: opts.dt,
      particleCapacity: opts.particleCapacity ?? 40000,
      gridN: opts.gridN,
    });
    this.world = bench.world;
    this.primaries = bench.primaries;
    this.chemistry = bench.chemistry;
    for (const [id, j] of bench.primaryOf) if (id !== WATER_PRIMARY) this.primaryOf.set(id, j);
    if (hasFaucet) this.primaryOf.set('faucet', bench.primaryOf.get(WATER_PRIMARY) ?? -1);
    for (const d of experiment.droppers) this.dropperConc.set(d.id, bench.concOf.get(d.id)!);
  }

  get time(): number {
    return this.world.time;
  }

  get untilS(): number {
    return this.compiled.untilS;
  }

  /** Poses from the tracks, due events, then one world step and the chemistry after it. */
  step(): void {
    const w = this.world;
    const t = w.time + w.dt;
    for (const [id, track] of this.compiled.tracks) {
      if (!w.hasObject(id)) continue;
      track.sample(t, _p, _q);
      w.setPose(id, _p, _q);
    }
    const ev = this.compiled.events;
    while (this.nextEvent < ev.length && ev[this.nextEvent].t <= t) this.fire(ev[this.nextEvent++]);
    w.step();
    this.chemistry.step(w.dt);
  }

  /** Steps until simulated time reaches `t` seconds. */
  runUntil(t: number): void {
    const n = Math.round((t - this.world.time) / this.world.dt);
    for (let i = 0; i < n; i++) this.step();
  }

  private fire(e: TimedEvent): void {
    if (e.kind === 'drop') {
      const conc = this.dropperConc.get(e.dropper);
      if (conc) this.world.emit(e.position, _zero, e.volume, conc);
    } else if (e.kind === 'faucet') {
      this.world.setFaucet('faucet', e.on, e.flow);
    }
  }

  /** The world's report plus, per container, issue 5's chemistry: pH, species_mol_L, solids_mg, ionic_strength, color, turbidity. */
  report(): WorldReport {
    return labReport(this.world, this.chemistry);
  }
}
