// Stir detection, MODEL.md §4: from the rod's position around the container axis over time,
// the vortex's direction, its vorticity ω (= 2Ω, 1/s) and its core radius a (m).
// Frame: container-local, y up, axis at the origin, the rod given by its horizontal (x, z).
// Seen from above (looking down −y), counter-clockwise is the right-handed turn about +y,
// which carries +x toward −z: the angle θ = atan2(−z, x) grows counter-clockwise. So the path
// (r, 0) → (0, −r) → (−r, 0) → (0, r) is 'ccw'. Signed ω > 0 is 'ccw'.
// Rules (the paper's): motion that keeps one direction makes a vortex of that direction; motion
// with the vortex raises |ω| toward the rod's target, motion against it lowers |ω|; motion against
// it for longer than REVERSAL_TIME destroys it and starts one the other way; with no stirring
// the core spins down through the bottom's (Ekman) boundary layer, dΩ/dt = −Ω·√(νΩ)/h
// (docs/model.md: e-folding time of order h/√(νΩ)), integrated exactly:
// Ω(t + dt)^{−1/2} = Ω(t)^{−1/2} + √ν·dt/(2h). The other relaxations are exact exponentials, so
// any dt is stable. Units: m, s, rad, 1/s.

import * as pm from '../math/portable';

/** s of continuous motion against the vortex that reverses it */
export const REVERSAL_TIME = 0.6;
/** kinematic viscosity of water, m²/s (the spin-down) */
export const SPIN_DOWN_VISCOSITY = 1.0e-6;
/** e-folding time of the liquid following the rod (spin-up and braking), s */
export const SPIN_UP_TIME = 0.5;
/** the liquid's core turns at this fraction of the rod's angular speed: ω_target = 2·c·|dθ/dt| */
export const ROD_COUPLING = 0.5;
/** |dθ/dt| below this (rad/s) is not stirring */
export const MIN_ROD_RATE = 0.5;
/** |ω| below this (1/s) is no vortex */
export const MIN_OMEGA = 0.05;
/** e-folding time of the running mean of the rod's distance from the axis, s */
export const RADIUS_MEAN_TIME = 1.0;
/** a sample gap longer than this (s) breaks the angle tracking (a pause, not a stir) */
const MAX_TRACK_DT = 0.25;
/** an angle step beyond this (rad) is a teleport or ambiguous, not a stir */
const MAX_STEP_ANGLE = (2 * Math.PI) / 3;

export type StirDirection = 'ccw' | 'cw' | null;

export interface StirDetectorOptions {
  /** the container's inner radius at the surface, m */
  radius: number;
  /** the smallest core radius, m (default 0.15·R) */
  aMin?: number;
  /** the largest |ω| allowed (1/s), e.g. maxOmegaForDepth; default unlimited */
  omegaCap?: number;
}

export class StirDetector {
  private R: number;
  private aMin: number;
  private cap: number;
  /** +1 ccw, −1 cw, 0 none */
  private dir = 0;
  private w = 0;
  private coreRadius = 0;
  private haveA = false;
  private prevAngle = 0;
  private tracking = false;
  private againstTime = 0;
  /** the rod's signed angular speed in the last update, rad/s (+ = ccw) */
  rodRate = 0;
  /** whether the last update saw the rod stirring (moving around the axis in the liquid) */
  stirring = false;
  /** the liquid's depth, m (the spin-down's Ekman layer works on this column) */
  private depth = 0.05;

  constructor(o: StirDetectorOptions) {
    this.R = Math.max(1e-6, finiteOr(o.radius, 0.03));
    this.aMin = Math.min(this.R, Math.max(0, finiteOr(o.aMin ?? 0.15 * this.R, 0.15 * this.R)));
    this.cap = o.omegaCap !== undefined && o.omegaCap >= 0 ? o.omegaCap : Number.POSITIVE_INFINITY;
    this.coreRadius = this.aMin;
  }

  /** signed vorticity ω, 1/s (+ = counter-clockwise seen from above) */
  get omega(): number {
    return this.dir * this.w;
  }

  /** the core's angular velocity Ω = ω/2, rad/s, signed */
  get Omega(): number {
    return 0.5 * this.dir * this.w;
  }

  get direction(): StirDirection {
    return this.dir > 0 ? 'ccw' : this.dir < 0 ? 'cw' : null;
  }

  /** core radius a, m, in [aMin, R] */
  get a(): number {
    return this.coreRadius;
  }

  /** the container radius changed (the level moved in a flared vessel) */
  setRadius(R: number, aMin = 0.15 * R): void {
    if (!(R > 0) || !Number.isFinite(R)) return;
    this.R = R;
    this.aMin = Math.min(R, Math.max(0, Number.isFinite(aMin) ? aMin : 0.15 * R));
    this.coreRadius = clamp(this.coreRadius, this.aMin, this.R);
  }

  /** the largest |ω| allowed, 1/s (e.g. so the dip never reaches the bottom) */
  setOmegaCap(cap: number): void {
    this.cap = cap >= 0 ? cap : Number.POSITIVE_INFINITY;
    if (this.w > this.cap) this.w = this.cap;
  }

  /** Sets the liquid's depth, m. */
  setDepth(h: number): void {
    if (Number.isFinite(h)) this.depth = Math.max(1e-3, h);
  }

  /** The spin-down's e-folding estimate h/√(νΩ) at the current Ω, s (Infinity with no vortex). */
  spinDownTime(): number {
    const W = 0.5 * this.w;
    return W > 0 ? this.depth / Math.sqrt(SPIN_DOWN_VISCOSITY * W) : Number.POSITIVE_INFINITY;
  }

  reset(): void {
    this.dir = 0;
    this.w = 0;
    this.tracking = false;
    this.againstTime = 0;
    this.haveA = false;
    this.coreRadius = this.aMin;
    this.rodRate = 0;
    this.stirring = false;
  }

  /** Advances by dt s with the rod at (rodX, rodZ) m (container-local, axis at the origin). */
  update(dt: number, rodX: number, rodZ: number, inLiquid: boolean): void {
    if (!(dt > 0) || !Number.isFinite(dt)) return;
    this.stirring = false;
    this.rodRate = 0;
    const valid = inLiquid && Number.isFinite(rodX) && Number.isFinite(rodZ);
    const r = valid ? pm.hypot(rodX, rodZ) : 0;
    // near the axis the angle is meaningless: a pass through the middle is not a turn
    const nearAxis = r < Math.max(0.05 * this.R, 1e-4);
    if (!valid || nearAxis || dt > MAX_TRACK_DT) {
      this.tracking = valid && !nearAxis;
      if (this.tracking) this.prevAngle = pm.atan2(-rodZ, rodX);
      this.spinDown(dt);
      return;
    }
    const angle = pm.atan2(-rodZ, rodX);
    if (!this.tracking) {
      this.tracking = true;
      this.prevAngle = angle;
      this.spinDown(dt);
      return;
    }
    let dTheta = angle - this.prevAngle;
    if (dTheta > Math.PI) dTheta -= 2 * Math.PI;
    else if (dTheta < -Math.PI) dTheta += 2 * Math.PI;
    this.prevAngle = angle;
    if (Math.abs(dTheta) > MAX_STEP_ANGLE) {
      this.spinDown(dt);
      return;
    }
    const rate = dTheta / dt;
    this.rodRate = rate;
    if (Math.abs(rate) < MIN_ROD_RATE) {
      this.spinDown(dt);
      return;
    }
    this.stirring = true;
    this.trackRadius(dt, r);
    const s = rate > 0 ? 1 : -1;
    const target = Math.min(this.cap, 2 * ROD_COUPLING * Math.abs(rate));
    const follow = 1 - pm.exp(-dt / SPIN_UP_TIME);
    if (this.dir === 0) {
      this.dir = s;
      this.w += (target - this.w) * follow;
    } else if (s === this.dir) {
      this.againstTime = 0;
      if (target > this.w) this.w += (target - this.w) * follow;
      else this.ekman(dt);
    } else {
      this.againstTime += dt;
      // braking: the liquid relaxes toward the rod's (opposite) motion, but keeps its direction
      this.w = Math.max(0, this.w + (-target - this.w) * follow);
      if (this.againstTime > REVERSAL_TIME) {
        this.dir = s;
        this.w = 0;
        this.againstTime = 0;
      }
    }
    if (this.w > this.cap) this.w = this.cap;
  }

  /**
   * A magnetic stir bar drives the liquid: |ω| relaxes toward |target| (1/s, signed:
   * + ccw) with SPIN_UP_TIME, the core radius is the bar's half length `a` (m); a vortex turning
   * the other way is braked first, then reversed.
   */
  drive(dt: number, target: number, a: number): void {
    if (!(dt > 0) || !Number.isFinite(dt) || !Number.isFinite(target) || target === 0) return;
    this.tracking = false;
    this.againstTime = 0;
    this.rodRate = 0;
    this.stirring = true;
    if (Number.isFinite(a) && a > 0) {
      this.coreRadius = clamp(a, this.aMin, this.R);
      this.haveA = true;
    }
    const s = target > 0 ? 1 : -1;
    const goal = Math.min(this.cap, Math.abs(target));
    const follow = 1 - pm.exp(-dt / SPIN_UP_TIME);
    if (this.dir === 0) this.dir = s;
    if (s === this.dir) this.w += (goal - this.w) * follow;
    else {
      this.w = Math.max(0, this.w + (-goal - this.w) * follow);
      if (this.w === 0) this.dir = s;
    }
    if (this.w > this.cap) this.w = this.cap;
  }

  /** The bottom boundary layer's spin-down over dt, exact for dΩ/dt = −Ω^{3/2}·√ν/h. */
  private ekman(dt: number): void {
    const W = 0.5 * this.w;
    if (!(W > 0)) return;
    const x = 1 / Math.sqrt(W) + (Math.sqrt(SPIN_DOWN_VISCOSITY) * dt) / (2 * this.depth);
    this.w = 2 / (x * x);
  }

  private spinDown(dt: number): void {
    this.againstTime = 0;
    this.ekman(dt);
    if (this.w < MIN_OMEGA) {
      this.w = 0;
      this.dir = 0;
    }
  }

  private trackRadius(dt: number, r: number): void {
    const rr = clamp(r, this.aMin, this.R);
    if (!this.haveA) {
      this.coreRadius = rr;
      this.haveA = true;
      return;
    }
    this.coreRadius += (rr - this.coreRadius) * (1 - pm.exp(-dt / RADIUS_MEAN_TIME));
  }
}

function finiteOr(v: number, fallback: number): number {
  return Number.isFinite(v) ? v : fallback;
}

function clamp(v: number, lo: number, hi: number): number {
  return Math.min(hi, Math.max(lo, v));
}
