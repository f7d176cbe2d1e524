// The lab as one model (after PhET's model/view split): it owns the LiquidWorld, its
// chemistry and the primaries table, and the dispensers (dropper bottles, wash bottles, the
// tap) and the burettes' stopcocks (burette.ts) and the instruments (pH meters,
// thermometers, pH strips: src/lab/instruments) as model objects. Its inputs — setPose, drop,
// setSqueezing, setTap, setStopcock, setSuction, setProbe, calibrateMeter, dip, invert, release, reset, restore — are the only writers of the world: the browser's input layer, the script driver
// (`meniscus run`, lesson replays, the browser's ?replay), the fuzzers, the action-log replay
// and snapshot restore all go through them, so the same inputs give the same bits headless and
// in the browser. One clock: advance(frame dt) runs whole fixed steps through one accumulator
// with one frame clamp (src/liquid/clock.ts); each step is the driver's inputs, the squirts,
// the world step, then the chemistry step. A recorder attached with record() sees every input
// once, in order, and every step. Units: SI inside (m, m³, s); reports in mL, mm, degrees.

import { FixedStepClock } from '../liquid/clock';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { LiquidWorld } from '../liquid/world';
import { type BenchSpec, buildLabBench, type LabBench, WATER_PRIMARY } from './lab-builder';
import type { LabChemistry } from './lab-chemistry';
import { type LabSnapshot, restoreLab, snapshotLab } from './lab-snapshot';
import { type LabReport, labReport } from './report';
import { DEFAULT_DROP_VOLUME, Dropper, TAP_ID, WASH_SQUIRT_RATE, WashBottle } from './dispensers';
import type { PrimaryTable } from './primaries';
import { BURETTE_DROP_SPEED, BURETTE_TIP_BELOW, Burette } from './burette';
import { funnelHead, funnelSeat, isFunnel } from './funnel';
import { orificeOutflow } from '../liquid/volumetric/delivery';
import { FUNNEL_STEM_BORE } from '../liquid/volumetric/glassware';
import { PIPETTE_DRAW_RATE, Pipette, pipetteOutflow, SUCTION_MODES, type SuctionMode } from './pipette';
import { type InstrumentSpec, Instruments, PROBE_DEFAULT_HEIGHT } from './instruments/instruments';
import { hasStopper, INVERSION_MIX } from './vol-flask';
import { type BenchPlate, type BenchSolid, Stirrers } from './solids-lab';
import { RHO_CP } from './heat';
import { LATENT_HEAT } from '../liquid/solids/melt';
import { MELT_WATER_DENSITY } from '../liquid/solids/kinds';
import { Heaters } from './hotplate';
import { ROOM_TEMPERATURE_C } from './heat';

/** What a recorder is told: every input as the model applies it, and every fixed step. */
export interface LabRecorder {
  pose(id: string, position: Readonly<Vec3>, orientation: Readonly<Quat>): void;
  drop(dropper: string): void;
  squeeze(id: string, on: boolean): void;
  tap(on: boolean, flow: number | undefined): void;
  /** a burette's stopcock turned to `open` (0..1) */
  stopcock(burette: string, open: number): void;
  /** a pipette's filler set to a mode */
  suction(pipette: string, mode: SuctionMode): void;
  /** a meter's or thermometer's probe put into a glass at (x, h) m, or into its holder (null) */
  probe?(instrument: string, container: string | null, x: number, h: number): void;
  /** a pH meter calibrated against a buffer of pH `buffer` */
  calibrate?(meter: string, buffer: number): void;
  /** a pH strip dipped into a glass */
  dip?(strips: string, container: string): void;
  /** a stoppered volumetric flask inverted once */
  invert?(container: string): void;
  /** a solid body dropped into a glass */
  dropSolid?(solid: string, container: string): void;
  /** a held solid body let go */
  releaseSolid?(solid: string): void;
  /** a hot plate's stirrer set to rpm */
  stirrer?(plate: string, rpm: number): void;
  /** a hot plate's heater set to set_C °C, or off (null) */
  hotplate?(plate: string, set_C: number | null): void;
  /** a delivery tube leads the gas `from` releases into `into` (null: the tube taken out) */
  gasTube?(from: string, into: string | null): void;
  release(position: Readonly<Vec3>, velocity: Readonly<Vec3>, volume: number, conc: ArrayLike<number>): void;
  reset(): void;
  restore(snapshot: LabSnapshot): void;
  /** after each fixed step */
  step(): void;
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

const _p = new Vec3();
const _v = new Vec3();
const _s = new Vec3();

export class LabModel {
  readonly bench: string;
  readonly world: LiquidWorld;
  readonly chemistry: LabChemistry;
  readonly primaries: PrimaryTable;
  /** primary index per container id, dropper id and WATER_PRIMARY (−1: none) */
  readonly primaryOf: ReadonlyMap<string, number>;
  readonly droppers = new Map<string, Dropper>();
  readonly washBottles = new Map<string, WashBottle>();
  /** the funnels' container ids: each runs out through its stem every step (funnel.ts) */
  readonly funnels: string[] = [];
  /** the burettes' stopcocks, by the burette's container id */
  readonly burettes = new Map<string, Burette>();
  /** the volumetric pipettes and their fillers, by the pipette's container id */
  readonly pipettes = new Map<string, Pipette>();
  /** inversions of each stoppered flask since the start or the last reset (the view draws each one, src/view/inversionView.ts) */
  readonly inversions = new Map<string, number>();
  /** the pH meters, thermometers and pH strips */
  readonly instruments: Instruments;
  /** tracer concentrations of tap water, per m³ */
  readonly tapWater: Float64Array;
  /** the hot plates' magnetic stirrers */
  readonly stirrers: Stirrers;
  /** the hot plates' heaters (hotplate.ts) */
  readonly heaters: Heaters;
  private readonly clock: FixedStepClock;
  private readonly initial: LabSnapshot;
  /** the delivery tubes the bench starts with (containers' gasTo) */
  private readonly tubes: readonly (readonly [string, string])[];
  private readonly restPoses = new Map<string, [Vec3, Quat]>();
  private recorder: LabRecorder | null = null;
  private driver: LabDriver | null = null;
  private readonly dropListeners: DropListener[] = [];
  private readonly stepListeners: (() => void)[] = [];
  private readonly stepFn = () => this.step();

  constructor(spec: LabModelSpec) {
    const b: LabBench = buildLabBench(spec);
    this.bench = spec.bench;
    this.world = b.world;
    this.chemistry = b.chemistry;
    this.primaries = b.primaries;
    this.primaryOf = b.primaryOf;
    this.tapWater = b.concOf.get(WATER_PRIMARY)!;
    for (const d of spec.droppers) {
      const dropper = new Dropper(d.id, b.concOf.get(d.id)!, d.dropVolume ?? DEFAULT_DROP_VOLUME);
      if (d.position) dropper.setPose(d.position, d.orientation ?? new Quat());
      this.droppers.set(d.id, dropper);
      this.restPoses.set(d.id, [dropper.position.clone(), dropper.orientation.clone()]);
    }
    for (const w of spec.washBottles ?? []) {
      const bottle = new WashBottle(w.id, this.tapWater);
      bottle.setPose(w.position, w.orientation ?? new Quat());
      this.washBottles.set(w.id, bottle);
      this.restPoses.set(w.id, [bottle.position.clone(), bottle.orientation.clone()]);
    }
    for (const c of this.world.containers) {
      if (c.shape.stopcock) this.burettes.set(c.id, new Burette(c.id));
      if (isFunnel(c.shape)) this.funnels.push(c.id);
      const sc = c.shape.scale;
      if (c.shape.kind === 'pipette' && sc?.direction === 'mark') this.pipettes.set(c.id, new Pipette(c.id, sc.zero, sc.zero - sc.range));
    }
    this.instruments = new Instruments(spec.instruments ?? [], this.world, this.primaries);
    this.tubes = spec.containers.filter((c) => c.gasTo).map((c) => [c.id, c.gasTo!] as const);
    for (const [from, into] of this.tubes) this.chemistry.setTube(from, into);
    this.instruments.temperatureOf = (id) => this.chemistry.container(id).heat?.temperature_C ?? ROOM_TEMPERATURE_C;
    // the solids: ice melts into the bench's water, at 0 °C and less the latent heat
    // it took from the liquid (the heat channel, heat.ts), so the glass cools by the tracers alone
    const melt = this.world.solids.meltConc;
    melt.set(this.tapWater);
    if (b.heat) melt[b.heat.index] += RHO_CP * (0 - ROOM_TEMPERATURE_C) - LATENT_HEAT * MELT_WATER_DENSITY;
    const heatOf = this.world.containers.map((c) => this.chemistry.containers.find((cc) => cc.container === c)?.heat ?? null);
    this.world.solids.heat = { temperature: (i) => heatOf[i]?.temperature_C ?? ROOM_TEMPERATURE_C };
    for (const s of spec.solids ?? []) this.world.addSolid({ id: s.id, kind: s.kind, size: s.size, position: s.position, orientation: s.orientation });
    this.stirrers = new Stirrers(spec.plates ?? []);
    this.heaters = new Heaters(spec.plates ?? [], this.world.dt);
    this.clock = new FixedStepClock(this.world.dt);
    this.initial = snapshotLab(this.world, this.bench);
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

  // ——— inputs: the only writers of the world ———

  /** Poses a container, rod, dropper or wash bottle (model coordinates). Returns false for an unknown id or a non-finite pose. */
  setPose(id: string, position: Readonly<Vec3>, orientation: Readonly<Quat>): boolean {
    if (!position.isFinite() || !Number.isFinite(orientation.x + orientation.y + orientation.z + orientation.w)) return false;
    const dispenser = this.droppers.get(id) ?? this.washBottles.get(id);
    const solid = dispenser ? undefined : this.world.solids.body(id);
    if (dispenser) dispenser.setPose(position, orientation);
    else if (solid) this.world.solids.hold(solid, position, orientation);
    else if (this.world.hasObject(id)) this.world.setPose(id, position, orientation);
    else return false;
    this.recorder?.pose(id, position, orientation);
    return true;
  }

  /** One drop from a dropper, released at its tip. Returns false for an unknown dropper. */
  drop(dropperId: string): boolean {
    const d = this.droppers.get(dropperId);
    if (!d) return false;
    this.recorder?.drop(dropperId);
    this.world.emit(d.dropPoint(_p), d.dropVelocity(_v), d.dropVolume, d.conc);
    for (const l of this.dropListeners) l(this.world.time, dropperId, d.dropVolume * 1e6);
    return true;
  }

  /** Squeezes (or lets go of) a wash bottle: it squirts at WASH_SQUIRT_RATE every step while squeezed. */
  setSqueezing(id: string, on: boolean): boolean {
    const w = this.washBottles.get(id);
    if (!w || w.squeezing === on) return !!w;
    w.squeezing = on;
    this.recorder?.squeeze(id, on);
    return true;
  }

  /** Turns the tap on or off; `flow` (m³/s) changes its rate. */
  setTap(on: boolean, flow?: number): void {
    if (flow !== undefined && !(Number.isFinite(flow) && flow >= 0)) return;
    this.recorder?.tap(on, flow);
    this.world.setFaucet(TAP_ID, on, flow);
  }

  /**
   * Where a funnel set down at (x, z) stands (funnel.ts): in the mouth of the narrow glass under
   * it, written to `out`; null for anything else, or with no such glass under it.
   */
  seatOf(id: string, x: number, z: number, out: Vec3): Vec3 | null {
    if (!this.funnels.includes(id)) return null;
    return funnelSeat(this.world.container(id).shape, this.world.containers, x, z, out);
  }

  /** Turns a burette's stopcock to `open` (0 closed … 1 fully open; clamped). Returns false for a glass without a stopcock or a non-finite opening. */
  setStopcock(id: string, open: number): boolean {
    const b = this.burettes.get(id);
    if (!b || !Number.isFinite(open)) return false;
    const o = Math.max(0, Math.min(1, open));
    this.recorder?.stopcock(id, o);
    b.open = o;
    return true;
  }

  /** Sets a pipette's filler: 'draw', 'to-mark' (draws and stops at the mark), 'hold' or 'release' (free delivery to the tip's residue). False for a glass that is no volumetric pipette or an unknown mode. */
  setSuction(id: string, mode: SuctionMode): boolean {
    const p = this.pipettes.get(id);
    if (!p || !SUCTION_MODES.includes(mode)) return false;
    this.recorder?.suction(id, mode);
    p.mode = mode;
    return true;
  }

  /**
   * Puts a pH meter's or thermometer's probe into glass `container`, its tip at offset `x` from the
   * axis (along the interior plane) and height `h` above the inside bottom (m; clamped into the
   * glass), or back into its holder (null). False for an unknown instrument or glass, or a non-finite tip.
   */
  setProbe(id: string, container: string | null, x = 0, h = PROBE_DEFAULT_HEIGHT): boolean {
    if (!this.instruments.probe(id, container, x, h)) return false;
    this.recorder?.probe?.(id, container, x, h);
    return true;
  }

  /** Calibrates a pH meter against a buffer of pH `buffer` (its probe in that buffer, settled). False for an unknown meter, a pH outside 0..14, or a second buffer too close to the first. */
  calibrateMeter(id: string, buffer: number): boolean {
    const m = this.instruments.meters.get(id);
    if (!m || !(Number.isFinite(buffer) && buffer >= 0 && buffer <= 14)) return false;
    if (!m.calibrate(buffer)) return false;
    this.recorder?.calibrate?.(id, buffer);
    return true;
  }

  /** Dips a fresh pH strip from pad `id` into glass `container`. False for an unknown pad or glass, or an empty one. */
  dip(id: string, container: string): boolean {
    if (!this.instruments.dip(id, container)) return false;
    this.recorder?.dip?.(id, container);
    return true;
  }

  /** Inverts a stoppered volumetric flask once: its contents mix (vol-flask.ts). False for a glass without a stopper or an empty one. */
  invert(id: string): boolean {
    if (!this.world.hasContainer(id)) return false;
    const c = this.world.container(id);
    if (!hasStopper(c.shape) || !(c.volume > 0)) return false;
    this.recorder?.invert?.(id);
    c.mixing.blend(INVERSION_MIX);
    this.inversions.set(id, (this.inversions.get(id) ?? 0) + 1);
    return true;
  }

  /**
   * Puts a delivery tube from glass `from` (closed by a bung that carries the tube) into the liquid
   * of `into`: the gas `from` releases — what it released so far and from now on — dissolves there
   * (lab-chemistry.ts); into null takes the tube out. False for an unknown glass, a tube
   * into itself, or a run in which no liquid can release a gas.
   */
  setGasTube(from: string, into: string | null): boolean {
    if (!this.chemistry.setTube(from, into)) return false;
    this.recorder?.gasTube?.(from, into);
    return true;
  }

  /** Drops a solid body into a glass: it is let go just over the glass's mouth. False for an unknown solid or glass, or a melted one. */
  dropSolid(solid: string, into: string): boolean {
    const b = this.world.solids.body(solid);
    if (!b || !b.present || !this.world.hasContainer(into)) return false;
    this.recorder?.dropSolid?.(solid, into);
    this.world.solids.dropInto(b, this.world.containers.indexOf(this.world.container(into)));
    return true;
  }

  /** Lets go of a held solid body (posed by setPose): it falls with the speed it moved at. */
  releaseSolid(solid: string): boolean {
    const b = this.world.solids.body(solid);
    if (!b) return false;
    this.recorder?.releaseSolid?.(solid);
    this.world.solids.release(b);
    return true;
  }

  /** Sets a hot plate's magnetic stirrer, rpm (0 off; clamped to STIRRER_MAX_RPM). False for an unknown plate or a non-finite speed. */
  setStirrer(plate: string, rpm: number): boolean {
    if (!this.stirrers.plates.has(plate) || !Number.isFinite(rpm)) return false;
    this.recorder?.stirrer?.(plate, rpm);
    return this.stirrers.set(plate, rpm);
  }

  /** Switches a hot plate's heater to `set_C` °C (clamped to PLATE_SET_RANGE_C) or off (null). False for an unknown plate or a non-finite setting. */
  setHotplate(plate: string, set_C: number | null): boolean {
    if (!this.heaters.plates.has(plate) || (set_C !== null && !Number.isFinite(set_C))) return false;
    this.recorder?.hotplate?.(plate, set_C);
    return this.heaters.set(plate, set_C);
  }

  get tapOn(): boolean {
    return this.world.faucetStates().some((f) => f.id === TAP_ID && f.on);
  }

  /** Releases liquid at a point (the raw input of version-1 action logs; the lab's own tools use drop and setSqueezing). */
  release(position: Readonly<Vec3>, velocity: Readonly<Vec3>, volume: number, conc: ArrayLike<number>): void {
    this.recorder?.release(position, velocity, volume, conc);
    this.world.emit(position, velocity, volume, conc);
  }

  /** The whole bench back to how it was built: liquid, poses, dispensers, the tap. */
  reset(): void {
    this.recorder?.reset();
    this.inversions.clear();
    this.applySnapshot(this.initial);
    for (const cc of this.chemistry.containers) cc.kinetics?.reset();
    for (const c of this.world.containers) this.chemistry.setTube(c.id, this.tubes.find(([from]) => from === c.id)?.[1] ?? null);
    for (const b of this.burettes.values()) {
      b.open = 0;
      b.pendant = 0;
      b.drops = 0;
    }
    for (const p of this.pipettes.values()) p.mode = 'hold';
    this.instruments.reset();
    this.stirrers.reset();
    this.heaters.reset();
    for (const [id, [p, q]] of this.restPoses) (this.droppers.get(id) ?? this.washBottles.get(id))?.setPose(p, q);
  }

  /** Restores a saved lab (throws SnapshotError naming the field when it does not fit this bench). */
  restore(raw: unknown): void {
    this.applySnapshot(raw);
    this.recorder?.restore(raw as LabSnapshot);
  }

  private applySnapshot(raw: unknown): void {
    restoreLab(this.world, this.chemistry, this.bench, raw);
    for (const w of this.washBottles.values()) w.squeezing = false;
    for (const p of this.pipettes.values()) p.mode = 'hold';
    const saved = (raw as LabSnapshot).stopcocks;
    for (const b of this.burettes.values()) {
      const st = saved?.[b.id];
      const ok = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x) && x >= 0;
      b.open = st && ok(st.open) ? Math.min(1, st.open) : 0;
      b.pendant = st && ok(st.pendant) ? Math.min(st.pendant, this.world.container(b.id).volume) : 0;
      b.drops = st && ok(st.drops) ? Math.floor(st.drops) : 0;
    }
    this.instruments.restore((raw as LabSnapshot).instruments);
    this.stirrers.restore((raw as LabSnapshot).stirrers);
    this.heaters.restore((raw as LabSnapshot).hotplates);
    const gas = (raw as LabSnapshot).gas;
    for (const cc of this.chemistry.containers) cc.kinetics?.restore(gas && typeof gas === 'object' ? gas[cc.container.id] : undefined);
    this.clock.reset();
  }

  snapshot(now = new Date()): LabSnapshot {
    const snap = snapshotLab(this.world, this.bench, now);
    if (this.burettes.size) {
      snap.stopcocks = Object.create(null) as NonNullable<LabSnapshot['stopcocks']>;
      for (const b of this.burettes.values()) snap.stopcocks[b.id] = { open: b.open, pendant: b.pendant, drops: b.drops };
    }
    const inst = this.instruments.snapshot();
    if (inst) snap.instruments = inst;
    const stir = this.stirrers.snapshot();
    if (stir) snap.stirrers = stir;
    const heat = this.heaters.snapshot();
    if (heat) snap.hotplates = heat;
    if (this.chemistry.rates?.gases.length) {
      snap.gas = Object.create(null) as NonNullable<LabSnapshot['gas']>;
      for (const cc of this.chemistry.containers) if (cc.kinetics) snap.gas[cc.container.id] = cc.kinetics.snapshot();
    }
    return snap;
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

  /** One fixed step: the driver's inputs, squirts, the world, the chemistry; then the recorder and the step listeners. */
  step(): void {
    const drv = this.driver;
    if (drv) {
      drv.beforeStep(this);
      if (drv.finished) this.driver = null;
    }
    const dt = this.world.dt;
    for (const w of this.washBottles.values()) if (w.squeezing) this.world.emit(w.nozzle(_p), w.squirtVelocity(_v), WASH_SQUIRT_RATE * dt, w.conc);
    for (const b of this.burettes.values()) if (b.open > 0) this.runBurette(b, dt);
    for (const id of this.funnels) this.runFunnel(id, dt);
    for (const p of this.pipettes.values()) if (p.mode !== 'hold') this.runPipette(p, dt);
    if (this.world.solids.bodies.length) this.stirrers.apply(this.world);
    this.world.step();
    this.heaters.step(this.chemistry);
    this.chemistry.step(dt);
    this.instruments.step();
    this.recorder?.step();
    for (const l of this.stepListeners) l();
  }

  /** A burette's step: the orifice law on the head above the tip; drops or a stream from the tip (burette.ts). */
  private runBurette(b: Burette, dt: number): void {
    const c = this.world.container(b.id);
    const tip = c.toWorld(_s.set(0, -BURETTE_TIP_BELOW, 0), _p);
    const surface = c.toWorld(_s.set(0, c.level, 0), _v);
    const h = c.volume > 0 ? surface.y - tip.y : 0;
    const out = b.advance(h, dt, c.volume, this.world.gravity);
    if (!(out > 0)) return;
    const speed = b.dripping ? BURETTE_DROP_SPEED : Math.min(1, 0.97 * Math.sqrt(2 * this.world.gravity * Math.max(0, h)));
    b.left(this.world.dispense(b.id, out, tip, _v.set(0, -speed, 0)));
  }

  /** A funnel's step: what its stem lets through under the head of its liquid, a stream from the stem's end (funnel.ts). */
  private runFunnel(id: string, dt: number): void {
    const c = this.world.container(id);
    if (!(c.volume > 0)) return;
    const tip = c.toWorld(_s.set(0, 0, 0), _p);
    const surface = c.toWorld(_s.set(0, c.level, 0), _v).y;
    const h = funnelHead(c, this.world.containers, tip, surface);
    const out = Math.min(c.volume, orificeOutflow(FUNNEL_STEM_BORE, h, this.world.gravity) * dt);
    if (!(out > 1e-15)) return;
    const speed = Math.min(1.5, 0.97 * Math.sqrt(2 * this.world.gravity * h));
    c.toWorld(_s.set(0, -0.002, 0), _p);
    this.world.dispense(id, out, _p, _v.set(0, -speed, 0));
  }

  /** A pipette's step: its filler draws from the glass the tip is in, or it delivers freely through the tip (pipette.ts). */
  private runPipette(p: Pipette, dt: number): void {
    const c = this.world.container(p.id);
    const tip = c.toWorld(_s.set(0, 0, 0), _p);
    if (p.mode === 'release') {
      const out = Math.min(c.volume - p.residue, pipetteOutflow(c.level * c.up.y, this.world.gravity) * dt);
      if (out > 1e-15) this.world.dispense(p.id, out, tip.add(_s.set(0, -0.003, 0)), _v.set(0, -0.2, 0));
      return;
    }
    let want = PIPETTE_DRAW_RATE * dt;
    if (p.mode === 'to-mark') {
      want = Math.min(want, p.markVolume - c.volume);
      if (!(want > 1e-15)) {
        p.mode = 'hold';
        return;
      }
    }
    for (const src of this.world.containers) {
      if (src === c || src.volume <= 0) continue;
      const l = src.toLocal(tip, _v);
      if (l.y > 0 && l.y < src.planeOffset / Math.max(0.2, src.up.y) && l.x * l.x + l.z * l.z < src.shape.profile.radiusAt(l.y) ** 2) {
        this.world.transfer(src.id, p.id, want);
        return;
      }
    }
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

  onStep(l: () => void): () => void {
    this.stepListeners.push(l);
    return () => this.stepListeners.splice(this.stepListeners.indexOf(l) >>> 0, 1);
  }

  /** The pose of any object the model holds, into `position` and `orientation`; false for an unknown id. */
  poseOf(id: string, position: Vec3, orientation: Quat): boolean {
    const d = this.droppers.get(id) ?? this.washBottles.get(id);
    if (d) {
      position.copy(d.position);
      orientation.copy(d.orientation);
      return true;
    }
    if (this.world.hasContainer(id)) {
      const c = this.world.container(id);
      position.copy(c.position);
      orientation.copy(c.orientation);
      return true;
    }
    const solid = this.world.solids.body(id);
    if (solid) {
      this.world.solids.worldPose(solid, position, orientation);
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

  /** The typed report: liquid, vortex, colour mass and chemistry per container, totals, diagnostics. */
  report(): LabReport {
    return labReport(this.world, this.chemistry, this.instruments, this.heaters);
  }
}
