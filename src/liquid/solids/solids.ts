// The solid bodies in the liquid, stepped by the LiquidWorld (docs/model.md, "Beyond the paper:
// solids in the liquid"): buoyancy from the volume cells under the free surface plus the
// heightfield (Archimedes' force and its righting moment), implicit Stokes + Newton drag toward
// the liquid's own velocity (the vortex, the pour's surface current), added mass, the heave's
// wave-radiation damping, contact with the glass's inner profile and the bench, leaving a glass
// over its rim and landing in another, the splash ring, the stir bar turned by its hot plate's
// stirrer, and ice melting into the glass as water of the same mass. The submerged volumes are
// what the world adds to each glass's displaced volume. Deterministic: portable math, fixed
// sub-steps, no allocation per step. Units: SI (m, kg, s, °C).

import type { Container } from '../container';
import * as pm from '../math/portable';
import { Quat } from '../math/quat';
import { Vec3 } from '../math/vec3';
import { rankineVelocity } from '../vortex/rankine';
import { REST_STATE, SolidBody, type SolidSpec } from './body';
import { resolveContacts } from './contact';
import { ADDED_MASS, newtonCoefficient, stokesCoefficient } from './drag';
import { dragSize, LIQUID_DENSITY, LIQUID_VISCOSITY, MELT_WATER_DENSITY, MOLAR_MASS, type SolidKind } from './kinds';
import { LATENT_HEAT, meltMass } from './melt';

/** sub-steps per world step */
export const SOLID_SUBSTEPS = 2;
/** the heave's (and rocking's) damping ratio while a body is in the surface: energy radiated as waves */
export const HEAVE_DAMPING = 0.3;
/** a stir bar spins up to its plate's speed with this e-folding time, s */
export const BAR_SPIN_UP = 0.3;
/** on the bench, a body slower than this (m/s) and touching it is at rest, m/s */
const BENCH_REST_SPEED = 0.05;
/** in a glass, a body pressed onto its bottom or wall in still liquid and slower than this is at rest, m/s */
const GLASS_REST_SPEED = 0.02;
/** the magnet holds the bar over the plate's centre: a spring of this angular frequency, rad/s */
const BAR_CENTRING = 6;
/** the liquid's core turns at this fraction of the bar's angular speed (the rod's coupling) */
export const BAR_COUPLING = 0.5;
/** ice smaller than this (kg) has melted away */
const MIN_ICE_MASS = 1e-7;
/** splash: the heightfield kick per (m³ of submerged volume × m/s of entry speed), like an absorbed particle's */
const SPLASH_KICK = 0.5;
/** speeds are clamped to this, m/s (no input can make a body absurd) */
const MAX_SPEED = 20;
const MAX_SPIN = 300;

/** What the system asks of the lab: the temperature of a glass's liquid, and where melting's heat goes. */
export interface SolidsHeat {
  /** °C of container `index`'s liquid */
  temperature(index: number): number;
  /** the melt took `joules` from container `index`'s liquid */
  take?(index: number, joules: number): void;
}

const _g = new Vec3();
const _up = new Vec3();
const _p = new Vec3();
const _f = new Vec3();
const _tq = new Vec3();
const _ul = new Vec3();
const _w = new Vec3();
const _q = new Quat();
const _q2 = new Quat();
const _uv = new Float64Array(2);
const _rest = new Float64Array(REST_STATE);

export class SolidSystem {
  readonly bodies: SolidBody[] = [];
  /** tracer concentrations (per m³) of the water melt gives (the bench's water primary) */
  meltConc: Float64Array;
  /** the room's temperature, °C, when no heat model is attached */
  roomTemperature = 20;
  heat: SolidsHeat | null = null;
  /** per container: the stir bar's target ω (1/s) and core radius a (m) this step, 0: none */
  readonly barOmega: Float64Array;
  readonly barA: Float64Array;
  /** per container: Σ submerged volume, m³ */
  readonly displaced: Float64Array;
  /** the stirrers: the hot plate under each container (index) runs at this many rpm (0 off) */
  readonly stirrerRpm: Float64Array;
  private melts: Float64Array;

  constructor(
    private readonly containers: readonly Container[],
    tracers: number,
    private readonly gravity: number,
  ) {
    this.meltConc = new Float64Array(tracers);
    this.melts = new Float64Array(tracers);
    this.barOmega = new Float64Array(0);
    this.barA = new Float64Array(0);
    this.displaced = new Float64Array(0);
    this.stirrerRpm = new Float64Array(0);
  }

  /** Resizes the per-container arrays when a container was added. */
  private fit(): void {
    const n = this.containers.length;
    if (this.displaced.length === n) return;
    const grow = (a: Float64Array) => {
      const b = new Float64Array(n);
      b.set(a.subarray(0, Math.min(n, a.length)));
      return b;
    };
    (this as { barOmega: Float64Array }).barOmega = grow(this.barOmega);
    (this as { barA: Float64Array }).barA = grow(this.barA);
    (this as { displaced: Float64Array }).displaced = grow(this.displaced);
    (this as { stirrerRpm: Float64Array }).stirrerRpm = grow(this.stirrerRpm);
  }

  add(spec: SolidSpec): SolidBody {
    if (this.bodies.some((b) => b.id === spec.id)) throw new Error(`duplicate solid id ${JSON.stringify(spec.id)}`);
    const b = new SolidBody(spec);
    this.bodies.push(b);
    this.fit();
    this.adopt(b);
    return b;
  }

  body(id: string): SolidBody | undefined {
    return this.bodies.find((b) => b.id === id);
  }

  /** Σ water equivalent of the ice, m³ (counted in the world's liquid totals) */
  waterEquivalent(): number {
    let s = 0;
    for (const b of this.bodies) s += b.waterEquivalent;
    return s;
  }

  /** The body's pose in the world into p and q. */
  worldPose(b: SolidBody, p: Vec3, q: Quat): void {
    if (b.host < 0) {
      p.copy(b.position);
      q.copy(b.orientation);
      return;
    }
    const c = this.containers[b.host];
    c.toWorld(b.position, p);
    q.multiplyQuats(c.orientation, b.orientation);
  }

  /** Holds a body in a hand at world pose (p, q): kinematic; each step takes its velocity from the move. */
  hold(b: SolidBody, p: Readonly<Vec3>, q: Readonly<Quat>): void {
    b.asleep = false;
    this.toWorldFrame(b);
    if (!b.held) {
      b.velocity.set(0, 0, 0);
      b.heldFrom.copy(p);
    }
    b.held = true;
    b.position.copy(p);
    b.orientation.copy(q).normalize();
    b.angular.set(0, 0, 0);
  }

  /** Lets go of a held body: it falls with the velocity it was moving at. */
  release(b: SolidBody): void {
    b.asleep = false;
    b.held = false;
    this.adopt(b);
  }

  /** Puts a body just over glass `ci`'s mouth and lets it fall in. */
  dropInto(b: SolidBody, ci: number): void {
    const c = this.containers[ci];
    b.asleep = false;
    c.wake();
    this.toWorldFrame(b);
    b.held = false;
    _p.set(0, c.shape.profile.height + 0.015 + 0.5 * b.size, 0);
    c.toWorld(_p, b.position);
    // a slight tip, so a cube lands on an edge and rights itself
    b.orientation.setAxisAngle(_p.set(1, 0, 0.5), 0.3);
    b.velocity.set(0, 0, 0);
    b.angular.set(0, 0, 0);
    this.adopt(b);
  }

  /**
   * One world step: every body in SOLID_SUBSTEPS sub-steps, then the displaced volumes. With
   * `sleep`, a body whose step changed nothing sleeps (sleep.ts) until its glass wakes, a glass
   * moves (`moved`: it may have come over a body on the bench), its stirrer runs, or a hand, a
   * drop or a reaction takes it. Returns the sub-steps taken.
   */
  step(dt: number, moved = true, sleep = false): number {
    this.fit();
    this.barOmega.fill(0);
    this.barA.fill(0);
    const h = dt / SOLID_SUBSTEPS;
    let subs = 0;
    for (const b of this.bodies) {
      if (b.held) {
        b.asleep = false;
        b.velocity.copy(b.position).sub(b.heldFrom).scale(1 / dt);
        clampLength(b.velocity, 3);
        b.heldFrom.copy(b.position);
        continue;
      }
      if (!b.present) continue;
      if (b.asleep) {
        const hosted = b.host >= 0;
        if (sleep && !(hosted ? !this.containers[b.host].asleep || this.stirrerRpm[b.host] !== 0 : moved)) continue;
        b.asleep = false;
      }
      if (sleep) b.restInto(b.restState);
      subs += SOLID_SUBSTEPS;
      for (let k = 0; k < SOLID_SUBSTEPS; k++) this.stepBody(b, h);
      if (b.kind === 'ice' && b.host >= 0) this.melt(b, dt);
      if (b.kind === 'stir-bar' && b.host >= 0 && Math.abs(b.spin) > 0.1 && b.fraction > 0) {
        const omega = 2 * BAR_COUPLING * b.spin;
        if (Math.abs(omega) > Math.abs(this.barOmega[b.host])) {
          this.barOmega[b.host] = omega;
          this.barA[b.host] = 0.5 * b.size;
        }
      }
      if (sleep) {
        // ice in a glass melts as the lab's heat model warms the liquid, which the world does not see: it never sleeps
        b.asleep = !(b.kind === 'ice' && b.host >= 0) && b.stillSince(b.restState, _rest);
        if (!b.asleep && b.host >= 0) this.containers[b.host].wake();
      }
    }
    this.displaced.fill(0);
    for (const b of this.bodies) if (b.present && !b.held && b.host >= 0) this.displaced[b.host] += b.submerged;
    return subs;
  }

  /** Whether every body in container ci's cavity sleeps (none moves there). */
  stillIn(ci: number): boolean {
    for (const b of this.bodies) if (b.host === ci && b.present && !b.held && !b.asleep) return false;
    return true;
  }

  /** Wakes every body (a restored world, sleeping turned off). */
  wakeAll(): void {
    for (const b of this.bodies) b.asleep = false;
  }

  private stepBody(b: SolidBody, dt: number): void {
    const g = this.gravity;
    const host = b.host >= 0 ? this.containers[b.host] : null;
    // effective gravity in the host's frame: g − a_glass, seen from the glass
    if (host) {
      _w.set(-host.kin.acceleration.x, -g - host.kin.acceleration.y, -host.kin.acceleration.z);
      host.orientation.unrotate(_w, _g);
      _up.copy(host.up);
    } else {
      _g.set(0, -g, 0);
      _up.set(0, 1, 0);
    }
    const gMag = Math.max(1e-6, _g.length());
    const m = b.mass;
    const s = b.size;
    // buoyancy: each cell's submerged fraction under the plane and the heightfield
    const wasIn = b.fraction > 0;
    let sub = 0;
    _f.set(0, 0, 0);
    _tq.set(0, 0, 0);
    const n3 = b.cells.length / 3;
    const vc = b.volume / n3;
    if (host && host.volume > 0) {
      const surf = host.surface;
      const dz = b.cellHeight * s;
      // the body's rotation as a matrix, once (the cells are many)
      const { x: qx, y: qy, z: qz, w: qw } = b.orientation;
      const m00 = 1 - 2 * (qy * qy + qz * qz);
      const m01 = 2 * (qx * qy - qz * qw);
      const m02 = 2 * (qx * qz + qy * qw);
      const m10 = 2 * (qx * qy + qz * qw);
      const m11 = 1 - 2 * (qx * qx + qz * qz);
      const m12 = 2 * (qy * qz - qx * qw);
      const m20 = 2 * (qx * qz - qy * qw);
      const m21 = 2 * (qy * qz + qx * qw);
      const m22 = 1 - 2 * (qx * qx + qy * qy);
      const px = b.position.x;
      const py = b.position.y;
      const pz = b.position.z;
      const s0 = host.planeOffset - (_up.x * px + _up.y * py + _up.z * pz);
      const gx = _g.x;
      const gy = _g.y;
      const gz = _g.z;
      const cells = b.cells;
      const heights = surf.heights;
      let fX = 0;
      let fY = 0;
      let fZ = 0;
      let tX = 0;
      let tY = 0;
      let tZ = 0;
      for (let i = 0; i < cells.length; i += 3) {
        const cx = cells[i] * s;
        const cy = cells[i + 1] * s;
        const cz = cells[i + 2] * s;
        const rx = m00 * cx + m01 * cy + m02 * cz;
        const ry = m10 * cx + m11 * cy + m12 * cz;
        const rz = m20 * cx + m21 * cy + m22 * cz;
        const cell = surf.cellAt(px + rx, pz + rz);
        const depth = s0 - (_up.x * rx + _up.y * ry + _up.z * rz) + (cell >= 0 ? heights[cell] : 0);
        const fi = Math.min(1, Math.max(0, depth / dz + 0.5));
        if (fi <= 0) continue;
        sub += fi * vc;
        // F_i = −ρ f_i V_c g_eff, at r_i
        const k = -LIQUID_DENSITY * fi * vc;
        const fx = k * gx;
        const fy = k * gy;
        const fz = k * gz;
        fX += fx;
        fY += fy;
        fZ += fz;
        tX += ry * fz - rz * fy;
        tY += rz * fx - rx * fz;
        tZ += rx * fy - ry * fx;
      }
      _f.set(fX, fY, fZ);
      _tq.set(tX, tY, tZ);
    }
    // (a body wholly under reads exactly 1, not 1 − ε from the sum of its cells)
    const raw = sub / Math.max(b.volume, 1e-18);
    const phi = raw > 1 - 1e-9 ? 1 : raw;
    b.submerged = sub;
    b.fraction = phi;
    const mEff = m + ADDED_MASS * LIQUID_DENSITY * sub;
    const I = Math.max(b.inertia, 1e-18);
    // the liquid's velocity here: the vortex, and the pour's current toward the lip
    _ul.set(0, 0, 0);
    if (host && phi > 0) {
      const det = host.stirring.detector;
      if (det.omega !== 0) {
        rankineVelocity(b.position.x, b.position.z, det.Omega, det.a, _uv);
        _ul.x = _uv[0];
        _ul.z = _uv[1];
      }
      if (host.outflowRate > 0 && phi < 1) {
        const u = Math.min(0.5, Math.sqrt(g * Math.max(0, host.head)));
        _ul.x += u * pm.cos(host.lip.phi);
        _ul.z += u * pm.sin(host.lip.phi);
      }
    }
    // drag toward the liquid's velocity, implicit
    const d = dragSize(b.kind, s);
    _w.copy(b.velocity).sub(_ul);
    const rel = _w.length();
    b.relSpeed = rel;
    const k = phi * (stokesCoefficient(d, LIQUID_VISCOSITY) + newtonCoefficient(d) * rel);
    const kdt = (k * dt) / mEff;
    const ax = (m * _g.x + _f.x) / mEff;
    const ay = (m * _g.y + _f.y) / mEff;
    const az = (m * _g.z + _f.z) / mEff;
    const v = b.velocity;
    v.set((v.x + ax * dt + kdt * _ul.x) / (1 + kdt), (v.y + ay * dt + kdt * _ul.y) / (1 + kdt), (v.z + az * dt + kdt * _ul.z) / (1 + kdt));
    // the heave's wave radiation while in the surface
    let cr = 0;
    if (phi > 1e-6 && phi < 1) {
      const wp = b.volume / Math.max(s, 1e-9);
      const kh = LIQUID_DENSITY * gMag * wp;
      const ch = 2 * HEAVE_DAMPING * Math.sqrt(kh * mEff);
      const n = -1 / gMag;
      const ux = _g.x * n;
      const uy = _g.y * n;
      const uz = _g.z * n;
      const vn = v.x * ux + v.y * uy + v.z * uz;
      const dv = vn / (1 + (ch * dt) / mEff) - vn;
      v.x += dv * ux;
      v.y += dv * uy;
      v.z += dv * uz;
      cr = 2 * HEAVE_DAMPING * Math.sqrt(((kh * s * s) / 12) * I);
    }
    clampLength(v, MAX_SPEED);
    // rotation: the righting moment, rotational drag
    const wv = b.angular;
    const wl = wv.length();
    const kr = phi * (Math.PI * LIQUID_VISCOSITY * d * d * d + 0.02 * LIQUID_DENSITY * d * d * d * d * d * wl) + cr;
    const krdt = (kr * dt) / I;
    wv.set((wv.x + (_tq.x * dt) / I) / (1 + krdt), (wv.y + (_tq.y * dt) / I) / (1 + krdt), (wv.z + (_tq.z * dt) / I) / (1 + krdt));
    // a stir bar on a running stirrer: spun about the glass's axis and held over its centre
    if (b.kind === 'stir-bar') this.driveBar(b, host, dt);
    clampLength(wv, MAX_SPIN);
    // integrate
    b.position.addScaled(v, dt);
    integrateOrientation(b.orientation, wv, dt);
    // contact
    if (host) {
      // at rest on a glass's bottom or wall: pressed onto it (its weight beats its buoyancy), slow, in
      // still liquid (no vortex, no pour current) and not a spinning stir bar — held, as on the bench
      const pressed = (ax * _g.x + ay * _g.y + az * _g.z) / gMag > 0.3 * gMag;
      const still = _ul.x * _ul.x + _ul.z * _ul.z < 1e-6 && !(b.kind === 'stir-bar' && Math.abs(b.spin) > 0.1);
      if (resolveContacts(b, host.shape.profile, mEff) && pressed && still && b.velocity.length() < GLASS_REST_SPEED) {
        b.velocity.set(0, 0, 0);
        b.angular.set(0, 0, 0);
      }
    } else if (resolveContacts(b, null, mEff) && b.velocity.length() < BENCH_REST_SPEED) {
      // at rest on the bench: the corner-by-corner contacts would make a cube creep (docs/model.md)
      b.velocity.set(0, 0, 0);
      b.angular.set(0, 0, 0);
    }
    // the splash ring as it enters the liquid
    if (host && !wasIn && b.fraction > 0 && b.submerged > 0) this.splash(host, b);
    if (host) this.maybeLeave(b);
    else this.adopt(b);
    if (!(b.position.isFinite() && b.velocity.isFinite() && b.angular.isFinite())) {
      // never reached by valid input: a NaN must not spread; the body stops where it was put
      b.position.set(0, 0.5 * s, 0);
      b.velocity.set(0, 0, 0);
      b.angular.set(0, 0, 0);
      b.orientation.identity();
    }
  }

  private driveBar(b: SolidBody, host: Container | null, dt: number): void {
    const rpm = host ? this.stirrerRpm[b.host] : 0;
    const target = (2 * Math.PI * rpm) / 60;
    const onBottom = host !== null && b.position.y < 0.6 * b.size;
    const goal = onBottom ? target : 0;
    b.spin += (goal - b.spin) * (1 - pm.exp(-dt / BAR_SPIN_UP));
    if (!onBottom || Math.abs(b.spin) < 0.1) return;
    // spin about the glass's axis (its y), the magnet pulling the bar's centre over the plate's
    const w = b.angular;
    w.y = b.spin;
    const k = BAR_CENTRING * BAR_CENTRING * dt;
    b.velocity.x += -k * b.position.x - 2 * BAR_CENTRING * dt * b.velocity.x;
    b.velocity.z += -k * b.position.z - 2 * BAR_CENTRING * dt * b.velocity.z;
  }

  /** The heightfield kicked on a ring round the body where it went in. */
  private splash(c: Container, b: SolidBody): void {
    c.orientation.rotate(b.velocity, _w);
    const vy = Math.min(3, Math.max(0, -_w.y));
    if (!(vy > 0.05)) return;
    const g = c.surface;
    const r0 = 0.5 * b.size;
    const r1 = b.size + g.cell;
    let n = 0;
    for (let pass = 0; pass < 2; pass++) {
      const dz = pass === 0 ? 0 : (SPLASH_KICK * b.submerged * vy) / (g.cell * g.cell * n);
      for (let iz = 0; iz < g.nz; iz++) {
        const dzz = g.zs[iz] - b.position.z;
        if (Math.abs(dzz) > r1) continue;
        for (let ix = 0; ix < g.nx; ix++) {
          const dx = g.xs[ix] - b.position.x;
          const rr = Math.sqrt(dx * dx + dzz * dzz);
          const i = ix + g.nx * iz;
          if (rr < r0 || rr > r1 || !g.mask[i]) continue;
          if (pass === 0) n++;
          else g.kick(i, -dz);
        }
      }
      if (n === 0) return;
    }
    g.wake();
  }

  /** Ice in a glass melts into it (melt.ts): water of the same mass, the water primary's tracers. */
  private melt(b: SolidBody, dt: number): void {
    const c = this.containers[b.host];
    if (!(b.fraction > 0) || !(c.volume > 0)) return;
    const T = this.heat ? this.heat.temperature(b.host) : this.roomTemperature;
    let dm = meltMass(b.mass, b.wettedArea, T, b.relSpeed, dt);
    if (b.mass - dm < MIN_ICE_MASS) dm = b.mass;
    if (!(dm > 0)) return;
    // the melt first, from the body's own account, so that the sum stays exact
    const before = b.mass;
    b.mass = dm >= before ? 0 : before - dm;
    const taken = before - b.mass;
    b.melted += taken;
    b.resizeFromMass();
    const vol = taken / MELT_WATER_DENSITY;
    const K = this.melts.length;
    for (let k = 0; k < K; k++) this.melts[k] = this.meltConc[k] * vol;
    c.absorb(vol, this.melts, 0, b.position.x, b.position.z, 0);
    c.updatePlane();
    this.heat?.take?.(b.host, taken * LATENT_HEAT);
  }

  /** Out of its glass: above the rim outside its mouth, or well above the mouth; then in the world's frame. */
  private maybeLeave(b: SolidBody): void {
    const c = this.containers[b.host];
    const H = c.shape.profile.height;
    const p = b.position;
    const rho = Math.sqrt(p.x * p.x + p.z * p.z);
    const out = (p.y > H && rho > c.shape.profile.radiusAt(H)) || p.y > H + b.size || p.y < -b.size;
    if (out) this.toWorldFrame(b);
  }

  /** Moves a body's state from its glass's frame into the world's. */
  private toWorldFrame(b: SolidBody): void {
    if (b.host < 0) return;
    const c = this.containers[b.host];
    c.wake();
    c.toWorld(b.position, _p);
    b.position.copy(_p);
    _q.multiplyQuats(c.orientation, b.orientation);
    b.orientation.copy(_q).normalize();
    c.orientation.rotate(b.velocity, _w);
    b.velocity.copy(_w).add(c.kin.velocity);
    c.orientation.rotate(b.angular, _w);
    b.angular.copy(_w);
    b.host = -1;
    b.fraction = 0;
    b.submerged = 0;
  }

  /** A body in the world whose centre is inside a glass's cavity (below its rim) becomes that glass's. */
  private adopt(b: SolidBody): void {
    if (b.host >= 0 || b.held) return;
    for (let ci = 0; ci < this.containers.length; ci++) {
      const c = this.containers[ci];
      c.toLocal(b.position, _p);
      const H = c.shape.profile.height;
      if (!(_p.y > -0.25 * b.size && _p.y < H)) continue;
      const R = c.shape.profile.radiusAt(Math.max(0, _p.y));
      if (_p.x * _p.x + _p.z * _p.z >= R * R) continue;
      b.position.copy(_p);
      _q2.copy(c.orientation).conjugate();
      _q.multiplyQuats(_q2, b.orientation);
      b.orientation.copy(_q).normalize();
      _w.copy(b.velocity).sub(c.kin.velocity);
      c.orientation.unrotate(_w, b.velocity);
      c.orientation.unrotate(b.angular, _w);
      b.angular.copy(_w);
      b.host = ci;
      c.wake();
      return;
    }
  }

  /**
   * The wetted area (m²) of the bodies of `kind` in container `host`'s liquid: the surface a
   * reaction works on (src/chem/kinetics/surface.ts). Allocation-free.
   */
  wettedArea(host: number, kind: SolidKind): number {
    let a = 0;
    for (const b of this.bodies) if (b.host === host && b.kind === kind && b.present && !b.held) a += b.wettedArea;
    return a;
  }

  /** The material (mol) of the wetted bodies of `kind` in container `host` (MOLAR_MASS). */
  wettedMol(host: number, kind: SolidKind): number {
    const M = MOLAR_MASS[kind];
    if (!M) return 0;
    let n = 0;
    for (const b of this.bodies) if (b.host === host && b.kind === kind && b.present && !b.held && b.fraction > 0) n += b.mass / M;
    return n;
  }

  /**
   * A surface reaction took `mol` of the material of the wetted `kind` bodies in container `host`,
   * shared by wetted area (none wetted: nothing taken), and plated `depositKgPerMol`·mol of metal
   * onto them. Each body shrinks with its mass (the shape kept). Returns the mol taken — `mol`,
   * unless the bodies had less.
   */
  consume(host: number, kind: SolidKind, mol: number, depositKgPerMol = 0): number {
    const M = MOLAR_MASS[kind];
    const A = this.wettedArea(host, kind);
    if (!M || !(A > 0) || !(mol > 0)) return 0;
    let taken = 0;
    for (const b of this.bodies) {
      if (b.host !== host || b.kind !== kind || !b.present || b.held || !(b.wettedArea > 0)) continue;
      const want = (mol * b.wettedArea) / A;
      const n = Math.min(want, b.mass / M);
      if (n > 0) {
        b.asleep = false;
        this.containers[host].wake();
      }
      b.mass = n * M >= b.mass ? 0 : b.mass - n * M;
      b.reacted += n;
      b.deposit += n * depositKgPerMol;
      b.resizeFromMass();
      taken += n;
    }
    return taken;
  }

  /** Restores the bodies' saved states (snapshot.ts has checked ids and lengths); bodies not named keep theirs. */
  restore(saved: readonly { id: string; state: readonly number[] }[]): void {
    this.fit();
    this.wakeAll();
    for (const s of saved) this.body(s.id)?.fromArray(s.state, this.containers.length);
    this.displaced.fill(0);
    for (const b of this.bodies) if (b.present && !b.held && b.host >= 0) this.displaced[b.host] += b.submerged;
    this.stirrerRpm.fill(0);
  }

  /** Non-finite numbers in the bodies' state. */
  nanCount(): number {
    let n = 0;
    for (const b of this.bodies) for (const v of b.toArray()) if (!Number.isFinite(v)) n++;
    return n;
  }
}

function clampLength(v: Vec3, max: number): void {
  const l = v.length();
  if (!(l <= max)) {
    if (!Number.isFinite(l)) v.set(0, 0, 0);
    else v.scale(max / l);
  }
}

/** q ← q + ½·(ω, 0)·q·dt, normalised (ω in the host frame). */
function integrateOrientation(q: Quat, w: Readonly<Vec3>, dt: number): void {
  const h = 0.5 * dt;
  const { x, y, z, w: qw } = q;
  q.set(x + h * (w.x * qw + w.y * z - w.z * y), y + h * (w.y * qw + w.z * x - w.x * z), z + h * (w.z * qw + w.x * y - w.y * x), qw - h * (w.x * x + w.y * y + w.z * z)).normalize();
}
