// One piece of glassware holding volume liquid (MODEL.md §1–2): a shape, a kinematic pose,
// the liquid volume (m³) with its conserved tracer amounts (K channels; 0..2 = dye
// colour mass), and the free surface. The free surface is the world-horizontal plane
// n·p = s in cavity-local coordinates (n = world up seen from the container), found so that
// the cavity below it holds the volume, with the wave heightfield on top of it.

import * as pm from './math/portable';
import { lowestLipPoint, planeForVolume, volumeUnderPlane, type LipPoint } from './geometry/tilted';
import type { ContainerShape } from './geometry/shape';
import { Kinematics } from './kinematics';
import type { Quat } from './math/quat';
import { Vec3 } from './math/vec3';
import { Heightfield } from './surface/heightfield';
import { GRAVITY } from './pouring/weir';
import { COLOUR_CHANNELS, ContainerMixing } from './mixing';
import { ContainerStirring } from './stirring';
import { RimWeir } from './pouring/rim-weir';
import type { OverflowState } from './pouring/overflow';
import { sloshDampingTime } from './surface/slosh-damping';

export interface ContainerSpec {
  id: string;
  shape: ContainerShape;
  position: Readonly<Vec3>;
  orientation: Readonly<Quat>;
  /** initial liquid volume, m³ */
  volume_m3?: number;
  /** tracer concentrations of the initial liquid, per m³ (dye optical densities first, see dye.ts) */
  tracer?: ArrayLike<number>;
  /** surface grid cells across the widest diameter */
  gridN?: number;
}

const _v = new Vec3();

/**
 * Phase speed of the fundamental sloshing mode, m/s: deep-water dispersion
 * c = √(g/k · tanh(k·h)) with k = 1.84/R (the first zero of J₁′ in a circular tank).
 * Shallow liquid carries slower waves. Clamped to a sensible range for tiny or empty glasses.
 */
export function waveSpeed(radius: number, depth: number, g = GRAVITY): number {
  const R = Math.max(radius, 0.002);
  const k = 1.84 / R;
  const c = Math.sqrt((g / k) * pm.tanh(k * Math.max(depth, 0.0005)));
  return Math.max(0.05, Math.min(1, c));
}

export class Container {
  readonly id: string;
  readonly shape: ContainerShape;
  readonly kin: Kinematics;
  /** liquid volume, m³ */
  volume: number;
  /** tracer amounts, per channel */
  readonly tracer: Float64Array;
  /** volume taken out of the glass to become particles this step, m³, and its tracers (0 after the step unless the pool was full) */
  pending = 0;
  /** volume the weir has sent over the rim that is not yet a whole particle, m³: still in the glass
   * (counted in `volume`), so nothing is "in flight" that is not */
  due = 0;
  readonly pendingTracer: Float64Array;
  readonly surface: Heightfield;
  /** where the colours are: surface lattice and interior plane (MODEL.md §3) */
  readonly mixing: ContainerMixing;
  /** the stir detector, dip, spiral waves (MODEL.md §4) */
  readonly stirring: ContainerStirring;
  /** world up in the cavity-local frame */
  readonly up = new Vec3(0, 1, 0);
  /** the free surface plane offset: n·p = s, m */
  planeOffset = 0;
  /** the volume the container holds at its current tilt, m³ */
  capacity = 0;
  readonly lip: LipPoint = { s: 0, phi: 0 };
  /** upright level of the liquid (volume plus displaced), m above the inside bottom */
  level = 0;
  /**
   * The colour (dye optical densities, per m³) that clear liquid arriving here is drawn with —
   * the experiment file's `inflow_color`, e.g. a reagent shown in its colour. null: none.
   */
  inflowDye: Float64Array | null = null;
  /** volume displaced by objects dipped in the liquid (the glass rod), m³ */
  displaced = 0;
  /** outflow over the lip in the last step, m³/s, and the weir head (free surface over the lowest rim point), m */
  outflowRate = 0;
  head = 0;
  /** the rim as a weir (rim-weir.ts), and the last step's overflow integration */
  readonly rim: RimWeir;
  readonly overflow: OverflowState = { s0: 0, area: 0, out: 0, sMid: 0, sEnd: 0 };
  /** cumulative volume that left over the rim, arrived (absorbed particles), and of this container's outflow that was spilled, m³ */
  outflowTotal = 0;
  inflowTotal = 0;
  spilledFrom = 0;
  /** scratch: a parcel's tracer concentrations and the amounts the lattices gave up, per lattice channel */
  private readonly cScratch: Float64Array;
  private readonly amountScratch: Float64Array;
  private cacheUp = new Vec3(Number.NaN, 0, 0);
  private cacheVolume = Number.NaN;
  /** bounding sphere in the world (centre, radius) */
  readonly boundCentre = new Vec3();
  boundRadius = 0;
  /** at rest and not stepped: the world skips it until something touches it (sleep.ts) */
  asleep = false;
  /** consecutive steps it has ended at rest (it sleeps after SLEEP_AFTER_STEPS) */
  quietSteps = 0;

  /** `latticeChannels`: how many of the tracers the colour lattices carry (3: the dye only; up to `tracers`) */
  constructor(spec: ContainerSpec, tracers: number, latticeChannels = COLOUR_CHANNELS) {
    this.id = spec.id;
    this.shape = spec.shape;
    this.kin = new Kinematics(spec.position, spec.orientation);
    this.volume = Math.max(0, Math.min(spec.volume_m3 ?? 0, spec.shape.profile.totalVolume));
    this.tracer = new Float64Array(tracers);
    this.pendingTracer = new Float64Array(tracers);
    if (spec.tracer) for (let k = 0; k < tracers; k++) this.tracer[k] = (spec.tracer[k] ?? 0) * this.volume;
    const n = spec.gridN ?? 32;
    this.surface = new Heightfield(n, spec.shape.profile.maxRadius);
    this.rim = new RimWeir(spec.shape);
    this.updatePlane();
    const L = Math.max(COLOUR_CHANNELS, Math.min(tracers, latticeChannels | 0));
    this.cScratch = new Float64Array(L);
    this.amountScratch = new Float64Array(L);
    const inv = this.volume > 0 ? 1 / this.volume : 0;
    for (let k = 0; k < L; k++) this.cScratch[k] = k < tracers ? this.tracer[k] * inv : 0;
    this.mixing = new ContainerMixing(this.surface, spec.shape.profile, this.volume, this.cScratch, this.level, L);
    this.stirring = new ContainerStirring(this.surface);
    this.stirring.detector.setDepth(this.level);
  }

  get position(): Vec3 {
    return this.kin.position;
  }

  get orientation(): Quat {
    return this.kin.orientation;
  }

  /** Cavity-local coordinates of a world point. */
  toLocal(world: Readonly<Vec3>, out: Vec3): Vec3 {
    _v.copy(world).sub(this.kin.position);
    this.kin.orientation.unrotate(_v, out);
    out.y -= this.shape.wall;
    return out;
  }

  /** World coordinates of a cavity-local point. */
  toWorld(local: Readonly<Vec3>, out: Vec3): Vec3 {
    _v.copy(local);
    _v.y += this.shape.wall;
    this.kin.orientation.rotate(_v, out);
    return out.add(this.kin.position);
  }

  /** Recomputes up-vector, lip, capacity, free-surface plane and level when pose or volume changed. */
  updatePlane(): void {
    _v.set(0, 1, 0);
    this.kin.orientation.unrotate(_v, this.up);
    const n = this.up;
    const vol = Math.min(this.volume + this.displaced, this.shape.profile.totalVolume);
    const sameTilt = Math.abs(n.x - this.cacheUp.x) < 1e-12 && Math.abs(n.y - this.cacheUp.y) < 1e-12 && Math.abs(n.z - this.cacheUp.z) < 1e-12;
    if (!sameTilt) {
      lowestLipPoint(this.shape, n.x, n.y, n.z, this.lip);
      this.capacity = volumeUnderPlane(this.shape.profile, n.x, n.y, n.z, this.lip.s);
      this.cacheUp.copy(n);
      this.cacheVolume = Number.NaN;
    }
    if (vol !== this.cacheVolume) {
      this.planeOffset = planeForVolume(this.shape.profile, n.x, n.y, n.z, vol);
      this.level = this.shape.profile.levelFor(vol);
      this.cacheVolume = vol;
      const rs = vol > 0 ? this.shape.profile.radiusAt(this.level) : 0;
      this.surface.setRadius(rs);
      this.surface.speed = waveSpeed(rs, this.level);
      this.surface.dampingTime = sloshDampingTime(rs, this.level);
      this.stirring?.detector.setDepth(this.level);
      this.mixing?.sync(this.level);
      this.surface.limit = Math.max(0.0005, Math.min(0.02, 0.45 * Math.min(this.level, this.shape.profile.height - this.level + 0.01)));
    }
    this.boundRadius = pm.hypot(this.shape.profile.maxRadius + this.shape.wall, this.shape.profile.height * 0.5 + this.shape.wall) + 0.002;
    _v.set(0, this.shape.profile.height * 0.5, 0);
    this.toWorld(_v, this.boundCentre);
  }

  /** Drives the surface with the container's own acceleration (sloshing), seen in the local frame. */
  driveSurface(g = GRAVITY): void {
    this.kin.orientation.unrotate(this.kin.acceleration, _v);
    this.surface.setAcceleration(_v.x, _v.z, g);
  }

  /**
   * Wakes a sleeping glass: it is stepped again from this step on (anything that changes it from
   * outside the world's step — the lab's chemistry, a hand — may call it; liquid in or out does).
   */
  wake(): void {
    this.asleep = false;
    this.quietSteps = 0;
  }

  /** Adds liquid (absorbed particle): volume and tracer amounts, kicking the surface at (x, z). */
  absorb(vol: number, tracers: Float64Array, offset: number, localX: number, localZ: number, kick: number): void {
    this.wake();
    this.volume += vol;
    this.inflowTotal += vol;
    const K = this.tracer.length;
    for (let k = 0; k < K; k++) this.tracer[k] += tracers[offset + k];
    const inv = vol > 0 ? 1 / vol : 0;
    const c = this.cScratch;
    for (let k = 0; k < c.length; k++) c[k] = tracers[offset + k] * inv;
    this.mixing.inject(localX, localZ, this.level, vol, c);
    const cell = this.surface.cellAt(localX, localZ);
    this.surface.kick(cell >= 0 ? cell : this.surface.cellAt(0, 0), kick);
    this.surface.wake();
  }

  /**
   * Removes volume v (m³) leaving at local (x, z) into `out` (tracer amounts): the channels the
   * colour lattices carry (the dye, and the lab's mixing fractions when it asks for them) take
   * what the lattices hold where it leaves, the other tracers their well-mixed share.
   */
  withdraw(v: number, out: Float64Array, x = 0, z = 0): number {
    this.wake();
    const take = Math.max(0, Math.min(v, this.volume));
    const f = this.volume > 0 ? take / this.volume : 0;
    const amount = this.amountScratch;
    const L = amount.length;
    this.mixing.extract(x, z, this.level, take, amount);
    for (let k = 0; k < this.tracer.length; k++) {
      const q = k < L ? Math.max(0, Math.min(this.tracer[k], amount[k])) : this.tracer[k] * f;
      out[k] += q;
      this.tracer[k] -= q;
    }
    this.volume -= take;
    if (this.volume < 1e-15) {
      // Nothing left: hand any rounding residue of the tracers over too.
      for (let k = 0; k < this.tracer.length; k++) {
        out[k] += this.tracer[k];
        this.tracer[k] = 0;
      }
    }
    return take;
  }

  /** Mean concentration of each tracer (amount per m³) into out. */
  concentration(out: ArrayLike<number> & { [k: number]: number }): void {
    const inv = this.volume > 0 ? 1 / this.volume : 0;
    for (let k = 0; k < this.tracer.length; k++) out[k] = this.tracer[k] * inv;
  }

  /** Tilt of the axis from vertical, rad. */
  tilt(): number {
    return this.kin.orientation.tiltAngle();
  }
}
