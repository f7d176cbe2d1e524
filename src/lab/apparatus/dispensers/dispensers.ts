// The lab's dispensers as model objects: a dropper bottle, a wash bottle and the
// tap. Each knows how it releases liquid — where, how fast, how much, of what — so a drop from
// the learner's hand and a drop from a script (`drip`) are the same drop. Poses are in model
// coordinates (SI m, bench top y = 0); the input layer and the script driver set them through
// LabModel.setPose. Tracer concentrations are per m³ (dye densities, then primary fractions).

import { Quat } from '../../../liquid/math/quat';
import { Vec3 } from '../../../liquid/math/vec3';
import type { PrimaryPart } from '../../primaries';

/** A drop forms this far below a dropper's pose origin (its tip), along its axis, m: about its own size. */
export const DROP_TIP_OFFSET = 0.004;
/** A drop leaves the tip falling at this speed, m/s (it has fallen its own size by the time it is free). */
export const DROP_RELEASE_SPEED = 0.3;
/** One drop from a dropper bottle unless the bench says otherwise, m³ (0.05 mL). */
export const DEFAULT_DROP_VOLUME = 5e-8;

/** Wash bottle: the nozzle's end in the bottle's frame, m (local +y up, the nozzle points +x). */
export const WASH_NOZZLE: Readonly<{ x: number; y: number; z: number }> = { x: 0.06, y: 0.192, z: 0 };
/** Wash bottle: the squirt's direction and speed in the bottle's frame, m/s. */
export const WASH_SQUIRT_VELOCITY: Readonly<{ x: number; y: number; z: number }> = { x: 0.6, y: -0.4, z: 0 };
/** Wash bottle: squirt rate while squeezed, m³/s (8 mL/s). */
export const WASH_SQUIRT_RATE = 8e-6;

/** Tap water: what the tap and the wash bottles run (the stockroom's water, as a primary's parts). */
export const TAP_WATER: readonly PrimaryPart[] = [{ solution: 'water', concM: null, volume: 1e-6 }];
/** The bench tap's flow when on, m³/s (30 mL/s). */
export const TAP_FLOW = 30e-6;
/** The world's id of the bench tap. */
export const TAP_ID = 'faucet';

const _a = new Vec3();

/** Something the learner holds and the model poses: a dropper bottle or a wash bottle. */
abstract class PosedDispenser {
  readonly position = new Vec3();
  readonly orientation = new Quat();

  constructor(
    readonly id: string,
    /** tracer concentrations of what it releases, per m³ */
    readonly conc: Float64Array,
  ) {}

  setPose(position: Readonly<Vec3>, orientation: Readonly<Quat>): void {
    this.position.copy(position);
    this.orientation.copy(orientation).normalize();
  }
}

export class Dropper extends PosedDispenser {
  constructor(
    id: string,
    conc: Float64Array,
    /** one drop, m³ */
    readonly dropVolume: number,
  ) {
    super(id, conc);
  }

  /** Where the next drop forms: DROP_TIP_OFFSET below the tip along the dropper's axis. */
  dropPoint(out: Vec3): Vec3 {
    return this.orientation.rotate(_a.set(0, -DROP_TIP_OFFSET, 0), out).add(this.position);
  }

  /** How the drop leaves: straight down (gravity's direction) at DROP_RELEASE_SPEED. */
  dropVelocity(out: Vec3): Vec3 {
    return out.set(0, -DROP_RELEASE_SPEED, 0);
  }
}

export class WashBottle extends PosedDispenser {
  /** squeezed now */
  squeezing = false;

  /** The nozzle's end in model coordinates. */
  nozzle(out: Vec3): Vec3 {
    return this.orientation.rotate(_a.set(WASH_NOZZLE.x, WASH_NOZZLE.y, WASH_NOZZLE.z), out).add(this.position);
  }

  /** The squirt's velocity in model coordinates. */
  squirtVelocity(out: Vec3): Vec3 {
    return this.orientation.rotate(_a.set(WASH_SQUIRT_VELOCITY.x, WASH_SQUIRT_VELOCITY.y, WASH_SQUIRT_VELOCITY.z), out);
  }
}
