// One solid body in the liquid (docs/model.md, "Beyond the paper: solids in the liquid"): its
// kind and size, mass, and its rigid state in the frame of its host — the cavity frame of the
// glass that holds it (y up from the inside bottom, container.ts) or the world (host −1: falling
// or lying on the bench). Held bodies are posed by a hand (kinematic). The cells and contact
// spheres of its kind, scaled to its size. Units: SI (m, kg, s).

import * as pm from '../math/portable';
import { Quat } from '../math/quat';
import { Vec3 } from '../math/vec3';
import { inertiaPerMass, KIND_INFO, MELT_WATER_DENSITY, MOLAR_MASS, type SolidKind, solidArea, solidVolume, unitCells, unitContacts } from './kinds';

export interface SolidSpec {
  id: string;
  kind: SolidKind;
  /** edge (ice), diameter (marble, zinc) or length (stir bar), m */
  size: number;
  /** world position of its centre, m */
  position: Readonly<Vec3>;
  orientation?: Readonly<Quat>;
}

/** the numbers of one body's saved state (snapshots) */
export const BODY_STATE_LENGTH = 21;
/** a save from before the deposit of surface reactions was kept: read with no deposit */
export const BODY_STATE_LENGTH_V1 = 20;

/** numbers in a body's rest state (restInto) */
export const REST_STATE = 18;
/** the most a still body's pose may move in a step, m (and per quaternion component) */
export const REST_POSE_TOLERANCE = 1e-14;

export class SolidBody {
  readonly id: string;
  readonly kind: SolidKind;
  readonly density: number;
  readonly size0: number;
  /** current size, m (ice shrinks as it melts) */
  size: number;
  /** kg */
  mass: number;
  /** container index of the host, −1 the world */
  host = -1;
  /** posed by a hand or waiting to be dropped: kinematic, no forces */
  held = false;
  readonly position = new Vec3();
  readonly orientation = new Quat();
  readonly velocity = new Vec3();
  readonly angular = new Vec3();
  /** a held body's position at the last step (its velocity when let go) */
  readonly heldFrom = new Vec3();
  /** last step: the submerged volume (m³) and fraction, the liquid's speed relative to it (m/s) */
  submerged = 0;
  fraction = 0;
  relSpeed = 0;
  /** ice melted so far, kg */
  melted = 0;
  /** a stir bar's spin about the host's up axis, rad/s */
  spin = 0;
  /** its material taken by surface reactions so far, mol (marble dissolved, zinc corroded) */
  reacted = 0;
  /** metal plated onto its surface by a displacement (copper on zinc), kg */
  deposit = 0;
  /** its mass at size0, kg (resizeFromMass scales from it) */
  readonly mass0: number;
  /** still: its last step changed nothing, so it is not stepped until something wakes it (sleep.ts) */
  asleep = false;
  /** its state before the last step, to see whether the step changed it (REST_STATE numbers) */
  readonly restState = new Float64Array(REST_STATE);
  /** unit cells (×size) and contact spheres (×size) */
  readonly cells: Float64Array;
  readonly cellHeight: number;
  readonly contacts: Float64Array;

  constructor(spec: SolidSpec) {
    this.id = spec.id;
    this.kind = spec.kind;
    this.density = KIND_INFO[spec.kind].density;
    this.size0 = spec.size;
    this.size = spec.size;
    this.mass = this.density * solidVolume(spec.kind, spec.size);
    this.mass0 = this.mass;
    this.position.copy(spec.position);
    if (spec.orientation) this.orientation.copy(spec.orientation);
    const u = unitCells(spec.kind);
    this.cells = u.points;
    this.cellHeight = u.height;
    this.contacts = unitContacts(spec.kind);
    this.resize();
  }

  /** m³ and m² at the current size (kept by resize) */
  volume = 0;
  area = 0;

  /** the wetted surface area, m² */
  get wettedArea(): number {
    return this.area * this.fraction;
  }

  /** the isotropic moment of inertia, kg·m² (kept by resize) */
  inertia = 0;

  /** Recomputes volume, area and inertia for the current size and mass. */
  resize(): void {
    this.volume = solidVolume(this.kind, this.size);
    this.area = solidArea(this.kind, this.size);
    this.inertia = this.mass * inertiaPerMass(this.kind, this.size);
  }

  /** the body's water equivalent, m³ (ice only: its mass as liquid water) */
  get waterEquivalent(): number {
    return this.kind === 'ice' ? this.mass / MELT_WATER_DENSITY : 0;
  }

  /** whether it still exists (a melted ice cube is gone) */
  get present(): boolean {
    return this.mass > 0;
  }

  /** Sets the size from the mass (melting, dissolving): the shape kept, s = s₀·∛(m/m₀). */
  resizeFromMass(): void {
    if (!(this.mass > 0)) {
      this.mass = 0;
      this.size = 0;
    } else this.size = this.size0 * pm.cbrt(this.mass / this.mass0);
    this.resize();
  }

  /** Writes the state a step may change into out (REST_STATE numbers). */
  restInto(out: Float64Array): void {
    const p = this.position;
    const q = this.orientation;
    const v = this.velocity;
    const w = this.angular;
    out[0] = p.x;
    out[1] = p.y;
    out[2] = p.z;
    out[3] = q.x;
    out[4] = q.y;
    out[5] = q.z;
    out[6] = q.w;
    out[7] = v.x;
    out[8] = v.y;
    out[9] = v.z;
    out[10] = w.x;
    out[11] = w.y;
    out[12] = w.z;
    out[13] = this.spin;
    out[14] = this.submerged;
    out[15] = this.fraction;
    out[16] = this.mass;
    out[17] = this.host;
  }

  /**
   * Whether the step from `saved` (restInto) left the body still: no velocity, no spin, the same
   * host, mass and submerged volume to the bit, and its pose moved less than REST_POSE_TOLERANCE
   * (m, and per quaternion component). A body held at rest by its contacts under a small
   * righting moment walks its last bits of pose for ever; freezing that walk changes it by less.
   */
  stillSince(saved: Float64Array, scratch: Float64Array): boolean {
    this.restInto(scratch);
    for (let i = 0; i < 7; i++) if (!(Math.abs(saved[i] - scratch[i]) <= REST_POSE_TOLERANCE)) return false;
    for (let i = 7; i < REST_STATE; i++) if (!Object.is(saved[i], scratch[i])) return false;
    for (let i = 7; i < 14; i++) if (scratch[i] !== 0) return false;
    return true;
  }

  toArray(): number[] {
    const p = this.position;
    const q = this.orientation;
    const v = this.velocity;
    const w = this.angular;
    return [this.host, this.held ? 1 : 0, p.x, p.y, p.z, q.x, q.y, q.z, q.w, v.x, v.y, v.z, w.x, w.y, w.z, this.size, this.mass, this.melted, this.spin, this.fraction, this.deposit];
  }

  /** Restores from toArray (validated by the caller: finite, BODY_STATE_LENGTH or BODY_STATE_LENGTH_V1 long). */
  fromArray(a: readonly number[], containers: number): void {
    this.host = a[0] >= 0 && a[0] < containers ? Math.floor(a[0]) : -1;
    this.held = a[1] === 1;
    this.position.set(a[2], a[3], a[4]);
    this.orientation.set(a[5], a[6], a[7], a[8]).normalize();
    this.velocity.set(a[9], a[10], a[11]);
    this.angular.set(a[12], a[13], a[14]);
    this.size = Math.max(0, a[15]);
    this.mass = Math.max(0, a[16]);
    this.melted = Math.max(0, a[17]);
    this.spin = a[18];
    this.fraction = Math.min(1, Math.max(0, a[19]));
    this.deposit = a.length > 20 ? Math.max(0, a[20]) : 0;
    const M = MOLAR_MASS[this.kind];
    this.reacted = M ? Math.max(0, (this.mass0 - this.mass) / M) : 0;
    this.heldFrom.copy(this.position);
    this.resize();
    this.submerged = this.fraction * this.volume;
  }
}
