// compileExperiment: the normalised experiment → one PoseTrack per object and the timed
// events (drops, faucet). Actions are taken in order of start time; each starts from the pose
// its object has at that time on the track built so far. The durations are in timing.ts.
//
// Frames (see the lead's conventions): a container's pose position is the centre of its outer
// base; its cavity frame is the container frame shifted up by `shape.wall`. The lip at local
// azimuth φ is the cavity point (r_lip cos φ, lipHeight(φ), r_lip sin φ). A rod's and a
// dropper's pose position is the bottom tip; their axis is local +y.
//
// Stir direction. Seen from above (looking down −y, +x to the right) the screen's up is −z,
// so a point (x, z) appears at (x, −z) and counter-clockwise on screen is the angle
// θ = atan2(−z, x) increasing. That is a positive rotation about +y (right-hand rule), and it
// makes the usual azimuth φ = atan2(z, x) decrease. So ccw: dθ/dt > 0, dφ/dt < 0, ω_y > 0;
// cw the opposite. The world's stir detector uses the same θ.

import * as pm from '../liquid/math/portable';
import { lipHeight, type ContainerShape } from '../liquid/geometry/shape';
import { Quat, tiltQuat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { ActionSpec, ContainerSpec, Experiment } from './model';
import { CircleSegment, EaseSegment, KeyframeSegment, PoseTrack, ShakeSegment } from './tracks';
import { PIPETTE_CARRY_S, PIPETTE_DIP_S, DRIP_CARRY_S, DRIP_SETTLE_S, STOPCOCK_STEP_S, POUR_CARRY_S, POUR_TILT_S, STIR_CARRY_S, STIR_DIP_S, STIR_RAMP_S, INVERT_S } from './timing';

export type TimedEvent =
  | {
      /** s */
      t: number;
      kind: 'drop';
      dropper: string;
      into: string;
      /** m³ */
      volume: number;
      /** where the drop leaves the dropper's tip, m */
      position: Vec3;
    }
  | {
      t: number;
      kind: 'faucet';
      on: boolean;
      /** m³/s while on */
      flow: number;
    }
  | {
      t: number;
      kind: 'suction';
      /** the pipette's container id */
      pipette: string;
      mode: 'hold' | 'draw' | 'to-mark' | 'release';
    }
  | {
      t: number;
      kind: 'stopcock';
      /** the burette's container id */
      burette: string;
      /** 0 closed … 1 fully open */
      open: number;
    }
  | {
      t: number;
      kind: 'probe';
      /** the meter's or thermometer's id */
      meter: string;
      /** the glass, or null: back in its holder */
      in: string | null;
      /** the tip's offset from the axis and height above the inside bottom, m */
      x: number;
      h: number;
    }
  | { t: number; kind: 'calibrate'; meter: string; buffer: number }
  | { t: number; kind: 'dip'; strip: string; in: string }
  | { t: number; kind: 'invert'; container: string }
  /** a delivery tube from `from` into `into` (null: taken out) */
  | { t: number; kind: 'gas-tube'; from: string; into: string | null }
  /** a solid dropped into a glass; a plate's stirrer set */
  | { t: number; kind: 'drop-solid'; solid: string; into: string }
  | { t: number; kind: 'stirrer'; plate: string; rpm: number }
  /** a plate's heater set (null: off) */
  | { t: number; kind: 'hotplate'; plate: string; set: number | null };

export interface CompiledExperiment {
  tracks: Map<string, PoseTrack>;
  /** sorted by time */
  events: TimedEvent[];
  untilS: number;
}

/** Pour: the lip ends this far above the receiving container's rim, m. */
export const POUR_LIP_CLEARANCE = 0.02;
/** Pour: the lip ends this fraction of the receiver's rim radius inside its near rim. */
export const POUR_LIP_INSET = 0.5;
/** Keyframes in each pour and tilt arc (intermediate ones, plus the two ends). */
export const ARC_FRAMES = 12;
/** Stir: the rod's tip goes to this height above the inside bottom when no depth is given, m. */
export const STIR_TIP_ABOVE_BOTTOM = 0.01;
/** Drip: the dropper's tip sits this far above the receiver's rim, m. */
export const DRIP_TIP_ABOVE_RIM = 0.03;
/** A pouring glass keeps at least this far above the bench, m. */
const BENCH_MARGIN = 0.002;
/** Rods and droppers travel this far above a rim when they carry over it, m. */
const CARRY_CLEARANCE = 0.02;

const UP = new Vec3(0, 1, 0);

export function compileExperiment(exp: Experiment): CompiledExperiment {
  const tracks = new Map<string, PoseTrack>();
  const containers = new Map<string, ContainerSpec>();
  for (const c of exp.containers) {
    tracks.set(c.id, new PoseTrack(c.pose.position, c.pose.quaternion));
    containers.set(c.id, c);
  }
  for (const d of exp.droppers) tracks.set(d.id, new PoseTrack(d.pose.position, d.pose.quaternion));
  for (const r of exp.rods) tracks.set(r.id, new PoseTrack(r.pose.position, r.pose.quaternion));
  const rodRadius = new Map(exp.rods.map((r) => [r.id, r.radius]));
  const dropVolume = new Map(exp.droppers.map((d) => [d.id, d.dropVolume]));
  const track = (id: string) => {
    const t = tracks.get(id);
    if (!t) throw new Error(`unknown object ${JSON.stringify(id)}`);
    return t;
  };
  const shapeOf = (id: string) => {
    const c = containers.get(id);
    if (!c) throw new Error(`unknown container ${JSON.stringify(id)}`);
    return c.shape;
  };

  const events: TimedEvent[] = [];
  const stopcocks = new Map<string, number>();
  const ordered = [...exp.actions].sort((a, b) => a.start - b.start || a.index - b.index);
  for (const a of ordered) {
    switch (a.kind) {
      case 'pour':
        compilePour(a, track(a.from), shapeOf(a.from), track(a.into), shapeOf(a.into));
        break;
      case 'move': {
        const t = track(a.object);
        const { p, q } = poseAt(t, a.start);
        t.add(new EaseSegment(a.start, a.start + a.over, p, q, a.to, a.quaternion ?? q));
        break;
      }
      case 'tilt':
        compileTilt(a, track(a.container), shapeOf(a.container));
        break;
      case 'shake': {
        const t = track(a.container);
        const { p, q } = poseAt(t, a.start);
        t.add(new ShakeSegment(a.start, a.start + a.for, p, q, a.axis, a.amplitude, a.hz));
        break;
      }
      case 'keyframes':
        compileKeyframes(a, track(a.object));
        break;
      case 'stir':
        compileStir(a, track(a.rod), rodRadius.get(a.rod) ?? 0.003, track(a.in), shapeOf(a.in));
        break;
      case 'drip': {
        const tip = compileDrip(a, track(a.from), track(a.into), shapeOf(a.into));
        for (let k = 0; k < a.drops; k++) {
          events.push({ t: a.start + k * a.interval, kind: 'drop', dropper: a.from, into: a.into, volume: dropVolume.get(a.from) ?? 0, position: tip.clone() });
        }
        break;
      }
      case 'faucet':
        events.push({ t: a.start, kind: 'faucet', on: a.on, flow: a.flow });
        break;
      case 'pipette':
        compilePipette(a, track(a.pipette), shapeOf(a.pipette), track(a.from), shapeOf(a.from), track(a.into), shapeOf(a.into), events);
        break;
      case 'stopcock': {
        // Turned evenly from where it is to `open`, set every STOPCOCK_STEP_S (one setting when over_s is 0).
        const from = stopcocks.get(a.burette) ?? 0;
        const n = Math.max(1, Math.ceil(a.over / STOPCOCK_STEP_S - 1e-9));
        for (let k = a.over > 0 ? 1 : n; k <= n; k++) events.push({ t: a.start + (a.over * k) / n, kind: 'stopcock', burette: a.burette, open: from + ((a.open - from) * k) / n });
        stopcocks.set(a.burette, a.open);
        break;
      }
      case 'probe':
        events.push({ t: a.start, kind: 'probe', meter: a.meter, in: a.in, x: a.x, h: a.h });
        if (a.calibrate !== null) events.push({ t: a.start + a.for, kind: 'calibrate', meter: a.meter, buffer: a.calibrate });
        events.push({ t: a.start + a.for, kind: 'probe', meter: a.meter, in: null, x: 0, h: 0 });
        break;
      case 'dip':
        events.push({ t: a.start, kind: 'dip', strip: a.strip, in: a.in });
        break;
      case 'invert':
        // each inversion mixes half way through its turn (the flask is not drawn turning over)
        for (let k = 0; k < a.times; k++) events.push({ t: a.start + (k + 0.5) * INVERT_S, kind: 'invert', container: a.container });
        break;
      case 'gas_to':
        events.push({ t: a.start, kind: 'gas-tube', from: a.from, into: a.into });
        if (a.for !== null) events.push({ t: a.start + a.for, kind: 'gas-tube', from: a.from, into: null });
        break;
      case 'drop_solid':
        events.push({ t: a.start, kind: 'drop-solid', solid: a.solid, into: a.into });
        break;
      case 'stirrer':
        events.push({ t: a.start, kind: 'stirrer', plate: a.plate, rpm: a.rpm });
        events.push({ t: a.start + a.for, kind: 'stirrer', plate: a.plate, rpm: 0 });
        break;
      case 'hotplate':
        events.push({ t: a.start, kind: 'hotplate', plate: a.plate, set: a.set });
        if (a.for !== null) events.push({ t: a.start + a.for, kind: 'hotplate', plate: a.plate, set: null });
        break;
      case 'wait':
        break;
    }
  }
  events.sort((x, y) => x.t - y.t);
  return { tracks, events, untilS: exp.untilS };
}

function poseAt(track: PoseTrack, t: number): { p: Vec3; q: Quat } {
  const p = new Vec3();
  const q = new Quat();
  track.sample(t, p, q);
  return { p, q };
}

/** The inner lip radius, m. */
export function lipRadius(shape: ContainerShape): number {
  return shape.profile.radiusAt(shape.profile.height);
}

/** The centre of a container's rim (top of the cavity) in the world, m. */
export function rimCentre(shape: ContainerShape, pos: Readonly<Vec3>, q: Readonly<Quat>, out = new Vec3()): Vec3 {
  return q.rotate(new Vec3(0, shape.wall + shape.profile.height, 0), out).add(pos);
}

/** The lip point at local azimuth φ, in the container frame (not the cavity frame), m. */
export function lipLocal(shape: ContainerShape, phi: number, out = new Vec3()): Vec3 {
  const r = lipRadius(shape);
  return out.set(r * pm.cos(phi), lipHeight(shape, phi) + shape.wall, r * pm.sin(phi));
}

/** The local azimuth that a pour leaves from: the spout, or local +x for a plain rim. */
export function pourLipAzimuth(shape: ContainerShape): number {
  return shape.spout ? shape.spout.azimuth : 0;
}

/** Yaw (rotation about +y, applied first) that points local azimuth φ at world azimuth α. */
function yawFor(phi: number, alpha: number): number {
  // rotation about +y by yaw maps local azimuth φ to world azimuth φ − yaw
  return phi - alpha;
}

/** The horizontal world azimuth a pour goes in: from `from`'s start toward `into`'s rim. */
export function pourAzimuth(a: Extract<ActionSpec, { kind: 'pour' }>, fromPos: Readonly<Vec3>, intoRim: Readonly<Vec3>): number {
  if (a.azimuth !== null) return a.azimuth;
  const dx = intoRim.x - fromPos.x;
  const dz = intoRim.z - fromPos.z;
  return pm.hypot(dx, dz) > 1e-9 ? pm.atan2(dz, dx) : 0;
}

/**
 * Pour: carry `from` (lift and carry, POUR_CARRY_S) to an upright pose beside `into`, its lip
 * just outside `into`'s near rim and POUR_LIP_CLEARANCE above it, yawed so that the spout
 * faces `into`. Then tilt toward `into` about the lip (POUR_TILT_S, ARC_FRAMES keyframes): the
 * lip stays at its height and slides in over the rim, to POUR_LIP_INSET·R inside the near rim,
 * only as fast as the tilt lifts the glass body clear of the rim (so a small tilt stops short
 * of that). A glass too tall to hang its lip there without touching the bench starts with the
 * lip higher and lowers it as the tilt lifts the base. Hold for the pour's time,
 * tilt back the same way, and return to the starting pose.
 */
function compilePour(a: Extract<ActionSpec, { kind: 'pour' }>, tA: PoseTrack, sA: ContainerShape, tB: PoseTrack, sB: ContainerShape): void {
  // `into` (tB) is only read: where it is when the pour starts.
  const { p: p0, q: q0 } = poseAt(tA, a.start);
  const { p: pB, q: qB } = poseAt(tB, a.start);
  const rim = rimCentre(sB, pB, qB);
  const RB = lipRadius(sB);
  const alpha = pourAzimuth(a, p0, rim);
  const dx = pm.cos(alpha);
  const dz = pm.sin(alpha);
  const phi = pourLipAzimuth(sA);
  const yaw = yawFor(phi, alpha);
  const lip = lipLocal(sA, phi);
  const gap = sA.wall + sB.wall + 0.002;
  const inset = (th: number, clear: number) => (th >= Math.PI / 2 - 1e-9 ? POUR_LIP_INSET * RB : -gap + Math.min(POUR_LIP_INSET * RB + gap, 0.8 * clear * pm.tan(th)));
  const origin = new Vec3();

  const n = ARC_FRAMES + 1;
  const times = new Float64Array(n + 1);
  const pos = new Float64Array(3 * (n + 1));
  const quats = new Float64Array(4 * (n + 1));
  const q = new Quat();
  const v = new Vec3();
  const t1 = a.start + POUR_CARRY_S;
  for (let k = 0; k <= n; k++) {
    const th = (a.tilt * k) / n;
    tiltQuat(th, alpha, yaw, q);
    q.rotate(lip, v);
    // A tall glass that would reach the bench holds its lip higher, until the tilt lifts it.
    const lipY = Math.max(rim.y + POUR_LIP_CLEARANCE, v.y - lowestPoint(sA, origin, q) + BENCH_MARGIN);
    const d = RB - inset(th, lipY - rim.y);
    times[k] = t1 + (POUR_TILT_S * k) / n;
    pos[3 * k] = rim.x - dx * d - v.x;
    pos[3 * k + 1] = lipY - v.y;
    pos[3 * k + 2] = rim.z - dz * d - v.z;
    quats.set([q.x, q.y, q.z, q.w], 4 * k);
  }
  const approachP = new Vec3(pos[0], pos[1], pos[2]);
  const approachQ = new Quat(quats[0], quats[1], quats[2], quats[3]);
  tA.add(new EaseSegment(a.start, t1, p0, q0, approachP, approachQ));
  tA.add(new KeyframeSegment(times, pos, quats, true));
  // The way down mirrors the way up.
  const t2 = t1 + POUR_TILT_S + a.hold;
  const rt = new Float64Array(n + 1);
  const rp = new Float64Array(3 * (n + 1));
  const rq = new Float64Array(4 * (n + 1));
  for (let k = 0; k <= n; k++) {
    const j = n - k;
    rt[k] = t2 + (POUR_TILT_S * k) / n;
    rp.set(pos.subarray(3 * j, 3 * j + 3), 3 * k);
    rq.set(quats.subarray(4 * j, 4 * j + 4), 4 * k);
  }
  tA.add(new KeyframeSegment(rt, rp, rq, true));
  tA.add(new EaseSegment(t2 + POUR_TILT_S, a.end, approachP, approachQ, p0, q0));
}

/**
 * Tilt in place: the container rolls about the bottom rim point on the side it tips toward
 * (when tipping back, the side it rests on), so the glass does not sink into the bench. If a
 * tilt past 90° would put the rim below the bench, the glass is raised just enough.
 */
function compileTilt(a: Extract<ActionSpec, { kind: 'tilt' }>, t: PoseTrack, s: ContainerShape): void {
  const { p: p0, q: q0 } = poseAt(t, a.start);
  const th0 = q0.tiltAngle();
  const axis = q0.rotate(UP, new Vec3());
  const az0 = th0 > 1e-6 ? pm.atan2(axis.z, axis.x) : 0;
  const yaw0 = 2 * pm.atan2(q0.y, q0.w);
  const az = a.azimuth ?? az0;
  const q1 = tiltQuat(a.tilt, az, yaw0);
  const side = a.tilt >= th0 ? az : az0;
  const rBase = s.profile.radiusAt(0) + s.wall;
  const lam = side + yaw0; // local azimuth of the world direction `side` (world = local − yaw)
  const pivotL = new Vec3(rBase * pm.cos(lam), 0, rBase * pm.sin(lam));
  const pivotW = q0.rotate(pivotL, new Vec3()).add(p0);
  const n = ARC_FRAMES + 1;
  const times = new Float64Array(n + 1);
  const pos = new Float64Array(3 * (n + 1));
  const quats = new Float64Array(4 * (n + 1));
  const q = new Quat();
  const v = new Vec3();
  const floor = Math.min(p0.y, lowestPoint(s, p0, q0));
  for (let k = 0; k <= n; k++) {
    q.copy(q0).slerp(q1, k / n);
    q.rotate(pivotL, v);
    const px = pivotW.x - v.x;
    let py = pivotW.y - v.y;
    const pz = pivotW.z - v.z;
    v.set(px, py, pz);
    const low = lowestPoint(s, v, q);
    if (low < floor) py += floor - low;
    times[k] = a.start + (a.over * k) / n;
    pos.set([px, py, pz], 3 * k);
    quats.set([q.x, q.y, q.z, q.w], 4 * k);
  }
  if (a.over > 0) t.add(new KeyframeSegment(times, pos, quats, true));
  else t.add(new EaseSegment(a.start, a.start, p0, q0, new Vec3(pos[3 * n], pos[3 * n + 1], pos[3 * n + 2]), q1));
}

/** The lowest y of a container's outer base and rim circles at a pose, m. */
export function lowestPoint(s: ContainerShape, pos: Readonly<Vec3>, q: Readonly<Quat>): number {
  const rb = s.profile.radiusAt(0) + s.wall;
  const rt = lipRadius(s) + s.wall;
  const top = s.profile.height + s.wall;
  const v = new Vec3();
  const w = new Vec3();
  let low = Number.POSITIVE_INFINITY;
  for (let i = 0; i < 16; i++) {
    const c = pm.cos((i * Math.PI) / 8);
    const sn = pm.sin((i * Math.PI) / 8);
    low = Math.min(low, q.rotate(v.set(rb * c, 0, rb * sn), w).y, q.rotate(v.set(rt * c, top, rt * sn), w).y);
  }
  return pos.y + low;
}

function compileKeyframes(a: Extract<ActionSpec, { kind: 'keyframes' }>, t: PoseTrack): void {
  const { p: p0, q: q0 } = poseAt(t, a.start);
  const fr = a.frames;
  const lead = fr[0].t > 0 ? 1 : 0;
  const n = fr.length + lead;
  const times = new Float64Array(n);
  const pos = new Float64Array(3 * n);
  const quats = new Float64Array(4 * n);
  let q = q0;
  if (lead) {
    times[0] = a.start;
    pos.set([p0.x, p0.y, p0.z], 0);
    quats.set([q0.x, q0.y, q0.z, q0.w], 0);
  }
  fr.forEach((f, j) => {
    const k = j + lead;
    q = f.quaternion ?? q;
    times[k] = a.start + f.t;
    pos.set([f.position.x, f.position.y, f.position.z], 3 * k);
    quats.set([q.x, q.y, q.z, q.w], 4 * k);
  });
  if (n === 1) t.add(new EaseSegment(a.start, a.start, p0, q0, fr[0].position, q));
  else t.add(new KeyframeSegment(times, pos, quats, false));
}

/** Up to the carry height, across, and down to `to`, over `dur` s from t0 (lift 40%, carry 60%). */
function liftAndCarry(t: PoseTrack, t0: number, dur: number, to: Readonly<Vec3>, qTo: Readonly<Quat>, carryY: number): void {
  const { p, q } = poseAt(t, t0);
  if (!(dur > 0)) {
    t.add(new EaseSegment(t0, t0, p, q, to, qTo));
    return;
  }
  const y = Math.max(carryY, p.y, to.y);
  const up = new Vec3(p.x, y, p.z);
  const over = new Vec3(to.x, y, to.z);
  const tLift = t0 + 0.3 * dur;
  const tCarry = t0 + 0.8 * dur;
  t.add(new EaseSegment(t0, tLift, p, q, up, q));
  t.add(new EaseSegment(tLift, tCarry, up, q, over, qTo));
  t.add(new EaseSegment(tCarry, t0 + dur, over, qTo, to, qTo));
}

/**
 * Stir: the rod is carried over the container (STIR_CARRY_S), lowered in (STIR_DIP_S) to its
 * tip depth on the stirring circle, circles the container's axis at radius_mm for for_s
 * (cw or ccw seen from above, see the header), and is lifted out and carried back to its rest.
 */
function compileStir(a: Extract<ActionSpec, { kind: 'stir' }>, rod: PoseTrack, rodR: number, tC: PoseTrack, s: ContainerShape): void {
  const { p: rest, q: restQ } = poseAt(rod, a.start);
  const { p: pC, q: qC } = poseAt(tC, a.start);
  const rim = rimCentre(s, pC, qC);
  const bottomY = pC.y + s.wall;
  let tipY = a.depth === null ? bottomY + STIR_TIP_ABOVE_BOTTOM : rim.y - a.depth;
  tipY = Math.max(bottomY + Math.min(0.005, s.profile.height / 2), Math.min(rim.y, tipY));
  const radius = Math.max(0, Math.min(a.radius, s.profile.radiusAt(tipY - bottomY) - rodR - 0.001));
  const phi0 = pm.hypot(rest.x - rim.x, rest.z - rim.z) > 1e-9 ? pm.atan2(rest.z - rim.z, rest.x - rim.x) : 0;
  const upright = new Quat();
  const entry = new Vec3(rim.x + radius * pm.cos(phi0), tipY, rim.z + radius * pm.sin(phi0));
  const carryY = rim.y + CARRY_CLEARANCE;
  const above = new Vec3(entry.x, carryY, entry.z);
  let t = a.start;
  liftAndCarry(rod, t, STIR_CARRY_S, above, upright, carryY);
  t += STIR_CARRY_S;
  rod.add(new EaseSegment(t, t + STIR_DIP_S, above, upright, entry, upright));
  t += STIR_DIP_S;
  // ccw seen from above is a positive rotation about +y (header)
  const omega = (a.direction === 'ccw' ? 1 : -1) * 2 * Math.PI * a.turnsPerS;
  const circle = new CircleSegment(t, t + a.for, new Vec3(rim.x, tipY, rim.z), radius, phi0, omega, upright, STIR_RAMP_S);
  rod.add(circle);
  t += a.for;
  const out = new Vec3(circle.endPos.x, carryY, circle.endPos.z);
  rod.add(new EaseSegment(t, t + STIR_DIP_S, circle.endPos, upright, out, upright));
  t += STIR_DIP_S;
  liftAndCarry(rod, t, STIR_CARRY_S, rest, restQ, carryY);
}

/**
 * Drip: the dropper arrives over the centre of `into`, its tip DRIP_TIP_ABOVE_RIM above the
 * rim, by at_s (carried over up to DRIP_CARRY_S before, as much as it is free); the drops fall
 * at at_s + k·interval; DRIP_SETTLE_S after the last it is carried back (DRIP_CARRY_S).
 * Returns the tip position the drops leave from.
 */
function compileDrip(a: Extract<ActionSpec, { kind: 'drip' }>, d: PoseTrack, tC: PoseTrack, s: ContainerShape): Vec3 {
  const { p: rest, q: restQ } = poseAt(d, a.start);
  const { p: pC, q: qC } = poseAt(tC, a.start);
  const rim = rimCentre(s, pC, qC);
  const tip = new Vec3(rim.x, rim.y + DRIP_TIP_ABOVE_RIM, rim.z);
  const t0 = Math.max(0, d.endTime, a.start - DRIP_CARRY_S);
  liftAndCarry(d, t0, a.start - t0, tip, new Quat(), tip.y);
  const tBack = a.start + (a.drops - 1) * a.interval + DRIP_SETTLE_S;
  liftAndCarry(d, tBack, DRIP_CARRY_S, rest, restQ, tip.y);
  return tip;
}

/** Pipette: the tip this far above the inside bottom of the glass it fills from, and of the glass it delivers into, m. */
export const PIPETTE_TIP_IN_SOURCE = 0.008;
export const PIPETTE_TIP_IN_RECEIVER = 0.02;

/**
 * Pipette: carried upright over `from` (PIPETTE_CARRY_S) with its tip above the rim,
 * lowered until the tip is PIPETTE_TIP_IN_SOURCE above the inside bottom (PIPETTE_DIP_S), the
 * filler draws to the mark ('to-mark', for `fill` s), lifted out, carried over `into`, lowered
 * to PIPETTE_TIP_IN_RECEIVER above its bottom, released ('release') for `deliver` s (free delivery
 * and the touch-off), the filler set to 'hold', lifted out and carried back to its rest.
 */
function compilePipette(a: Extract<ActionSpec, { kind: 'pipette' }>, tP: PoseTrack, sP: ContainerShape, tA: PoseTrack, sA: ContainerShape, tB: PoseTrack, sB: ContainerShape, events: TimedEvent[]): void {
  const { p: rest, q: restQ } = poseAt(tP, a.start);
  const upright = new Quat();
  const { p: pA, q: qA } = poseAt(tA, a.start);
  const { p: pB, q: qB } = poseAt(tB, a.start);
  const rimA = rimCentre(sA, pA, qA);
  const rimB = rimCentre(sB, pB, qB);
  // the pose origin is the outer base, the tip: the cavity's bottom sits `wall` above it
  const clear = Math.max(rimA.y, rimB.y) + CARRY_CLEARANCE;
  const overA = new Vec3(rimA.x, clear, rimA.z);
  const inA = new Vec3(rimA.x, pA.y + sA.wall + PIPETTE_TIP_IN_SOURCE - sP.wall, rimA.z);
  const overB = new Vec3(rimB.x, clear, rimB.z);
  const inB = new Vec3(rimB.x, pB.y + sB.wall + PIPETTE_TIP_IN_RECEIVER - sP.wall, rimB.z);
  let t = a.start;
  liftAndCarry(tP, t, PIPETTE_CARRY_S, overA, upright, clear);
  t += PIPETTE_CARRY_S;
  tP.add(new EaseSegment(t, t + PIPETTE_DIP_S, overA, upright, inA, upright));
  t += PIPETTE_DIP_S;
  events.push({ t, kind: 'suction', pipette: a.pipette, mode: 'to-mark' });
  t += a.fill;
  tP.add(new EaseSegment(t, t + PIPETTE_DIP_S, inA, upright, overA, upright));
  t += PIPETTE_DIP_S;
  tP.add(new EaseSegment(t, t + PIPETTE_CARRY_S, overA, upright, overB, upright));
  t += PIPETTE_CARRY_S;
  tP.add(new EaseSegment(t, t + PIPETTE_DIP_S, overB, upright, inB, upright));
  t += PIPETTE_DIP_S;
  events.push({ t, kind: 'suction', pipette: a.pipette, mode: 'release' });
  t += a.deliver;
  events.push({ t, kind: 'suction', pipette: a.pipette, mode: 'hold' });
  tP.add(new EaseSegment(t, t + PIPETTE_DIP_S, inB, upright, overB, upright));
  t += PIPETTE_DIP_S;
  liftAndCarry(tP, t, PIPETTE_CARRY_S, rest, restQ, clear);
}
