// The lab as one model, after PhET's model/view split: it owns the LiquidWorld, its chemistry and
// the primaries table, and orchestrates the kinds of apparatus it is built from (a registry,
// src/lab/apparatus/registry.ts: dispensers, the tap, burettes, funnels, pipettes, volumetric
// flasks, instruments, solids, hot plates, gas tubes — each a module that owns its ops, its step,
// its share of the snapshot and its section of the report). Every input is one op record
// (apparatus/ops.ts) through one door, apply(): the browser's input layer, the script driver
// (`meniscus run`, lesson replays, the browser's ?replay), the fuzzers, the action-log replay
// and snapshot restore all go through it, so the same inputs give the same bits headless and in
// the browser. The named inputs (setPose, drop, setStopcock, …) are thin wrappers that build an
// op and apply it. One clock: advance(frame dt) runs whole fixed steps through one accumulator
// with one frame clamp (src/liquid/clock.ts); each step is the driver's inputs, the kinds'
// 'before-world' steps, the world's step, the 'after-world' steps, the chemistry's step, the
// 'after-chemistry' steps, in the registry's order. reset() is restore(the snapshot taken when
// the bench was built). A recorder attached with record() sees every applied op once, in order,
// and every step. Units: SI inside (m, m³, s); reports in mL, mm, degrees.

import { FixedStepClock } from '../liquid/clock';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { LiquidWorld } from '../liquid/world';
import type { Apparatus, ApparatusContext, ApparatusKind, KindLine, OpCodec, OpHandler, StepPhase } from './apparatus/kind';
import type { Burettes } from './apparatus/burette/index';
import type { Dispensers } from './apparatus/dispensers/index';
import type { Funnels } from './apparatus/funnel/index';
import type { Hotplates } from './apparatus/hotplate/index';
import type { InstrumentsApparatus } from './apparatus/instruments/index';
import { isNumbers, type KindOp, type LabOp, type PoseOp, type ReleaseOp, type RestoreOp } from './apparatus/ops';
import type { Pipettes } from './apparatus/pipette/index';
import { DEFAULT_KINDS } from './apparatus/registry';
import type { Tap } from './apparatus/tap/index';
import type { VolFlasks } from './apparatus/vol-flask/index';
import type { Burette } from './apparatus/burette/burette';
import type { Dropper, WashBottle } from './apparatus/dispensers/dispensers';
import type { Heaters } from './apparatus/hotplate/hotplate';
import type { InstrumentSpec, Instruments } from './instruments/instruments';
import { PROBE_DEFAULT_HEIGHT } from './instruments/instruments';
import { type BenchSpec, buildLabBench, WATER_PRIMARY } from './lab-builder';
import type { LabChemistry } from './lab-chemistry';
import { type LabSnapshot, restoreLab, snapshotLab } from './lab-snapshot';
import type { Pipette, SuctionMode } from './apparatus/pipette/pipette';
import type { PrimaryTable } from './primaries';
import { type LabReport, labReport } from './report';
import type { BenchPlate, Stirrers } from './apparatus/hotplate/stirrers';
import type { BenchSolid } from './apparatus/solids/solids';

export type { LabOp, KindOp } from './apparatus/ops';

/**
 * What a recorder is told: every op the model applied, in order (not the ones it rejected or that
 * changed nothing), and every fixed step. The op is the caller's: a recorder copies what it keeps.
 */
export interface LabRecorder {
  input(op: LabOp | KindOp): void;
  /** after each fixed step */
  step(): void;
}

/** The kinds' state a replica shows (LabModel.kindState). */
export interface KindState {
  shares: LabSnapshot;
  held: Record<string, unknown>;
}

/** Writes inputs before each fixed step (the script driver). `finished` detaches it. */
export interface LabDriver {
  beforeStep(model: LabModel): void;
  readonly finished: boolean;
}

export type DropListener = (t_s: number, dropper: string, volume_mL: number) => void;

export interface LabModelSpec extends BenchSpec {
  /** names the bench in snapshots: a save from another bench is never restored onto this one */
  bench: string;
  washBottles?: readonly { id: string; position: Vec3; orientation?: Quat }[];
  /** pH meters, thermometers and pads of pH strips */
  instruments?: readonly InstrumentSpec[];
  /** ice cubes, marble chips, zinc granules, stir bars */
  solids?: readonly BenchSolid[];
  /** hot plates with a magnetic stirrer */
  plates?: readonly BenchPlate[];
}

export interface LabModelOptions {
  /** the registry lines the bench is built from (default DEFAULT_KINDS; a bench with a kind of its own passes [...DEFAULT_KINDS, [mine, phases]]) */
  kinds?: readonly KindLine[];
}

/** when the bench was built: the initial snapshot's label (never shown) */
const BUILT_AT = new Date(0);

export class LabModel {
  readonly bench: string;
  readonly world: LiquidWorld;
  readonly chemistry: LabChemistry;
  readonly primaries: PrimaryTable;
  /** primary index per container id, dropper id and WATER_PRIMARY (−1: none) */
  readonly primaryOf: ReadonlyMap<string, number>;
  /** tracer concentrations of tap water, per m³ */
  readonly tapWater: Float64Array;
  /** the kinds' parts of this bench, in registry order */
  private readonly parts = new Map<string, Apparatus>();
  private readonly handlers = new Map<string, OpHandler>();
  private readonly codecsByOp = new Map<string, OpCodec>();
  private readonly codecsByCode = new Map<number, OpCodec>();
  private readonly posers: Apparatus[] = [];
  private readonly poseReaders: Apparatus[] = [];
  private readonly phases: Record<StepPhase, (() => void)[]> = { 'before-world': [], 'after-world': [], 'after-chemistry': [] };
  private readonly clock: FixedStepClock;
  private readonly initial: LabSnapshot;
  private recorder: LabRecorder | null = null;
  /** a replica's: where its accepted ops go (the model's thread), and whose reports it gives */
  private forward: ((op: LabOp | KindOp) => void) | null = null;
  private source: { report(): LabReport } | null = null;
  private driver: LabDriver | null = null;
  private readonly dropListeners: DropListener[] = [];
  private readonly stepListeners: (() => void)[] = [];
  private readonly stepFn = () => this.step();
  /** the pose op the setPose wrapper fills (the hot input: every held object, every step) */
  private readonly poseOp: PoseOp = { op: 'pose', id: '', position: [0, 0, 0], orientation: [0, 0, 0, 1] };

  constructor(spec: LabModelSpec, opts: LabModelOptions = {}) {
    const b = buildLabBench(spec);
    this.bench = spec.bench;
    this.world = b.world;
    this.chemistry = b.chemistry;
    this.primaries = b.primaries;
    this.primaryOf = b.primaryOf;
    this.tapWater = b.concOf.get(WATER_PRIMARY)!;
    this.handlers.set('pose', (o: PoseOp) => this.applyPose(o));
    this.handlers.set('release', (o: ReleaseOp) => this.applyRelease(o));
    this.handlers.set('reset', () => this.applySnapshot(this.initial));
    this.handlers.set('restore', (o: RestoreOp) => this.applySnapshot(o.snapshot));
    const ctx: ApparatusContext = {
      spec,
      bench: b,
      world: this.world,
      chemistry: this.chemistry,
      tapWater: this.tapWater,
      dropped: (dropper, mL) => {
        for (const l of this.dropListeners) l(this.world.time, dropper, mL);
      },
    };
    for (const [kind, steps = []] of opts.kinds ?? DEFAULT_KINDS) this.addKind(kind, steps, ctx);
    this.clock = new FixedStepClock(this.world.dt);
    this.initial = this.snapshot(BUILT_AT);
  }

  private addKind(kind: ApparatusKind, steps: readonly StepPhase[], ctx: ApparatusContext): void {
    if (this.parts.has(kind.name)) throw new Error(`apparatus kind ${kind.name} is listed twice`);
    const part = kind.create(ctx);
    this.parts.set(kind.name, part);
    for (const [op, h] of Object.entries(part.ops ?? {})) {
      if (this.handlers.has(op)) throw new Error(`apparatus kind ${kind.name}: op ${op} is taken`);
      this.handlers.set(op, h);
    }
    for (const c of kind.codecs ?? []) {
      if (this.codecsByCode.has(c.code) || c.code <= 1 || c.code === 5 || c.code === 6) throw new Error(`apparatus kind ${kind.name}: log code ${c.code} is taken`);
      this.codecsByOp.set(c.op, c);
      this.codecsByCode.set(c.code, c);
    }
    for (const op of Object.keys(part.ops ?? {})) if (!this.codecsByOp.has(op)) throw new Error(`apparatus kind ${kind.name}: op ${op} has no log record (codecs)`);
    for (const phase of Object.keys(part.steps ?? {}) as StepPhase[]) if (!steps.includes(phase)) throw new Error(`apparatus kind ${kind.name} steps ${phase}, but its registry line does not list it`);
    for (const phase of steps) {
      const f = part.steps?.[phase];
      if (!f) throw new Error(`apparatus kind ${kind.name} has no ${phase} step`);
      this.phases[phase].push(f);
    }
    if (part.pose) this.posers.push(part);
    if (part.poseOf) this.poseReaders.push(part);
  }

  /** A kind's part of this bench, by the kind's name (its registry line); throws for a kind the bench is not built with. */
  apparatus<A extends Apparatus>(name: string): A {
    const p = this.parts.get(name);
    if (!p) throw new Error(`no apparatus kind ${name} on this bench`);
    return p as A;
  }

  /** How an op is written to the action log (by op name) or read from it (by its record's code). */
  codec(op: string | number): OpCodec | undefined {
    return typeof op === 'number' ? this.codecsByCode.get(op) : this.codecsByOp.get(op);
  }

  get time(): number {
    return this.world.time;
  }

  get steps(): number {
    return this.world.steps;
  }

  get dt(): number {
    return this.world.dt;
  }

  // ——— the one door: every input ———

  /**
   * Validates and applies one input. Returns false for an unknown op or id or a bad argument
   * (nothing changes), true when it was applied or changed nothing (a squeezed bottle squeezed).
   * Throws SnapshotError for a restore that does not fit this bench.
   */
  apply(op: LabOp | KindOp): boolean {
    const h = typeof op?.op === 'string' ? this.handlers.get(op.op) : undefined;
    if (!h) return false;
    const r = h(op);
    if (r === true) this.recorder?.input(op);
    if (r !== false) this.forward?.(op);
    return r !== false;
  }

  private applyPose(o: PoseOp): boolean {
    if (typeof o.id !== 'string' || !isNumbers(o.position, 3) || !isNumbers(o.orientation, 4)) return false;
    const a = o.position;
    const b = o.orientation;
    const p = _p.set(a[0], a[1], a[2]);
    if (!p.isFinite() || !Number.isFinite(b[0] + b[1] + b[2] + b[3])) return false;
    const q = _q.set(b[0], b[1], b[2], b[3]);
    for (const part of this.posers) if (part.pose!(o.id, p, q)) return true;
    if (!this.world.hasObject(o.id)) return false;
    this.world.setPose(o.id, p, q);
    return true;
  }

  private applyRelease(o: ReleaseOp): boolean {
    if (!isNumbers(o.position, 3) || !isNumbers(o.velocity, 3) || typeof o.volume !== 'number' || !Array.isArray(o.conc)) return false;
    this.world.emit(_p.set(o.position[0], o.position[1], o.position[2]), _v.set(o.velocity[0], o.velocity[1], o.velocity[2]), o.volume, o.conc);
    return true;
  }

  /** Restores the world and every kind's share; throws SnapshotError naming the field when it does not fit this bench. */
  private applySnapshot(raw: unknown): true {
    restoreLab(this.world, this.chemistry, this.bench, raw);
    for (const part of this.parts.values()) part.restore?.(raw as LabSnapshot);
    this.clock.reset();
    return true;
  }

  // ——— the named inputs: each builds one op and applies it ———

  /** Poses a container, rod, dropper, wash bottle or solid (model coordinates). Returns false for an unknown id or a non-finite pose. */
  setPose(id: string, position: Readonly<Vec3>, orientation: Readonly<Quat>): boolean {
    const o = this.poseOp;
    o.id = id;
    o.position[0] = position.x;
    o.position[1] = position.y;
    o.position[2] = position.z;
    o.orientation[0] = orientation.x;
    o.orientation[1] = orientation.y;
    o.orientation[2] = orientation.z;
    o.orientation[3] = orientation.w;
    return this.apply(o);
  }

  /** One drop from a dropper, released at its tip. Returns false for an unknown dropper. */
  drop(dropper: string): boolean {
    return this.apply({ op: 'drop', dropper });
  }

  /** Squeezes (or lets go of) a wash bottle: it squirts at WASH_SQUIRT_RATE every step while squeezed. */
  setSqueezing(id: string, on: boolean): boolean {
    return this.apply({ op: 'squeeze', id, on });
  }

  /** Turns the tap on or off; `flow` (m³/s) changes its rate. */
  setTap(on: boolean, flow?: number): void {
    this.apply({ op: 'tap', on, flow: flow ?? null });
  }

  /** Turns a burette's stopcock to `open` (0 closed … 1 fully open; clamped). Returns false for a glass without a stopcock or a non-finite opening. */
  setStopcock(burette: string, open: number): boolean {
    return this.apply({ op: 'stopcock', burette, open });
  }

  /** Sets a pipette's filler: 'draw', 'to-mark' (draws and stops at the mark), 'hold' or 'release' (free delivery to the tip's residue). False for a glass that is no volumetric pipette or an unknown mode. */
  setSuction(pipette: string, mode: SuctionMode): boolean {
    return this.apply({ op: 'suction', pipette, mode });
  }

  /**
   * Puts a pH meter's or thermometer's probe into glass `container`, its tip at offset `x` from the
   * axis (along the interior plane) and height `h` above the inside bottom (m; clamped into the
   * glass), or back into its holder (null). False for an unknown instrument or glass, or a non-finite tip.
   */
  setProbe(instrument: string, container: string | null, x = 0, h = PROBE_DEFAULT_HEIGHT): boolean {
    return this.apply({ op: 'probe', instrument, container, x, h });
  }

  /** Calibrates a pH meter against a buffer of pH `buffer` (its probe in that buffer, settled). False for an unknown meter, a pH outside 0..14, or a second buffer too close to the first. */
  calibrateMeter(meter: string, buffer: number): boolean {
    return this.apply({ op: 'calibrate', meter, buffer });
  }

  /** Dips a fresh pH strip from pad `strips` into glass `container`. False for an unknown pad or glass, or an empty one. */
  dip(strips: string, container: string): boolean {
    return this.apply({ op: 'dip', strips, container });
  }

  /** Inverts a stoppered volumetric flask once: its contents mix (vol-flask.ts). False for a glass without a stopper or an empty one. */
  invert(container: string): boolean {
    return this.apply({ op: 'invert', container });
  }

  /**
   * Puts a delivery tube from glass `from` (closed by a bung that carries the tube) into the liquid
   * of `into`: the gas `from` releases — what it released so far and from now on — dissolves there
   * (lab-chemistry.ts); into null takes the tube out. False for an unknown glass, a tube into
   * itself, or a run in which no liquid can release a gas.
   */
  setGasTube(from: string, into: string | null): boolean {
    return this.apply({ op: 'gas-tube', from, into });
  }

  /** Drops a solid body into a glass: it is let go just over the glass's mouth. False for an unknown solid or glass, or a melted one. */
  dropSolid(solid: string, into: string): boolean {
    return this.apply({ op: 'drop-solid', solid, into });
  }

  /** Lets go of a held solid body (posed by setPose): it falls with the speed it moved at. */
  releaseSolid(solid: string): boolean {
    return this.apply({ op: 'release-solid', solid });
  }

  /** Sets a hot plate's magnetic stirrer, rpm (0 off; clamped to STIRRER_MAX_RPM). False for an unknown plate or a non-finite speed. */
  setStirrer(plate: string, rpm: number): boolean {
    return this.apply({ op: 'stirrer', plate, rpm });
  }

  /** Switches a hot plate's heater to `set_C` °C (clamped to PLATE_SET_RANGE_C) or off (null). False for an unknown plate or a non-finite setting. */
  setHotplate(plate: string, set_C: number | null): boolean {
    return this.apply({ op: 'hotplate', plate, set_C });
  }

  /** Releases liquid at a point (the raw input of version-1 action logs; the lab's own tools use drop and setSqueezing). */
  release(position: Readonly<Vec3>, velocity: Readonly<Vec3>, volume: number, conc: ArrayLike<number>): void {
    this.apply({ op: 'release', position: [position.x, position.y, position.z], velocity: [velocity.x, velocity.y, velocity.z], volume, conc: Array.from(conc) });
  }

  /** The whole bench back to how it was built: restore(the snapshot taken when it was built). */
  reset(): void {
    this.apply({ op: 'reset' });
  }

  /** Restores a saved lab (throws SnapshotError naming the field when it does not fit this bench). */
  restore(raw: unknown): void {
    this.apply({ op: 'restore', snapshot: raw as LabSnapshot });
  }

  snapshot(now = new Date()): LabSnapshot {
    const snap = snapshotLab(this.world, this.bench, now);
    for (const part of this.parts.values()) part.snapshot?.(snap);
    return snap;
  }

  /** Each kind's share of a snapshot, and what hands hold on it that a save leaves out: what a replica of this bench shows of its kinds (src/lab/mirror). A pure read. */
  kindState(): KindState {
    const shares = {} as LabSnapshot;
    const held: Record<string, unknown> = {};
    for (const [name, part] of this.parts) {
      part.snapshot?.(shares);
      if (part.held) held[name] = part.held();
    }
    return { shares, held };
  }

  /** Shows a kindState() of the same bench (on a replica: nothing is logged, no step runs). */
  showKindState(s: KindState): void {
    for (const [name, part] of this.parts) {
      part.restore?.(s.shares);
      if (part.hold && name in s.held) part.hold(s.held[name]);
    }
  }

  // ——— the default kinds, by their old names ———

  get droppers(): ReadonlyMap<string, Dropper> {
    return this.apparatus<Dispensers>('dispensers').droppers;
  }

  get washBottles(): ReadonlyMap<string, WashBottle> {
    return this.apparatus<Dispensers>('dispensers').washBottles;
  }

  /** the funnels' container ids: each runs out through its stem every step (funnel.ts) */
  get funnels(): readonly string[] {
    return this.apparatus<Funnels>('funnels').funnels;
  }

  /** the burettes' stopcocks, by the burette's container id */
  get burettes(): ReadonlyMap<string, Burette> {
    return this.apparatus<Burettes>('burettes').burettes;
  }

  /** the volumetric pipettes and their fillers, by the pipette's container id */
  get pipettes(): ReadonlyMap<string, Pipette> {
    return this.apparatus<Pipettes>('pipettes').pipettes;
  }

  /** inversions of each stoppered flask since the start or the last reset (the view draws each one, src/view/inversion-view.ts) */
  get inversions(): ReadonlyMap<string, number> {
    return this.apparatus<VolFlasks>('vol-flasks').inversions;
  }

  /** the pH meters, thermometers and pH strips */
  get instruments(): Instruments {
    return this.apparatus<InstrumentsApparatus>('instruments').instruments;
  }

  /** the hot plates' magnetic stirrers */
  get stirrers(): Stirrers {
    return this.apparatus<Hotplates>('hotplates').stirrers;
  }

  /** the hot plates' heaters */
  get heaters(): Heaters {
    return this.apparatus<Hotplates>('hotplates').heaters;
  }

  get tapOn(): boolean {
    return this.apparatus<Tap>('tap').on;
  }

  /**
   * Where a funnel set down at (x, z) stands (funnel.ts): in the mouth of the narrow glass under
   * it, written to `out`; null for anything else, or with no such glass under it.
   */
  seatOf(id: string, x: number, z: number, out: Vec3): Vec3 | null {
    return this.apparatus<Funnels>('funnels').seatOf(id, x, z, out);
  }

  // ——— the clock ———

  /** Advances by a frame's wall time: whole fixed steps through the one accumulator and frame clamp (× speed for a fast replay). Returns the steps taken. */
  advance(frameDt: number, speed = 1): number {
    return this.clock.advance(frameDt, this.stepFn, speed);
  }

  /** Runs until lab time reaches `t_s` (headless). */
  runUntil(t_s: number): void {
    const n = Math.round((t_s - this.world.time) / this.world.dt);
    for (let i = 0; i < n; i++) this.step();
  }

  /** One fixed step: the driver's inputs, the kinds' steps around the world's and the chemistry's (registry.ts); then the recorder and the step listeners. */
  step(): void {
    const drv = this.driver;
    if (drv) {
      drv.beforeStep(this);
      if (drv.finished) this.driver = null;
    }
    const ph = this.phases;
    for (const f of ph['before-world']) f();
    this.world.step();
    for (const f of ph['after-world']) f();
    this.chemistry.step(this.world.dt);
    for (const f of ph['after-chemistry']) f();
    this.recorder?.step();
    for (const l of this.stepListeners) l();
  }

  // ——— observers ———

  /** Attaches a driver (a script) that writes inputs before each step, until it is finished; null detaches. */
  drive(driver: LabDriver | null): void {
    this.driver = driver;
  }

  get driving(): boolean {
    return this.driver !== null;
  }

  /** Attaches a recorder (null detaches). */
  record(recorder: LabRecorder | null): void {
    this.recorder = recorder;
  }

  onDrop(l: DropListener): () => void {
    this.dropListeners.push(l);
    return () => this.dropListeners.splice(this.dropListeners.indexOf(l) >>> 0, 1);
  }

  /** Calls `l` with the report at every fixed step that is a multiple of `every` (a lesson session's samples). */
  onSample(every: number, l: (r: LabReport) => void): () => void {
    return this.onStep(() => {
      if (this.world.steps % every === 0) l(this.report());
    });
  }

  onStep(l: () => void): () => void {
    this.stepListeners.push(l);
    return () => this.stepListeners.splice(this.stepListeners.indexOf(l) >>> 0, 1);
  }

  /** The pose of any object the model holds, into `position` and `orientation`; false for an unknown id. */
  poseOf(id: string, position: Vec3, orientation: Quat): boolean {
    for (const part of this.poseReaders) if (part.poseOf!(id, position, orientation)) return true;
    if (this.world.hasContainer(id)) {
      const c = this.world.container(id);
      position.copy(c.position);
      orientation.copy(c.orientation);
      return true;
    }
    const towel = this.world.wet.towel(id);
    if (towel) {
      position.copy(towel.kin.position);
      orientation.copy(towel.kin.orientation);
      return true;
    }
    if (this.world.hasObject(id)) {
      const r = this.world.rod(id);
      position.copy(r.kin.position);
      orientation.copy(r.kin.orientation);
      return true;
    }
    return false;
  }

  /**
   * Makes this model the replica of one on another thread (src/app/model-host): every op it
   * accepts is also handed to `forward` (the caller's to copy; a pose op's arrays are reused),
   * and its report is the source's. null: a model of its own again.
   */
  replicaOf(source: { report(): LabReport; forward(op: LabOp | KindOp): void } | null): void {
    this.source = source;
    this.forward = source ? (op) => source.forward(op) : null;
  }

  /** The typed report: liquid, vortex, colour mass and chemistry per container, totals, diagnostics, and each kind's sections (a replica's: its source's latest). */
  report(): LabReport {
    if (this.source) return this.source.report();
    const r = labReport(this.world, this.chemistry) as LabReport & Record<string, unknown>;
    for (const part of this.parts.values()) if (part.report) Object.assign(r, part.report());
    return r;
  }
}

const _p = new Vec3();
const _v = new Vec3();
const _q = new Quat();
