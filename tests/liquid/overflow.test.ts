// A glass overflows over its whole rim at the weir rate; the pour rate follows the
// rim-integrated weir (independent integration, closed-forms.ts); exact tap and drop volumes,
// no phantom liquid in flight, free fall of a drop, and pours that do not depend on dt.
import { describe, expect, it } from 'vitest';
import { parseExperiment } from '../../src/experiment/index';
import { ExperimentRun } from '../../src/lab/experiment-run';
import { preset } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { OverfillWatch } from '../../src/liquid/overfill';
import { LiquidWorld } from '../../src/liquid/world';
import { CD, G, capacityAt, planeFor, rimWeir } from './closed-forms';
import { poseLipAt, scriptedPour, twoBeakers } from './helpers';

const ML = 1e-6;
const weirK = CD * (2 / 3) * Math.sqrt(2 * G);

/** A glass on the bench under a tap at (0, 0.25, 0). */
function underTap(name: 'cylinder-70' | 'beaker-100' | 'beaker-250', fill_mL: number, flow_mL_s: number, dt = 1 / 120): LiquidWorld {
  const w = new LiquidWorld({ dt });
  w.addContainer({ id: 'C', shape: preset(name), position: new Vec3(), orientation: new Quat(), volume_m3: fill_mL * ML });
  w.addFaucet({ id: 'tap', position: new Vec3(0, 0.25, 0), flow: flow_mL_s * ML, on: true });
  return w;
}

describe('overflow over the rim', () => {
  it('an upright cylinder under a 40 mL/s tap overflows all round; it holds its capacity plus the weir head the inflow needs', () => {
    const w = underTap('cylinder-70', 340, 40);
    const c = w.container('C');
    const R = 0.035;
    for (let s = 0; s < 120 * 8; s++) w.step();
    // closed form: the whole rim (2πR) passes Q at head h = (Q / (C_d·(2/3)·√(2g)·2πR))^(2/3)
    const h = (40 * ML / (weirK * 2 * Math.PI * R)) ** (2 / 3);
    const cap = Math.PI * R * R * 0.095;
    expect(c.volume).toBeGreaterThan(cap);
    expect(c.volume - cap).toBeLessThan(Math.PI * R * R * h * 1.3);
    expect(c.volume - cap).toBeGreaterThan(Math.PI * R * R * h * 0.7);
    expect(c.head).toBeGreaterThan(0.7 * h);
    expect(c.head).toBeLessThan(1.3 * h);
    // steady: what the tap adds leaves over the rim and lands on the bench
    expect(c.outflowTotal).toBeGreaterThan(150 * ML);
    // (what runs down its outside, is on the glass until it reaches the bench)
    expect(c.spilledFrom).toBeGreaterThan(0.9 * (c.outflowTotal - w.particles.totalVolume() - w.totals().onGlass) - 1 * ML);
    expect(w.spilled).toBeGreaterThan(100 * ML);
  });

  it('a beaker filled past its brim sheds the excess within 0.5 s of the tap stopping (not through the spout alone, for tens of seconds)', () => {
    const w = underTap('beaker-100', 110, 150);
    const c = w.container('C');
    const shape = c.shape;
    for (let s = 0; s < 120 * 1.2; s++) w.step();
    expect(c.volume).toBeGreaterThan(capacityAt(shape, 0)); // it was overfull
    w.setFaucet('tap', false);
    // the last of the tap's stream lands within ~0.25 s; then 0.5 s more
    for (let s = 0; s < 120 * 0.75; s++) w.step();
    const R = shape.profile.radiusAt(shape.profile.height);
    const bulge = Math.PI * R * R * (0.004 + 0.002); // the spout's 4 mm notch + a 2 mm bulge
    expect(c.volume).toBeLessThan(capacityAt(shape, 0) + bulge);
    expect(c.volume).toBeGreaterThan(capacityAt(shape, 0) * 0.99);
  });

  it('a 100 mL beaker poured into from a 250 mL one overflows over its rim and, set down, holds no more than its capacity plus the bulge', () => {
    const w = new LiquidWorld();
    w.addContainer({ id: 'A', shape: preset('beaker-250'), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 200 * ML });
    const B = w.addContainer({ id: 'B', shape: preset('beaker-100'), position: new Vec3(0.13, 0, 0), orientation: new Quat(), volume_m3: 0 });
    const watch = new OverfillWatch();
    let seen: { id: string; excess: number } | null = null;
    for (let s = 0; s < 120 * 8; s++) {
      const t = s / 120;
      const f = Math.min(1, t / 1.5) * (t > 5 ? Math.max(0, 1 - (t - 5) / 1.5) : 1);
      poseLipAt(w, 'A', new Vec3(0.112, 0.1, 0), f * 1.9);
      w.step();
      seen ??= watch.update(w.containers, w.dt);
    }
    const cap = capacityAt(B.shape, 0);
    const R = B.shape.profile.radiusAt(B.shape.profile.height);
    expect(B.inflowTotal).toBeGreaterThan(cap + 20 * ML); // more arrived than it can hold
    expect(B.outflowTotal).toBeGreaterThan(15 * ML); // and left over its rim
    expect(B.spilledFrom).toBeGreaterThan(0.9 * B.outflowTotal);
    expect(B.volume).toBeLessThan(cap + Math.PI * R * R * (0.004 + 0.002));
    expect(B.volume).toBeGreaterThan(0.98 * cap);
    expect(seen).toBeNull();
    expect(Math.abs(w.totals().drift)).toBeLessThan(1e-9 * 200 * ML);
  });

  it('the pour rate is within ×1.5 of the rim-integrated weir at 3 tilts; a steep tilt gushes at hundreds of mL/s, a gentle one is a thin stream', () => {
    const rates: number[] = [];
    for (const tiltDeg of [50, 70, 100]) {
      const w = twoBeakers({ dt: 1 / 960 }, 200);
      poseLipAt(w, 'A', new Vec3(0.108, 0.112, 0), (tiltDeg * Math.PI) / 180);
      const A = w.container('A');
      A.updatePlane();
      const n: [number, number, number] = [A.up.x, A.up.y, A.up.z];
      const s = planeFor(A.shape, n, 200 * ML);
      const q = rimWeir(A.shape, n, s);
      w.step();
      expect(A.outflowRate).toBeGreaterThan(q / 1.5);
      expect(A.outflowRate).toBeLessThan(q * 1.5);
      rates.push(A.outflowRate);
    }
    expect(rates[0]).toBeLessThan(20 * ML); // 50°, just past the spill point: a thin stream
    expect(rates[2]).toBeGreaterThan(200 * ML); // 100°: a gush
  });
});

describe('time-step independence', () => {
  it('a scripted partial pour lands the same volume within 1% at dt 1/60, 1/90, 1/120, 1/240', () => {
    const res = [60, 90, 120, 240].map((hz) => {
      const w = twoBeakers({ dt: 1 / hz }, 200);
      scriptedPour(w, 75, 1.5, 2);
      for (let s = 0; s < hz; s++) w.step(); // let the stream land
      return { landed: w.container('B').volume, spilled: w.spilled, left: w.container('A').volume, flight: w.totals().inFlight };
    });
    const ref = res[3];
    const poured = 200 * ML - ref.left;
    expect(poured).toBeGreaterThan(20 * ML); // a partial pour
    expect(ref.left).toBeGreaterThan(20 * ML);
    for (const r of res) {
      expect(r.flight).toBe(0);
      expect(Math.abs(r.landed - ref.landed)).toBeLessThan(0.01 * ref.landed);
      expect(Math.abs(r.spilled - ref.spilled)).toBeLessThan(0.01 * poured);
      expect(Math.abs(r.left - ref.left)).toBeLessThan(0.01 * poured);
    }
  });

  it('through the experiment runner (as `meniscus run --dt`): a partial pour lands and spills the same within 1% of the poured volume', () => {
    const doc = {
      title: 'partial pour',
      until_s: 8,
      containers: [
        { id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { volume_mL: 200, color: '#3a7bd5' } },
        { id: 'B', preset: 'beaker-250', position_mm: [140, 0, 0] },
      ],
      actions: [{ at_s: 0.5, pour: { from: 'A', into: 'B', tilt_deg: 70, for_s: 2 } }],
    };
    const res = [60, 90, 120, 240].map((hz) => {
      const run = new ExperimentRun(parseExperiment(JSON.stringify(doc), 'pour.json'), { dt: 1 / hz });
      run.runUntil(run.untilS);
      const r = run.report();
      return { landed: r.containers.B.volume_mL, spilled: r.totals.spilled_mL, left: r.containers.A.volume_mL };
    });
    const ref = res[3];
    const poured = 200 - ref.left;
    expect(poured).toBeGreaterThan(20);
    expect(ref.left).toBeGreaterThan(20);
    for (const r of res) {
      expect(Math.abs(r.landed - ref.landed)).toBeLessThan(0.01 * ref.landed);
      expect(Math.abs(r.spilled - ref.spilled)).toBeLessThan(0.01 * poured);
    }
  });
});

describe('exact volumes and free fall', () => {
  it('a tap of 40 mL/s for 10 s gives 400 mL within 1e-9, and nothing stays in flight once it has landed', () => {
    const dt = 1 / 120;
    const w = underTap('beaker-250', 0, 40, dt);
    for (let s = 0; s < 1200; s++) w.step();
    w.setFaucet('tap', false);
    for (let s = 0; s < 120; s++) w.step();
    expect(Math.abs(w.sourced - 400 * ML) / (400 * ML)).toBeLessThan(1e-9);
    // the beaker still trickles over its spout; once no particle is in the air, nothing is in flight
    let s = 0;
    while (w.particles.count > 0 && s++ < 120 * 60) w.step();
    expect(w.particles.count).toBe(0);
    expect(w.totals().inFlight).toBe(0);
    // the beaker (335 mL to its brim) overflowed: what it holds plus what spilled (and what still wets its outside) is the 400 mL
    expect(w.spilled).toBeGreaterThan(50 * ML);
    expect(Math.abs(w.container('C').volume + w.spilled + w.totals().onGlass - 400 * ML) / (400 * ML)).toBeLessThan(1e-9);
    expect(w.time).toBe(w.steps * dt);
  });

  it('a drop of 0.05 mL adds exactly 0.05 mL', () => {
    const w = new LiquidWorld();
    const c = w.addContainer({ id: 'C', shape: preset('beaker-100'), position: new Vec3(), orientation: new Quat(), volume_m3: 50 * ML });
    w.emit(new Vec3(0, 0.1, 0), new Vec3(), 0.05 * ML, [0, 0, 0]);
    for (let s = 0; s < 120; s++) w.step();
    expect(w.sourced).toBe(0.05 * ML);
    expect(Math.abs(c.volume - 50.05 * ML)).toBeLessThan(1e-18);
    expect(w.totals().inFlight).toBe(0);
  });

  it('a drop released at rest from 0.5 m reaches the bench after √(2h/g) (within one step) at any dt', () => {
    for (const dt of [1 / 60, 1 / 240]) {
      const w = new LiquidWorld({ dt });
      w.emit(new Vec3(0, 0.5, 0), new Vec3(), 0.02 * ML, [0, 0, 0]);
      let s = 0;
      while (w.spilled === 0 && s < 10000) {
        w.step();
        s++;
      }
      expect(Math.abs(s * dt - Math.sqrt((2 * 0.5) / G))).toBeLessThanOrEqual(dt);
    }
  });

  it('after a pour, with no particle in flight, in_flight is exactly 0 (no phantom remainder)', () => {
    const w = twoBeakers({}, 150);
    scriptedPour(w, 70, 1, 1.3);
    for (let s = 0; s < 240; s++) w.step();
    expect(w.particles.count).toBe(0);
    expect(w.totals().inFlight).toBe(0);
    expect(w.container('A').pending).toBe(0);
    expect(Math.abs(w.totals().drift)).toBeLessThan(1e-9 * 150 * ML);
  });
});

describe('a scripted tap through the experiment runner', () => {
  it('a faucet action of 40 mL/s for 10 s gives 400 mL within 1e-9 relative, and time is steps × dt', () => {
    const doc = {
      title: 'tap',
      until_s: 12,
      containers: [{ id: 'B', preset: 'beaker-600', position_mm: [-300, 0, 200] }],
      actions: [
        { at_s: 1, faucet: { on: true, flow_mL_s: 40 } },
        { at_s: 11, faucet: { on: false } },
      ],
    };
    const dt = 1 / 120;
    const run = new ExperimentRun(parseExperiment(JSON.stringify(doc), 'tap.json'), { dt });
    run.runUntil(run.untilS);
    const r = run.report();
    expect(Math.abs(r.totals.sourced_mL - 400) / 400).toBeLessThan(1e-9);
    expect(r.time_s).toBe(r.steps * dt);
  });
});
