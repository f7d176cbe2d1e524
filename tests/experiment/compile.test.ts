import { describe, expect, it } from 'vitest';
import { compileExperiment, lowestPoint, POUR_LIP_CLEARANCE, POUR_LIP_INSET, rimCentre, timing } from '../../src/experiment';
import { Vec3 } from '../../src/liquid/math/vec3';
import { compiled, container, fromObject, lipWorld, poseOf } from './helpers';

const DEG = 180 / Math.PI;
const UP = new Vec3(0, 1, 0);

describe('pour', () => {
  const { exp, c } = compiled('examples/pour-coloured-water.json');
  const A = container(exp, 'A');
  const B = container(exp, 'B');
  const rim = rimCentre(B.shape, B.pose.position, B.pose.quaternion);
  const RB = B.shape.profile.radiusAt(B.shape.profile.height);
  const tHold0 = 0.5 + timing.POUR_CARRY_S + timing.POUR_TILT_S;
  const tHold1 = tHold0 + 6;

  it('holds the lip over the receiver, inside its rim, during the hold', () => {
    for (let t = tHold0; t <= tHold1; t += 0.25) {
      const { p, q } = poseOf(c, 'A', t);
      expect(q.tiltAngle() * DEG).toBeCloseTo(110, 6);
      const lip = lipWorld(A, p, q);
      const r = Math.hypot(lip.x - rim.x, lip.z - rim.z);
      expect(r).toBeCloseTo(RB * (1 - POUR_LIP_INSET), 9);
      expect(lip.x).toBeLessThan(rim.x); // on A's side of B
      expect(lip.y - rim.y).toBeCloseTo(POUR_LIP_CLEARANCE, 9);
    }
  });

  it('points the spout at the receiver: the spout is on the side the glass tips toward', () => {
    for (const t of [tHold0 - 0.5, tHold0 + 1]) {
      const { q } = poseOf(c, 'A', t);
      const phi = A.shape.spout!.azimuth;
      const u = q.rotate(new Vec3(Math.cos(phi), 0, Math.sin(phi)), new Vec3());
      expect(u.y).toBeCloseTo(-Math.sin(q.tiltAngle()), 9);
      const axis = q.rotate(UP, new Vec3());
      expect(Math.atan2(axis.z, axis.x)).toBeCloseTo(Math.atan2(rim.z, rim.x), 9);
    }
  });

  it('pivots about the lip once the glass is clear of the rim', () => {
    const t1 = 0.5 + timing.POUR_CARRY_S;
    const hold = poseOf(c, 'A', tHold0);
    const ref = lipWorld(A, hold.p, hold.q);
    for (let t = t1; t <= tHold0; t += 0.01) {
      const { p, q } = poseOf(c, 'A', t);
      if (q.tiltAngle() < Math.PI / 2 + 0.2) continue;
      expect(lipWorld(A, p, q).sub(ref).length()).toBeLessThan(1e-3);
    }
    // and the lip never dips below its pouring height on the way
    for (let t = t1; t <= tHold1 + timing.POUR_TILT_S; t += 0.01) {
      const { p, q } = poseOf(c, 'A', t);
      expect(lipWorld(A, p, q).y).toBeGreaterThan(rim.y + POUR_LIP_CLEARANCE - 1e-3);
    }
  });

  it('keeps the glass out of the bench and brings it back upright where it started', () => {
    for (let t = 0; t <= 11; t += 0.01) {
      const { p, q } = poseOf(c, 'A', t);
      expect(lowestPoint(A.shape, p, q)).toBeGreaterThan(-1e-9);
    }
    const end = poseOf(c, 'A', exp.actions[0].end);
    expect(end.p.length()).toBeLessThan(1e-12);
    expect(end.q.tiltAngle()).toBeLessThan(1e-9);
  });

  it('pours from a plain rim too, toward a receiver in any direction', () => {
    const e = fromObject({
      containers: [
        { id: 'T', shape: { kind: 'cylinder', inner_radius_mm: 20, height_mm: 80 }, position_mm: [0, 0, 0], contents: { volume_mL: 50, color: '#ff0000' } },
        { id: 'R', preset: 'beaker-600', position_mm: [-60, 0, -150] },
      ],
      actions: [{ at_s: 0, pour: { from: 'T', into: 'R', tilt_deg: 100, for_s: 2 } }],
    });
    const cc = compileExperiment(e);
    const T = container(e, 'T');
    const R = container(e, 'R');
    const rr = rimCentre(R.shape, R.pose.position, R.pose.quaternion);
    const { p, q } = poseOf(cc, 'T', timing.POUR_CARRY_S + timing.POUR_TILT_S + 1);
    const lip = lipWorld(T, p, q);
    expect(Math.hypot(lip.x - rr.x, lip.z - rr.z)).toBeCloseTo(0.5 * 0.0425, 9);
    const axis = q.rotate(UP, new Vec3());
    // the axis tips toward the receiver
    expect(axis.x * (rr.x - lip.x) + axis.z * (rr.z - lip.z)).toBeGreaterThan(0);
  });
  it('pours from a tall test tube without putting it through the bench', () => {
    const { exp: e, c: cc } = compiled('examples/precipitate-agcl.json');
    const T = container(e, 'silver');
    const R = container(e, 'salt');
    const rr = rimCentre(R.shape, R.pose.position, R.pose.quaternion);
    for (let t = 0; t <= e.actions[0].end; t += 0.01) {
      const { p, q } = poseOf(cc, 'silver', t);
      expect(lowestPoint(T.shape, p, q)).toBeGreaterThan(-1e-6);
    }
    const { p, q } = poseOf(cc, 'silver', 0.5 + timing.POUR_CARRY_S + timing.POUR_TILT_S + 1);
    const lip = lipWorld(T, p, q);
    expect(lip.y - rr.y).toBeCloseTo(POUR_LIP_CLEARANCE, 9);
    expect(Math.hypot(lip.x - rr.x, lip.z - rr.z)).toBeLessThan(0.0335);
  });
});

describe('tilt', () => {
  const { exp, c } = compiled('examples/pour-coloured-water.json');
  const B = container(exp, 'B');
  it('tips toward azimuth_deg about the bottom rim point on that side', () => {
    const r = B.shape.profile.radiusAt(0) + B.shape.wall;
    const pivot = new Vec3(0.14, 0, r); // azimuth 90° is +z
    for (let t = 9; t <= 10.5; t += 0.01) {
      const { p, q } = poseOf(c, 'B', t);
      const w = q.rotate(new Vec3(0, 0, r), new Vec3()).add(p);
      expect(w.sub(pivot).length()).toBeLessThan(3e-4);
      expect(lowestPoint(B.shape, p, q)).toBeGreaterThan(-1e-5);
    }
    const { q } = poseOf(c, 'B', 10.5);
    expect(q.tiltAngle() * DEG).toBeCloseTo(40, 9);
    const axis = q.rotate(UP, new Vec3());
    expect(Math.atan2(axis.z, axis.x) * DEG).toBeCloseTo(90, 9);
  });

  it('tips back about the side it rests on and ends where it began', () => {
    const { p, q } = poseOf(c, 'B', 13);
    expect(q.tiltAngle()).toBeLessThan(1e-9);
    expect(p.sub(new Vec3(0.14, 0, 0)).length()).toBeLessThan(1e-9);
  });

  it('lifts a glass tipped past 90° just enough to keep its rim off the bench', () => {
    const e = fromObject({ containers: [{ id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0] }], actions: [{ at_s: 0, tilt: { container: 'A', tilt_deg: 150, azimuth_deg: 30, over_s: 2 } }] });
    const cc = compileExperiment(e);
    const A = container(e, 'A');
    let minLow = Number.POSITIVE_INFINITY;
    for (let t = 0; t <= 2; t += 0.005) {
      const { p, q } = poseOf(cc, 'A', t);
      minLow = Math.min(minLow, lowestPoint(A.shape, p, q));
    }
    expect(minLow).toBeGreaterThan(-2e-3); // between keyframes the chord may dip a little
    const { q } = poseOf(cc, 'A', 2);
    expect(q.tiltAngle() * DEG).toBeCloseTo(150, 6);
  });
});

describe('shake, move and keyframes', () => {
  const { c } = compiled('examples/pour-coloured-water.json');
  it('shakes with the given amplitude along x, ramped in and out', () => {
    let max = 0;
    for (let t = 14; t <= 15; t += 0.001) {
      const { p, q } = poseOf(c, 'B', t);
      max = Math.max(max, Math.abs(p.x - 0.14));
      expect(Math.abs(p.y) + Math.abs(p.z)).toBeLessThan(1e-12);
      expect(q.tiltAngle()).toBeLessThan(1e-9);
    }
    expect(max).toBeGreaterThan(0.0079);
    expect(max).toBeLessThanOrEqual(0.008 + 1e-12);
    expect(poseOf(c, 'B', 14).p.x).toBeCloseTo(0.14, 12);
    expect(poseOf(c, 'B', 15).p.x).toBeCloseTo(0.14, 12);
  });

  it('follows keyframes, with times relative to at_s', () => {
    const mid = poseOf(c, 'A', 16.5);
    expect(mid.p.y).toBeCloseTo(0.03, 9);
    expect(mid.q.tiltAngle() * DEG).toBeCloseTo(10, 6);
    const end = poseOf(c, 'A', 18);
    expect(end.p.y).toBeCloseTo(0.06, 12);
    expect(end.q.tiltAngle() * DEG).toBeCloseTo(20, 9);
  });

  it('moves with eased motion: half way at half time, still at both ends', () => {
    const { c: cs } = compiled('examples/shake-and-settle.json');
    expect(poseOf(cs, 'B', 0.9).p.y).toBeCloseTo(0.02, 12);
    const v0 = (poseOf(cs, 'B', 0.501).p.y - poseOf(cs, 'B', 0.5).p.y) / 0.001;
    expect(Math.abs(v0)).toBeLessThan(0.001);
    expect(poseOf(cs, 'B', 1.3).p.y).toBeCloseTo(0.04, 12);
  });
});

describe('stir', () => {
  const stirExp = (direction: 'cw' | 'ccw', extra: Record<string, number> = {}) =>
    fromObject({
      containers: [{ id: 'B', preset: 'beaker-250', position_mm: [100, 0, 50], contents: { volume_mL: 150, color: '#123456' } }],
      actions: [{ at_s: 1, stir: { in: 'B', turns_per_s: 1.5, direction, radius_mm: 15, for_s: 4, ...extra } }],
    });
  const t0 = 1 + timing.STIR_CARRY_S + timing.STIR_DIP_S;

  for (const direction of ['ccw', 'cw'] as const) {
    it(`circles ${direction} as seen from above: θ = atan2(−z, x) ${direction === 'ccw' ? 'increases' : 'decreases'}`, () => {
      const e = stirExp(direction);
      const c = compileExperiment(e);
      const B = container(e, 'B');
      let prev = Number.NaN;
      let turned = 0;
      for (let t = t0; t <= t0 + 4; t += 0.01) {
        const { p } = poseOf(c, 'rod', t);
        expect(Math.hypot(p.x - 0.1, p.z - 0.05)).toBeCloseTo(0.015, 9);
        expect(p.y).toBeCloseTo(B.shape.wall + 0.01, 9);
        const th = Math.atan2(-(p.z - 0.05), p.x - 0.1);
        if (!Number.isNaN(prev)) {
          let d = th - prev;
          if (d > Math.PI) d -= 2 * Math.PI;
          if (d < -Math.PI) d += 2 * Math.PI;
          expect(Math.sign(d) * (direction === 'ccw' ? 1 : -1)).toBeGreaterThanOrEqual(0);
          turned += d;
        }
        prev = th;
      }
      const expected = 2 * Math.PI * 1.5 * (4 - timing.STIR_RAMP_S) * (direction === 'ccw' ? 1 : -1);
      expect(turned).toBeCloseTo(expected, 1);
    });
  }

  it('goes in over the rim and comes back out to its rest', () => {
    const e = stirExp('ccw', { depth_mm: 40 });
    const c = compileExperiment(e);
    const B = container(e, 'B');
    const rimY = B.shape.wall + B.shape.profile.height;
    expect(poseOf(c, 'rod', t0 + 1).p.y).toBeCloseTo(rimY - 0.04, 9);
    const rest = e.rods[0].pose.position;
    expect(poseOf(c, 'rod', 0).p).toEqual(rest);
    expect(poseOf(c, 'rod', e.actions[0].end).p.clone().sub(rest).length()).toBeLessThan(1e-12);
    // while it is inside the glass's footprint, its tip is below the rim only near the axis
    const R = B.shape.profile.radiusAt(B.shape.profile.height);
    for (let t = 0; t <= e.actions[0].end; t += 0.005) {
      const { p } = poseOf(c, 'rod', t);
      const r = Math.hypot(p.x - 0.1, p.z - 0.05);
      if (p.y < rimY) expect(r < R - 0.002 || r > R + B.shape.wall + 0.002).toBe(true);
    }
  });
});

describe('drip and faucet events', () => {
  it('drips at at_s + k·interval with the dropper tip over the target', () => {
    const { exp, c } = compiled('examples/titration-drips.json');
    const drops = c.events.filter((e) => e.kind === 'drop');
    // every drip action yields its drops at at_s + k·interval_s
    const expected: number[] = [];
    for (const a of exp.actions) if (a.kind === 'drip') for (let k = 0; k < a.drops; k++) expected.push(a.start + k * a.interval);
    expected.sort((x, y) => x - y);
    expect(drops.length).toBe(expected.length);
    expect(drops.length).toBeGreaterThan(100);
    for (let k = 0; k < drops.length; k++) expect(drops[k].t).toBeCloseTo(expected[k], 9);
    const flask = container(exp, 'flask');
    const rim = rimCentre(flask.shape, flask.pose.position, flask.pose.quaternion);
    for (const d of drops) {
      if (d.kind !== 'drop') continue;
      expect(d.volume).toBeCloseTo(0.05e-6, 15);
      expect(d.position.x).toBeCloseTo(rim.x, 12);
      expect(d.position.y).toBeCloseTo(rim.y + 0.03, 12);
      const { p } = poseOf(c, d.dropper, d.t);
      expect(p.clone().sub(d.position).length()).toBeLessThan(1e-12);
    }
    for (let k = 1; k < c.events.length; k++) expect(c.events[k].t).toBeGreaterThanOrEqual(c.events[k - 1].t);
    // after its last drop the dropper goes back to where it rests
    expect(poseOf(c, 'base', expected[expected.length - 1] + 2).p).toEqual(exp.droppers[1].pose.position);
  });

  it('turns the faucet on and off', () => {
    const e = fromObject({ containers: [{ id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0] }], actions: [{ at_s: 2, faucet: { on: true, flow_mL_s: 5 } }, { at_s: 4, faucet: { on: false } }] });
    const c = compileExperiment(e);
    expect(c.events).toEqual([
      { t: 2, kind: 'faucet', on: true, flow: expect.closeTo(5e-6, 15) },
      { t: 4, kind: 'faucet', on: false, flow: expect.closeTo(10e-6, 15) },
    ]);
  });
});
