// Runs an experiment headless: builds the LiquidWorld from a normalised Experiment, and at
// every fixed step writes each object's pose from its compiled track (the same path the
// interaction layer takes in the browser), fires timed events (drops, the faucet), then steps
// the world. The same file gives the same bits every time. Units: SI inside.

import { compileExperiment, type CompiledExperiment, type Experiment, type TimedEvent } from '../experiment/index';
import { Quat } from '../liquid/math/quat';
import { hexToDye } from '../liquid/dye';
import { Vec3 } from '../liquid/math/vec3';
import { worldReport, type WorldReport } from '../liquid/report';
import { LiquidWorld } from '../liquid/world';

export interface RunOptions {
  /** fixed step, s */
  dt?: number;
  particleCapacity?: number;
  gridN?: number;
}

/** Where the experiment's tap stands (a headless bench has one), m. */
export const DEFAULT_FAUCET_POSITION: readonly [number, number, number] = [-0.3, 0.35, 0.2];
/** The colour of water with no colour given (a faint blue tint of clear water), sRGB. */
export const WATER_COLOR = '#e8f1fa';

const _p = new Vec3();
const _q = new Quat();
const _zero = new Vec3();

export class ExperimentRun {
  readonly world: LiquidWorld;
  readonly compiled: CompiledExperiment;
  private nextEvent = 0;
  private readonly dropperConc = new Map<string, number[]>();

  constructor(
    readonly experiment: Experiment,
    opts: RunOptions = {},
  ) {
    this.world = new LiquidWorld({ dt: opts.dt, particleCapacity: opts.particleCapacity ?? 40000, gridN: opts.gridN });
    this.compiled = compileExperiment(experiment);
    for (const c of experiment.containers) {
      const colour = hexToDye(c.contents.color ?? WATER_COLOR);
      this.world.addContainer({
        id: c.id,
        shape: c.shape,
        position: c.pose.position,
        orientation: c.pose.quaternion,
        volume_m3: c.contents.volume,
        tracer: colour,
      });
    }
    for (const r of experiment.rods) this.world.addRod({ id: r.id, position: r.pose.position, orientation: r.pose.quaternion, radius: r.radius, length: r.length });
    for (const d of experiment.droppers) this.dropperConc.set(d.id, hexToDye(d.color ?? WATER_COLOR));
    this.world.addFaucet({ id: 'faucet', position: new Vec3(...DEFAULT_FAUCET_POSITION), flow: 0, tracer: hexToDye(WATER_COLOR), on: false });
  }

  get time(): number {
    return this.world.time;
  }

  get untilS(): number {
    return this.compiled.untilS;
  }

  /** Poses from the tracks, due events, then one world step. */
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
  }

  /** Steps until simulated time reaches `t` seconds. */
  runUntil(t: number): void {
    const n = Math.round((t - this.world.time) / this.world.dt);
    for (let i = 0; i < n; i++) this.step();
  }

  private fire(e: TimedEvent): void {
    if (e.kind === 'drop') {
      this.world.emit(e.position, _zero, e.volume, this.dropperConc.get(e.dropper) ?? [1, 1, 1]);
    } else if (e.kind === 'faucet') {
      this.world.setFaucet('faucet', e.on, e.flow);
    }
  }

  report(): WorldReport {
    return worldReport(this.world);
  }
}
