// The LiquidWorld (MODEL.md §1–2): containers of volume liquid, the particle liquid in
// flight between them, faucets (sources), sinks (drains) and spill accounting, advanced one
// fixed time step at a time (the one clock, src/liquid/clock.ts, is run by the lab model).
// Inputs (poses) are set before a step and results read after it. Conservation: Σ volumes + in flight (+ remainders) + spilled + drained
// = initial + sourced, to floating point. Units: SI (m, m³, s).

import * as pm from './math/portable';
import { Container, type ContainerSpec } from './container';
import type { Quat } from './math/quat';
import { Rng } from './math/rng';
import { Vec3 } from './math/vec3';
import { emitLipStream } from './pouring/lip-stream';
import { collideWithGlass, type GlassHit } from './particles/glass-collision';
import { EmitQueue } from './particles/emit-queue';
import { ParticlePool } from './particles/pool';
import { GRAVITY } from './pouring/weir';
import { freeSurface, integrateOverflow } from './pouring/overflow';
import { Rod, type RodSpec } from './rod';
import { ContainerStirring, type RodInContainer } from './stirring';
import { StepTimer } from './step-timer';
import { DEFAULT_BENCH, type DripSink, WetSurfaces } from './films/wet';
import type { PuddleSpec } from './films/puddle';
import type { Towel, TowelSpec } from './films/towel';
import { SolidSystem } from './solids/solids';
import type { SolidBody, SolidSpec } from './solids/body';
import { glassAtRest, kinAtRest, SLEEP_AFTER_STEPS, type StepStart } from './sleep';

export interface WorldOptions {
  /** fixed step, s (default 1/120) */
  dt?: number;
  particleCapacity?: number;
  /** tracer channels carried by the liquid (≥ 3: dye optical densities first, see dye.ts) */
  tracers?: number;
  /** how many tracer channels the colour lattices carry (default 3: the dye only; up to `tracers`).
   * The lab layer asks for all of them to carry mixing fractions (docs/chemistry-in-the-liquid.md). */
  latticeChannels?: number;
  /** volume of one particle, m³ (1/N of MODEL.md); default 0.02 mL */
  particleVolume?: number;
  /** surface grid cells across a container's widest diameter */
  gridN?: number;
  seed?: number;
  gravity?: number;
  /** the bench top the puddle lies on (x, z extent, m; default 2 m × 2 m round the origin) */
  bench?: PuddleSpec;
  /** whether still glasses and solids sleep (default true; sleep.ts: it changes no result) */
  sleep?: boolean;
}

/** Work the world's steps have done, cumulative: what a sleeping glass saves shows here. */
export interface WorldWork {
  /** containers stepped (awake), one per container per step */
  containerSteps: number;
  /** wave sub-steps of the surfaces */
  waveSubsteps: number;
  /** colour-lattice steps (diffusion and coupling) */
  latticeSteps: number;
  /** wall and inner film sub-steps, and the puddle's */
  filmSubsteps: number;
  /** solid-body sub-steps */
  solidSubsteps: number;
}

export interface FaucetSpec {
  id: string;
  position: Readonly<Vec3>;
  /** flow when on, m³/s */
  flow: number;
  tracer?: ArrayLike<number>;
  on?: boolean;
}

export interface SinkSpec {
  id: string;
  min: Readonly<Vec3>;
  max: Readonly<Vec3>;
}

interface Faucet {
  id: string;
  position: Vec3;
  flow: number;
  conc: Float64Array;
  on: boolean;
  pending: number;
}

/** surface kick per absorbed particle: dz = KICK · (particle volume / cell area) · min(speed, 3 m/s)/(1 m/s) */
const KICK = 0.04;

const _rodScratch: RodInContainer = { submerged: 0, x: 0, z: 0, radius: 0 };
const _hit: GlassHit = { x: 0, z: 0 };
const _prev = new Vec3();
const _axis = new Vec3();
/** a moving rod wakes a sleeping glass whose bounding sphere it comes this close to, m */
const ROD_WAKE_MARGIN = 0.02;

export class LiquidWorld {
  readonly dt: number;
  readonly gravity: number;
  readonly tracers: number;
  readonly latticeChannels: number;
  readonly particleVolume: number;
  readonly gridN: number;
  readonly particles: ParticlePool;
  readonly containers: Container[] = [];
  readonly rods: Rod[] = [];
  private readonly byId = new Map<string, Container>();
  private readonly faucets: Faucet[] = [];
  private readonly sinks: SinkSpec[] = [];
  private readonly rng: Rng;
  time = 0;
  steps = 0;
  /** time and step count the clock counts from (a restored snapshot moves them) */
  private timeOrigin = 0;
  private stepsOrigin = 0;
  /** liquid at the start plus every source, m³ */
  initial = 0;
  sourced = 0;
  spilled = 0;
  drained = 0;
  readonly spilledTracer: Float64Array;
  readonly drainedTracer: Float64Array;
  readonly sourcedTracer: Float64Array;
  readonly initialTracer: Float64Array;
  readonly timer = new StepTimer(1024);
  maxSubsteps = 0;
  /** steps in which a surface or colour lattice hit its sub-step cap and slowed */
  cappedSteps = 0;
  /** particles a source released while the pool was full, waiting for room */
  readonly queued: EmitQueue;
  private readonly scratchConc: Float64Array;
  private readonly emitConc: Float64Array;
  /** the wall films, drips, the puddle, its run-off and the towels (films/wet.ts) */
  readonly wet: WetSurfaces;
  private readonly dripSink: DripSink;
  /** the solid bodies in the liquid: ice, marble chips, zinc granules, stir bars (solids/) */
  readonly solids: SolidSystem;
  /** the work done so far (tests count it; a still bench adds nothing) */
  readonly work: WorldWork = { containerSteps: 0, waveSubsteps: 0, latticeSteps: 0, filmSubsteps: 0, solidSubsteps: 0 };
  private sleepOn: boolean;
  /** each container's volume, plane and displaced volume at the start of the step */
  private readonly starts: StepStart[] = [];

  constructor(opts: WorldOptions = {}) {
    this.dt = opts.dt ?? 1 / 120;
    this.gravity = opts.gravity ?? GRAVITY;
    this.tracers = Math.max(3, opts.tracers ?? 3);
    this.latticeChannels = Math.max(3, Math.min(this.tracers, opts.latticeChannels ?? 3));
    this.particleVolume = opts.particleVolume ?? 2e-8;
    this.gridN = opts.gridN ?? 32;
    this.particles = new ParticlePool(opts.particleCapacity ?? 20000, this.tracers);
    this.rng = new Rng(opts.seed ?? 1);
    const K = this.tracers;
    this.spilledTracer = new Float64Array(K);
    this.drainedTracer = new Float64Array(K);
    this.sourcedTracer = new Float64Array(K);
    this.initialTracer = new Float64Array(K);
    this.solids = new SolidSystem(this.containers, K, this.gravity);
    this.scratchConc = new Float64Array(K);
    this.emitConc = new Float64Array(K);
    this.queued = new EmitQueue(K);
    this.wet = new WetSurfaces(opts.bench ?? DEFAULT_BENCH, K);
    this.sleepOn = opts.sleep ?? true;
    this.dripSink = {
      spawnDrop: (x, y, z, vx, vy, vz, vol, amounts, o, origin) => this.spawnDrop(x, y, z, vx, vy, vz, vol, amounts, o, origin),
      spilledDirect: (vol, amounts, o, origin) => {
        this.spilled += vol;
        this.containers[origin].spilledFrom += vol;
        for (let k = 0; k < this.tracers; k++) this.spilledTracer[k] += amounts[o + k];
      },
    };
  }

  addContainer(spec: ContainerSpec): Container {
    if (this.byId.has(spec.id)) throw new Error(`duplicate container id ${JSON.stringify(spec.id)}`);
    const c = new Container({ gridN: this.gridN, ...spec }, this.tracers, this.latticeChannels);
    this.containers.push(c);
    this.starts.push({ volume: 0, planeOffset: 0, displaced: 0 });
    this.byId.set(c.id, c);
    this.wet.addContainer(c);
    this.initial += c.volume;
    for (let k = 0; k < this.tracers; k++) this.initialTracer[k] += c.tracer[k];
    return c;
  }

  addRod(spec: RodSpec): Rod {
    if (this.byId.has(spec.id) || this.rods.some((r) => r.id === spec.id)) throw new Error(`duplicate object id ${JSON.stringify(spec.id)}`);
    const r = new Rod(spec);
    this.rods.push(r);
    return r;
  }

  rod(id: string): Rod {
    const r = this.rods.find((x) => x.id === id);
    if (!r) throw new Error(`no rod ${JSON.stringify(id)}`);
    return r;
  }

  container(id: string): Container {
    const c = this.byId.get(id);
    if (!c) throw new Error(`no container ${JSON.stringify(id)}`);
    return c;
  }

  hasContainer(id: string): boolean {
    return this.byId.has(id);
  }

  /**
   * Adds a solid body. Ice counts in the liquid totals as its water equivalent (its
   * mass as water, with the tracers of `solids.meltConc`, which the caller sets first), so melting
   * conserves them.
   */
  addSolid(spec: SolidSpec): SolidBody {
    if (this.byId.has(spec.id) || this.rods.some((r) => r.id === spec.id)) throw new Error(`duplicate object id ${JSON.stringify(spec.id)}`);
    const b = this.solids.add(spec);
    const w = b.waterEquivalent;
    this.initial += w;
    for (let k = 0; k < this.tracers; k++) this.initialTracer[k] += this.solids.meltConc[k] * w;
    return b;
  }

  addFaucet(spec: FaucetSpec): void {
    const conc = new Float64Array(this.tracers);
    if (spec.tracer) for (let k = 0; k < this.tracers; k++) conc[k] = spec.tracer[k] ?? 0;
    this.faucets.push({ id: spec.id, position: new Vec3().copy(spec.position), flow: Math.max(0, spec.flow), conc, on: spec.on ?? false, pending: 0 });
  }

  setFaucet(id: string, on: boolean, flow?: number): void {
    const f = this.faucets.find((x) => x.id === id);
    if (!f) throw new Error(`no faucet ${JSON.stringify(id)}`);
    f.on = on;
    if (flow !== undefined && flow >= 0 && Number.isFinite(flow)) f.flow = flow;
  }

  /** The taps' state, for snapshots. */
  faucetStates(): { id: string; on: boolean; flow: number; pending: number }[] {
    return this.faucets.map((f) => ({ id: f.id, on: f.on, flow: f.flow, pending: f.pending }));
  }

  /** Restores a tap's state (snapshots); unknown ids are ignored. */
  setFaucetState(id: string, on: boolean, flow: number, pending: number): void {
    const f = this.faucets.find((x) => x.id === id);
    if (!f) return;
    f.on = on;
    f.flow = Math.max(0, flow);
    f.pending = Math.max(0, pending);
  }

  addSink(spec: SinkSpec): void {
    this.sinks.push({ id: spec.id, min: new Vec3().copy(spec.min), max: new Vec3().copy(spec.max) });
    this.wet.addSink({ minX: spec.min.x, maxX: spec.max.x, minZ: spec.min.z, maxZ: spec.max.z });
  }

  /** Adds a paper towel (films/towel.ts): it wipes the puddle under it and is wrung out over a sink. */
  addTowel(spec: TowelSpec): Towel {
    if (this.hasObject(spec.id)) throw new Error(`duplicate object id ${JSON.stringify(spec.id)}`);
    return this.wet.addTowel(spec);
  }

  /** Sets an object's pose (a container or a rod); read at the next step. */
  setPose(id: string, position: Readonly<Vec3>, orientation: Readonly<Quat>): void {
    const c = this.byId.get(id);
    if (c) c.kin.setPose(position, orientation);
    else if (!this.wet.setTowelPose(id, position, orientation)) this.rod(id).kin.setPose(position, orientation);
  }

  hasObject(id: string): boolean {
    return this.byId.has(id) || this.rods.some((r) => r.id === id) || this.wet.towel(id) !== undefined;
  }

  /**
   * Releases liquid from a source at a point (a dropper's drop): `volume` m³ as particles of
   * about the world's particle volume, with tracer concentrations `conc` (per m³). What the
   * pool cannot take now waits in `queued` and is released as it frees up: all of it is sourced.
   */
  emit(position: Readonly<Vec3>, velocity: Readonly<Vec3>, volume: number, conc: ArrayLike<number>): void {
    if (!(volume > 0) || !Number.isFinite(volume) || !position.isFinite() || !velocity.isFinite()) return;
    // Concentrations the caller did not give (a short array) or gave as non-finite are 0.
    const c = this.emitConc;
    for (let k = 0; k < this.tracers; k++) {
      const v = conc[k];
      c[k] = v !== undefined && Number.isFinite(v) ? v : 0;
    }
    const n = Math.min(this.particles.capacity, Math.max(1, Math.round(volume / this.particleVolume)));
    const pv = volume / n;
    let emitted = 0;
    for (let i = 0; i < n; i++) {
      const j = this.particles.spawn(
        position.x + this.rng.signed() * 0.0008,
        position.y + i * 0.0015,
        position.z + this.rng.signed() * 0.0008,
        velocity.x,
        velocity.y,
        velocity.z,
        pv,
        c,
      );
      if (j < 0) this.queued.push(position.x, position.y + i * 0.0015, position.z, velocity.x, velocity.y, velocity.z, pv, c);
      emitted += pv;
    }
    this.sourced += emitted;
    for (let k = 0; k < this.tracers; k++) this.sourcedTracer[k] += c[k] * emitted;
  }

  /**
   * Liquid leaving a container through an outlet at its bottom (a burette's stopcock):
   * `volume` m³ taken from container `id`, with its tracers, and released as particles of about
   * the world's particle volume at `position` (m) with `velocity` (m/s). Not a source: the liquid
   * moves from the glass into flight, so the totals do not change. Nothing leaves while the
   * particle pool lacks room for all of it (the outlet waits). Returns the volume taken, m³.
   */
  dispense(id: string, volume: number, position: Readonly<Vec3>, velocity: Readonly<Vec3>): number {
    const c = this.container(id);
    if (!(volume > 0) || !Number.isFinite(volume) || !position.isFinite() || !velocity.isFinite()) return 0;
    const n = Math.max(1, Math.round(Math.min(volume, c.volume) / this.particleVolume));
    if (this.particles.capacity - this.particles.count < n) return 0;
    const amounts = this.emitConc;
    amounts.fill(0);
    const taken = c.withdraw(volume, amounts, 0, 0);
    if (!(taken > 0)) return 0;
    const inv = 1 / taken;
    for (let k = 0; k < this.tracers; k++) amounts[k] *= inv;
    const each = taken / n;
    for (let i = 0; i < n; i++) {
      this.particles.spawn(position.x + this.rng.signed() * 0.0002, position.y - i * 0.001, position.z + this.rng.signed() * 0.0002, velocity.x, velocity.y, velocity.z, each, amounts);
    }
    c.updatePlane();
    return taken;
  }

  /**
   * Liquid drawn from one container straight into another (a pipette's filler sucking liquid up
   * through its tip): `volume` m³ (at most what `from` holds) with its tracers, into
   * `to` at its axis. Nothing is sourced or lost. Returns the volume moved, m³.
   */
  transfer(fromId: string, toId: string, volume: number): number {
    const a = this.container(fromId);
    const b = this.container(toId);
    if (a === b || !(volume > 0) || !Number.isFinite(volume)) return 0;
    const amounts = this.emitConc;
    amounts.fill(0);
    const taken = a.withdraw(Math.min(volume, a.volume), amounts, 0, 0);
    if (!(taken > 0)) return 0;
    b.absorb(taken, amounts, 0, 0, 0, 0);
    a.updatePlane();
    b.updatePlane();
    return taken;
  }

  /** Whether still glasses and solids sleep (sleep.ts). Turning it off wakes them all. */
  get sleep(): boolean {
    return this.sleepOn;
  }

  set sleep(on: boolean) {
    this.sleepOn = on;
    if (!on) this.wakeAll();
  }

  /** Wakes every glass and solid (a restored world starts awake). */
  wakeAll(): void {
    for (const c of this.containers) c.wake();
    this.solids.wakeAll();
  }

  /** How many glasses are asleep. */
  sleepingCount(): number {
    let n = 0;
    for (const c of this.containers) if (c.asleep) n++;
    return n;
  }

  /** Sets the clock (a restored snapshot): later steps count on from this time and step count. */
  setClock(time: number, steps: number): void {
    this.time = time;
    this.steps = steps;
    this.timeOrigin = time;
    this.stepsOrigin = steps;
  }


  /** One fixed step: kinematics → planes → pouring → particles → surfaces. */
  step(): void {
    const t0 = this.timer.now();
    const dt = this.dt;
    let maxSub = 0;
    let capped = false;
    const sleep = this.sleepOn;
    const work = this.work;
    // A glass that moved wakes, and so do the solids on the bench (it may have come over one).
    let moved = !sleep;
    for (const c of this.containers) {
      c.kin.update(dt);
      if (!sleep || !kinAtRest(c.kin)) {
        moved = true;
        c.wake();
      }
    }
    for (const r of this.rods) {
      r.kin.update(dt);
      if (!kinAtRest(r.kin)) this.wakeNear(r);
    }
    for (let ci = 0; ci < this.containers.length; ci++) {
      const c = this.containers[ci];
      const st = this.starts[ci];
      st.volume = c.volume;
      st.planeOffset = c.planeOffset;
      st.displaced = c.displaced;
      if (c.asleep) continue;
      this.measureRods(c);
      c.updatePlane();
      c.driveSurface(this.gravity);
      this.pour(c, dt);
    }
    this.queued.release(this.particles);
    for (const f of this.faucets) this.runFaucet(f, dt);
    this.stepParticles(dt);
    work.filmSubsteps += this.wet.step(dt, this.gravity, this.containers, this.dripSink);
    const solids = this.solids.bodies.length > 0;
    if (solids) work.solidSubsteps += this.solids.step(dt, moved, sleep);
    for (let ci = 0; ci < this.containers.length; ci++) {
      const c = this.containers[ci];
      if (solids && this.solids.barOmega[ci] !== 0) c.wake();
      if (c.asleep) continue;
      work.containerSteps++;
      if (solids) c.stirring.setBar(this.solids.barOmega[ci], this.solids.barA[ci]);
      c.updatePlane();
      const rod = this.rodFor(c);
      const lattice = c.volume > 0 && !c.mixing.isUniform;
      const boost = c.stirring.step(dt, c.level, rod, lattice ? c.mixing.surface : null);
      if (!c.mixing.isUniform) work.latticeSteps++;
      c.mixing.step(dt, boost);
      const surfaceSlept = c.surface.sleeping;
      c.surface.step(dt);
      work.waveSubsteps += c.surface.lastSubsteps;
      maxSub = Math.max(maxSub, c.surface.lastSubsteps);
      capped ||= c.surface.lastCapped || c.mixing.surface.lastCapped || c.mixing.surface.lastAdvectCapped;
      if (!sleep) continue;
      const inner = this.wet.innerFilms[ci];
      const still = glassAtRest(c, this.starts[ci], surfaceSlept, rod !== null, !solids || this.solids.stillIn(ci), this.wet.films[ci], inner ? inner.film : null);
      c.quietSteps = still ? c.quietSteps + 1 : 0;
      if (c.quietSteps >= SLEEP_AFTER_STEPS) c.asleep = true;
    }
    this.maxSubsteps = Math.max(this.maxSubsteps, maxSub);
    if (capped) this.cappedSteps++;
    // Time is counted in steps, never accumulated: a run of n steps is at exactly n·dt.
    this.steps++;
    this.time = this.timeOrigin + (this.steps - this.stepsOrigin) * dt;
    this.timer.record(this.timer.now() - t0);
  }

  /** Wakes the glasses a moving rod may reach: its axis within a glass's bounding sphere (and a margin). */
  private wakeNear(r: Rod): void {
    const p = r.kin.position;
    r.kin.orientation.rotate(_axis.set(0, 1, 0), _axis);
    for (const c of this.containers) {
      if (!c.asleep) continue;
      const b = c.boundCentre;
      const t = Math.max(0, Math.min(r.length, (b.x - p.x) * _axis.x + (b.y - p.y) * _axis.y + (b.z - p.z) * _axis.z));
      const dx = p.x + _axis.x * t - b.x;
      const dy = p.y + _axis.y * t - b.y;
      const dz = p.z + _axis.z * t - b.z;
      const reach = c.boundRadius + r.radius + ROD_WAKE_MARGIN;
      if (dx * dx + dy * dy + dz * dz < reach * reach) c.wake();
    }
  }

  private readonly rodIn: RodInContainer = { submerged: 0, x: 0, z: 0, radius: 0 };
  private readonly toLocalBound = new Map<Container, { p: (w: Readonly<Vec3>, o: Vec3) => Vec3; d: (w: Readonly<Vec3>, o: Vec3) => Vec3 }>();

  /** The rods dipped in container c: their displaced volume (sets c.displaced). */
  private measureRods(c: Container): void {
    let displaced = 0;
    for (const r of this.rods) {
      const m = this.measure(c, r, _rodScratch);
      if (m.submerged > 0) displaced += ContainerStirring.displaced(r.radius, m.submerged);
    }
    // the solid bodies' submerged volume, as measured in the last step
    const ci = this.solids.bodies.length ? this.containers.indexOf(c) : -1;
    if (ci >= 0 && ci < this.solids.displaced.length) displaced += this.solids.displaced[ci];
    c.displaced = Math.min(displaced, Math.max(0, c.shape.profile.totalVolume - c.volume));
  }

  private measure(c: Container, r: Rod, out: RodInContainer): RodInContainer {
    let f = this.toLocalBound.get(c);
    if (!f) {
      f = { p: (w, o) => c.toLocal(w, o), d: (w, o) => c.orientation.unrotate(w, o) };
      this.toLocalBound.set(c, f);
    }
    return ContainerStirring.measure(r, f.p, f.d, c.up, c.planeOffset, c.shape.profile, out);
  }

  /** The first rod in container c's liquid, or null. */
  private rodFor(c: Container): RodInContainer | null {
    for (const r of this.rods) {
      const m = this.measure(c, r, this.rodIn);
      if (m.submerged > 0) return m;
    }
    return null;
  }

  /**
   * Liquid above the capacity at the current tilt leaves over the rim: the weir integrated along
   * the wetted rim (pouring/rim-weir.ts), the step's outflow integrated in fixed sub-steps
   * (pouring/overflow.ts) so that it does not depend on dt.
   */
  private pour(c: Container, dt: number): void {
    c.outflowRate = 0;
    c.head = 0;
    const vol = c.volume + c.displaced;
    const excess = vol - c.due - c.capacity;
    const n = c.up;
    c.rim.setTilt(n.x, n.y, n.z);
    let out = 0;
    if (excess > 1e-12 && c.volume > c.due) {
      const o = freeSurface(c.shape.profile, n.x, n.y, n.z, vol - c.due, c.planeOffset, c.overflow);
      integrateOverflow(c.rim, excess, c.volume - c.due, dt, o);
      out = o.out;
      c.head = Math.max(0, o.sEnd - c.rim.lowest);
      if (out > 0) {
        c.due += out;
        c.outflowRate = out / dt;
        c.rim.flowProfile(o.sMid);
      }
    }
    // What has gone over the rim leaves the glass as whole particles; when the flow stops, the
    // remainder goes as one smaller particle (a trickle that never quite stops keeps it in the glass).
    const pv = this.particleVolume;
    const room = this.particles.capacity - this.particles.count;
    let release = Math.min(Math.floor(c.due / pv), room) * pv;
    if (out === 0 && c.due > 0 && c.due < pv && room > 0) release = c.due;
    if (release > 0) {
      const r = c.shape.profile.radiusAt(c.level) * 0.9;
      const taken = c.withdraw(release, c.pendingTracer, r * pm.cos(c.lip.phi), r * pm.sin(c.lip.phi));
      c.pending += taken;
      c.outflowTotal += taken;
      c.due = c.due - release > 1e-18 ? Math.min(c.due - release, c.volume) : 0;
      c.updatePlane();
    }
    // the share that dribbles runs onto the outer wall; a rod held against the lip takes the rest down itself
    const rod = this.wet.dribble(c, this.containers.indexOf(c), dt, this.rods, this.gravity);
    const n0 = this.particles.count;
    this.emitPending(c);
    if (rod) this.wet.guideDownRod(this.particles, n0, rod, this.rng);
  }

  /** A drop off a glass's film: whole particles of about the particle volume, all or none. */
  private spawnDrop(x: number, y: number, z: number, vx: number, vy: number, vz: number, vol: number, amounts: Float64Array, o: number, origin: number): boolean {
    const n = Math.max(1, Math.round(vol / this.particleVolume));
    if (this.particles.capacity - this.particles.count < n) return false;
    const conc = this.scratchConc;
    const inv = 1 / vol;
    for (let k = 0; k < this.tracers; k++) conc[k] = amounts[o + k] * inv;
    const each = vol / n;
    for (let i = 0; i < n; i++) {
      const j = this.particles.spawn(x, y - i * 0.001, z, vx, vy, vz, each, conc);
      this.particles.origin[j] = origin;
    }
    return true;
  }

  /** Turns a container's pending outflow into whole particles at its lip, keeping the remainder. */
  private emitPending(c: Container): void {
    emitLipStream(c, this.containers.indexOf(c), this.particles, this.rng, this.particleVolume, this.gravity, this.scratchConc);
  }

  private runFaucet(f: Faucet, dt: number): void {
    const pv = this.particleVolume;
    if (!f.on || !(f.flow > 0)) {
      // Turned off: what the tap ran but had not yet released leaves as one last, smaller
      // particle, so the tap gave exactly flow × time.
      if (f.pending > 0 && !this.particles.full) this.spawnFromFaucet(f, f.pending);
      return;
    }
    f.pending += f.flow * dt;
    while (f.pending >= pv && !this.particles.full) this.spawnFromFaucet(f, pv);
    // What the pool could not take stays in the tap, never counted as sourced.
    if (this.particles.full) f.pending = Math.min(f.pending, pv);
  }

  private spawnFromFaucet(f: Faucet, v: number): void {
    this.particles.spawn(f.position.x + this.rng.signed() * 0.002, f.position.y, f.position.z + this.rng.signed() * 0.002, 0, -0.4, 0, v, f.conc);
    f.pending = f.pending - v > 1e-18 ? f.pending - v : 0;
    this.sourced += v;
    for (let k = 0; k < this.tracers; k++) this.sourcedTracer[k] += f.conc[k] * v;
  }

  private stepParticles(dt: number): void {
    const P = this.particles;
    const g = this.gravity;
    const K = this.tracers;
    const drop = 0.5 * g * dt * dt;
    let i = 0;
    while (i < P.count) {
      const x0 = P.px[i];
      const y0 = P.py[i];
      const z0 = P.pz[i];
      // Exact free fall over the step (not symplectic Euler, whose stream falls ½·g·t·dt too far:
      // the landing point would depend on dt).
      P.px[i] += P.vx[i] * dt;
      P.py[i] += P.vy[i] * dt - drop;
      P.pz[i] += P.vz[i] * dt;
      P.vy[i] -= g * dt;
      const x = P.px[i];
      const y = P.py[i];
      const z = P.pz[i];
      if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z) && Number.isFinite(P.vx[i] + P.vy[i] + P.vz[i]))) {
        // Never reached by valid input; kept so that a NaN can never spread. Counted as spilled.
        P.px[i] = x0;
        P.py[i] = y0;
        P.pz[i] = z0;
        this.spill(i, true);
        continue;
      }
      let gone = false;
      for (const s of this.sinks) {
        if (x >= s.min.x && x <= s.max.x && y >= s.min.y && y <= s.max.y && z >= s.min.z && z <= s.max.z) {
          this.drained += P.vol[i];
          for (let k = 0; k < K; k++) this.drainedTracer[k] += P.tracer[i * K + k];
          P.remove(i);
          gone = true;
          break;
        }
      }
      if (gone) continue;
      _prev.set(x0, y0, z0);
      // Liquid that left a glass over its rim never falls back into that glass: its stream
      // starts at the lip, where a discrete step could otherwise catch it.
      const from = P.origin[i];
      for (let ci = 0; ci < this.containers.length && !gone; ci++) {
        if (ci !== from) gone = this.collide(this.containers[ci], i);
      }
      if (gone) continue;
      if ((y <= 0 && !this.overSink(x, z)) || y < -1 || Math.abs(x) > 20 || Math.abs(z) > 20 || y > 50) {
        this.spill(i);
        continue;
      }
      i++;
    }
  }

  /** Whether (x, z) lies over a sink's basin (a particle there falls on into it). */
  private overSink(x: number, z: number): boolean {
    for (const s of this.sinks) if (x >= s.min.x && x <= s.max.x && z >= s.min.z && z <= s.max.z) return true;
    return false;
  }

  /** Particle i reached the bench top or went past it (into the puddle, or onto the floor off the bench), or went astray (the floor). */
  private spill(i: number, astray = false): void {
    const P = this.particles;
    const K = this.tracers;
    this.spilled += P.vol[i];
    const from = P.origin[i];
    if (from >= 0 && from < this.containers.length) this.containers[from].spilledFrom += P.vol[i];
    for (let k = 0; k < K; k++) this.spilledTracer[k] += P.tracer[i * K + k];
    if (astray) this.wet.lost(P.vol[i], P.tracer, i * K);
    else this.wet.land(P.px[i], P.pz[i], P.vol[i], P.tracer, i * K);
    P.remove(i);
  }

  /** Particle i against container c: absorbed into its liquid, or pushed off its glass. Returns true if absorbed. */
  private collide(c: Container, i: number): boolean {
    if (!collideWithGlass(c, this.particles, i, this.dt, _hit, _prev)) return false;
    this.absorbInto(c, i, _hit.x, _hit.z);
    return true;
  }

  private absorbInto(c: Container, i: number, lx: number, lz: number): void {
    const P = this.particles;
    const speed = Math.min(3, pm.hypot(P.vx[i], P.vy[i], P.vz[i]));
    const cell = c.surface.cell;
    const kick = (KICK * P.vol[i] * speed) / (cell * cell);
    const o = i * this.tracers;
    const inflow = c.inflowDye;
    if (inflow && P.tracer[o] <= 0 && P.tracer[o + 1] <= 0 && P.tracer[o + 2] <= 0) {
      // Clear liquid arriving here takes on the container's inflow colour: a counted colour source.
      for (let k = 0; k < 3; k++) {
        const q = inflow[k] * P.vol[i];
        P.tracer[o + k] = q;
        this.sourcedTracer[k] += q;
      }
    }
    c.absorb(P.vol[i], P.tracer, o, lx, lz, kick);
    P.remove(i);
  }

  /** Conservation accounting, m³. */
  totals(): {
    initial: number;
    sourced: number;
    inContainers: number;
    inFlight: number;
    spilled: number;
    drained: number;
    inSolids: number;
    /** in the wall films and their hanging drops (films/wet.ts) */
    onGlass: number;
    /** the spilled liquid's split: the puddle and the towels, the floor, the sink */
    onBench: number;
    onFloor: number;
    inSink: number;
    drift: number;
  } {
    let inC = 0;
    let pend = 0;
    for (const c of this.containers) {
      inC += c.volume;
      pend += c.pending;
    }
    const inFlight = this.particles.totalVolume() + this.queued.totalVolume() + pend;
    const inSolids = this.solids.waterEquivalent();
    const onGlass = this.wet.onGlass();
    const drift = inC + inFlight + onGlass + this.spilled + this.drained + inSolids - (this.initial + this.sourced);
    const w = this.wet;
    return { initial: this.initial, sourced: this.sourced, inContainers: inC, inFlight, spilled: this.spilled, drained: this.drained, inSolids, onGlass, onBench: w.onBench(), onFloor: w.puddle.floor, inSink: w.puddle.sink, drift };
  }

  /** Tracer accounting per channel: (in containers + in flight + spilled + drained) − (initial + sourced). */
  tracerDrift(out: Float64Array): Float64Array {
    const K = this.tracers;
    out.fill(0);
    for (const c of this.containers) for (let k = 0; k < K; k++) out[k] += c.tracer[k] + c.pendingTracer[k];
    this.particles.addTracerTotals(out);
    this.queued.addTracerTotals(out);
    this.wet.addGlassTracers(out);
    const ice = this.solids.waterEquivalent();
    for (let k = 0; k < K; k++) out[k] += this.spilledTracer[k] + this.drainedTracer[k] + this.solids.meltConc[k] * ice - this.initialTracer[k] - this.sourcedTracer[k];
    return out;
  }

  /** Counts non-finite numbers anywhere in the model state. */
  nanCount(): number {
    let n = 0;
    const bad = (v: number) => (Number.isFinite(v) ? 0 : 1);
    const P = this.particles;
    for (let i = 0; i < P.count; i++) n += bad(P.px[i]) + bad(P.py[i]) + bad(P.pz[i]) + bad(P.vx[i]) + bad(P.vy[i]) + bad(P.vz[i]) + bad(P.vol[i]);
    for (let i = 0; i < P.count * this.tracers; i++) n += bad(P.tracer[i]);
    for (const c of this.containers) {
      n += bad(c.volume) + bad(c.planeOffset) + bad(c.capacity) + bad(c.level) + bad(c.pending);
      for (const v of c.tracer) n += bad(v);
      const h = c.surface.heights;
      for (let i = 0; i < h.length; i++) n += bad(h[i]) + bad(c.surface.w[i]) + bad(c.surface.wPrev[i]);
    }
    n += bad(this.spilled) + bad(this.drained) + bad(this.sourced) + this.queued.nanCount() + this.solids.nanCount() + this.wet.nanCount();
    return n;
  }
}
