// Sleeping glasses (src/liquid/sleep.ts): a still glass stops costing sub-steps, wakes the very
// step anything touches it, and a run with sleeping gives the same results as one without.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { preset } from '../../src/liquid/geometry/shape';
import { Quat, tiltQuat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { worldReport } from '../../src/liquid/report';
import { restoreWorld, snapshotWorld, type WorldSnapshot } from '../../src/liquid/snapshot';
import { LiquidWorld } from '../../src/liquid/world';

const REST = new Quat().setAxisAngle(new Vec3(0, 0, 1), -Math.PI / 2);
const ROD_HOME = new Vec3(0.3, 0.004, 0.2);
const A_AT = new Vec3(0, 0, 0);
const B_AT = new Vec3(0.15, 0, 0);

/** Two beakers (A coloured, B clear), a rod lying on the bench, a marble chip on the bench and a stir bar in B. */
function bench(sleep: boolean): LiquidWorld {
  const w = new LiquidWorld({ sleep, gridN: 12, seed: 7 });
  w.addContainer({ id: 'A', shape: preset('beaker-250'), position: A_AT, orientation: new Quat(), volume_m3: 120e-6, tracer: [0.2, 0.4, 0.1] });
  w.addContainer({ id: 'B', shape: preset('beaker-100'), position: B_AT, orientation: new Quat(), volume_m3: 40e-6 });
  w.addRod({ id: 'rod', position: ROD_HOME, orientation: REST, radius: 0.003, length: 0.2 });
  w.addSolid({ id: 'chip', kind: 'marble', size: 0.008, position: new Vec3(-0.2, 0.004, 0.2) });
  w.addSolid({ id: 'bar', kind: 'stir-bar', size: 0.02, position: new Vec3(-0.25, 0.003, 0.2) });
  w.solids.dropInto(w.solids.body('bar')!, 1);
  return w;
}

let settled: WorldSnapshot | null = null;

/** The bench once its bar has settled in B, restored calm: every glass falls asleep within a few steps. */
function calmBench(sleep: boolean): LiquidWorld {
  if (!settled) {
    const w = bench(true);
    run(w, 600);
    settled = JSON.parse(JSON.stringify(snapshotWorld(w))) as WorldSnapshot;
  }
  const w = bench(sleep);
  restoreWorld(w, settled);
  return w;
}

function run(w: LiquidWorld, steps: number): void {
  for (let i = 0; i < steps; i++) w.step();
}

/** Runs until every glass sleeps (at most `limit` steps); returns the steps it took. */
function untilAsleep(w: LiquidWorld, limit = 20000): number {
  for (let i = 0; i < limit; i++) {
    if (w.sleepingCount() === w.containers.length) return i;
    w.step();
  }
  return limit;
}

function workSum(w: LiquidWorld): number {
  const k = w.work;
  return k.containerSteps + k.waveSubsteps + k.latticeSteps + k.filmSubsteps + k.solidSubsteps;
}

const _p = new Vec3();
const _v = new Vec3();
const _q = new Quat();

type Op =
  | { op: 'drop'; into: 0 | 1; mL: number }
  | { op: 'nudge'; glass: 0 | 1; dx: number }
  | { op: 'tilt'; glass: 0 | 1; deg: number; steps: number }
  | { op: 'rod'; glass: 0 | 1; steps: number }
  | { op: 'transfer'; from: 0 | 1; mL: number }
  | { op: 'dispense'; from: 0 | 1; mL: number }
  | { op: 'solid'; into: 0 | 1 }
  | { op: 'rest'; steps: number };

/** Applies one disturbance and steps through it (the same calls on either world). */
function apply(w: LiquidWorld, o: Op): void {
  const ids = ['A', 'B'];
  switch (o.op) {
    case 'drop': {
      const c = w.containers[o.into];
      w.emit(_p.copy(c.position).add(_v.set(0.004, 0.13, -0.003)), _v.set(0, -0.5, 0), o.mL * 1e-6, [1, 0.2, 0]);
      run(w, 40);
      return;
    }
    case 'nudge': {
      const c = w.containers[o.glass];
      w.setPose(ids[o.glass], _p.copy(c.position).add(_v.set(o.dx, 0, 0)), c.orientation);
      run(w, 2);
      return;
    }
    case 'tilt': {
      const c = w.containers[o.glass];
      const at = _p.copy(c.position);
      for (let i = 0; i < o.steps; i++) {
        tiltQuat(((o.deg * Math.PI) / 180) * Math.sin((Math.PI * i) / o.steps), 0, 0, _q);
        w.setPose(ids[o.glass], at, _q);
        w.step();
      }
      w.setPose(ids[o.glass], at, _q.identity());
      run(w, 2);
      return;
    }
    case 'rod': {
      const c = w.containers[o.glass];
      for (let i = 0; i < o.steps; i++) {
        const a = (2 * Math.PI * i) / 60;
        w.setPose('rod', _p.set(c.position.x + 0.012 * Math.cos(a), 0.01, c.position.z + 0.012 * Math.sin(a)), _q.identity());
        w.step();
      }
      w.setPose('rod', ROD_HOME, REST);
      run(w, 2);
      return;
    }
    case 'transfer':
      w.transfer(ids[o.from], ids[1 - o.from], o.mL * 1e-6);
      run(w, 2);
      return;
    case 'dispense': {
      const c = w.containers[o.from];
      w.dispense(ids[o.from], o.mL * 1e-6, _p.copy(c.position).add(_v.set(0.09, 0.05, 0)), _v.set(0, -0.3, 0));
      run(w, 60);
      return;
    }
    case 'solid':
      w.solids.dropInto(w.solids.body('chip')!, o.into);
      run(w, 60);
      return;
    case 'rest':
      run(w, o.steps);
  }
}

/** Everything a report shows, and the raw surfaces and solids under it. */
function state(w: LiquidWorld) {
  const r = worldReport(w);
  const d = r.diagnostics as Partial<typeof r.diagnostics>;
  delete d.step_ms_median;
  delete d.step_ms_p99;
  delete d.max_substeps;
  const heights = w.containers.map((c) => Array.from(c.surface.heights));
  const solids = w.solids.bodies.map((b) => b.toArray());
  const puddle = Array.from(w.wet.puddle.vol);
  return { r, heights, solids, puddle, volumes: w.containers.map((c) => c.volume) };
}

/** The largest difference between two values of the same shape, numbers by absolute difference. */
function maxDiff(a: unknown, b: unknown, path = ''): number {
  if (typeof a === 'number' && typeof b === 'number') return Object.is(a, b) ? 0 : Math.abs(a - b);
  if (Array.isArray(a) && Array.isArray(b)) {
    expect(a.length, path).toBe(b.length);
    let m = 0;
    for (let i = 0; i < a.length; i++) m = Math.max(m, maxDiff(a[i], b[i], `${path}.${i}`));
    return m;
  }
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    expect(Object.keys(a).sort(), path).toEqual(Object.keys(b).sort());
    let m = 0;
    for (const k of Object.keys(a)) m = Math.max(m, maxDiff((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], `${path}.${k}`));
    return m;
  }
  expect(a, path).toEqual(b);
  return 0;
}

describe('sleeping glasses', () => {
  it('a still glass falls asleep, and then its steps take no sub-steps at all', () => {
    const w = bench(true);
    apply(w, { op: 'drop', into: 0, mL: 0.05 });
    const took = untilAsleep(w);
    expect(took).toBeLessThan(20000);
    expect(w.solids.bodies.every((b) => b.asleep)).toBe(true);
    const before = { ...w.work };
    run(w, 600);
    expect(w.work).toEqual(before);
    // the same bench without sleeping keeps paying for its surfaces and solids
    const awake = bench(false);
    const a0 = workSum(awake);
    run(awake, 600);
    expect(workSum(awake) - a0).toBeGreaterThan(600 * 2);
  });

  // each acts at once: the glass is stepped in the very next step
  const causes: [string, (w: LiquidWorld) => void, 0 | 1][] = [
    ['a pose change', (w) => w.setPose('A', _p.set(0.001, 0, 0), new Quat()), 0],
    ['the rod dipped in it', (w) => w.setPose('rod', _p.set(0.01, 0.01, 0), new Quat()), 0],
    ['liquid transferred out', (w) => w.transfer('A', 'B', 1e-6), 0],
    ['liquid transferred in', (w) => w.transfer('A', 'B', 1e-6), 1],
    ['liquid dispensed from it', (w) => w.dispense('A', 1e-6, _p.set(0.3, 0.2, 0.3), _v.set(0, -0.3, 0)), 0],
    ['a solid dropped in', (w) => w.solids.dropInto(w.solids.body('chip')!, 0), 0],
    ['a solid in it taken by a hand', (w) => w.solids.hold(w.solids.body('bar')!, _p.set(0.15, 0.2, 0), new Quat()), 1],
    ['its stirrer turned on', (w) => w.solids.stirrerRpm.fill(300), 1],
    ['wake() (the lab: heat, a reaction)', (w) => w.containers[0].wake(), 0],
  ];
  for (const [name, touch, glass] of causes) {
    it(`wakes the step of ${name}`, () => {
      const w = bench(true);
      untilAsleep(w);
      const c = w.containers[glass];
      run(w, 10);
      expect(c.asleep).toBe(true);
      const steps0 = w.work.containerSteps;
      touch(w);
      w.step();
      // stepped (it sleeps again only after SLEEP_AFTER_STEPS steps at rest)
      expect(c.asleep).toBe(false);
      expect(w.work.containerSteps).toBeGreaterThan(steps0);
    });
  }

  // liquid that falls into a glass wakes it in the step it arrives, and not before
  const arrivals: [string, (w: LiquidWorld) => void][] = [
    ['a drop', (w) => w.emit(_p.set(0.004, 0.09, -0.003), _v.set(0, -0.5, 0), 0.05e-6, [1, 0, 0])],
    [
      'a stream from a tap',
      (w) => {
        w.addFaucet({ id: 'tap', position: new Vec3(0.01, 0.2, 0), flow: 5e-6 });
        w.setFaucet('tap', true);
      },
    ],
  ];
  for (const [name, start] of arrivals) {
    it(`${name} wakes its glass in the step it lands, and only then`, () => {
      const w = bench(true);
      untilAsleep(w);
      const a = w.containers[0];
      start(w);
      let landed = -1;
      for (let i = 0; i < 120 && landed < 0; i++) {
        const v0 = a.volume;
        w.step();
        if (a.volume !== v0) landed = i;
        else expect(a.asleep).toBe(true);
      }
      expect(landed).toBeGreaterThan(0);
      expect(a.asleep).toBe(false);
      expect(a.surface.sleeping).toBe(false);
    });
  }

  it('ice resting in a glass keeps melting when the lab warms the liquid, as it does without sleeping', () => {
    const worlds = [true, false].map((sleep) => {
      // too little water to float it: the cube rests on the bottom, still while the liquid is below 0 °C
      const w = new LiquidWorld({ sleep, gridN: 12 });
      w.addContainer({ id: 'C', shape: preset('beaker-100'), position: A_AT, orientation: new Quat(), volume_m3: 2e-6 });
      let T = -5;
      w.solids.heat = { temperature: () => T };
      w.addSolid({ id: 'ice', kind: 'ice', size: 0.015, position: new Vec3(-0.3, 0.0075, 0.2) });
      w.solids.dropInto(w.solids.body('ice')!, 0);
      run(w, 8000);
      T = 20;
      run(w, 240);
      return w;
    });
    const [on, off] = worlds;
    const ice = (w: LiquidWorld) => w.solids.body('ice')!;
    expect(ice(off).melted).toBeGreaterThan(0);
    expect(ice(on).melted).toBe(ice(off).melted);
    expect(on.containers[0].volume).toBe(off.containers[0].volume);
  });

  it('random disturbances give the same reports with and without sleeping, and conserve volume and colour', () => {
    const side = fc.constantFrom<0 | 1>(0, 1);
    const op: fc.Arbitrary<Op> = fc.oneof(
      fc.record({ op: fc.constant('drop' as const), into: side, mL: fc.double({ min: 0.05, max: 2, noNaN: true }) }),
      fc.record({ op: fc.constant('nudge' as const), glass: side, dx: fc.double({ min: -0.01, max: 0.01, noNaN: true }) }),
      fc.record({ op: fc.constant('tilt' as const), glass: side, deg: fc.double({ min: 2, max: 20, noNaN: true }), steps: fc.integer({ min: 10, max: 80 }) }),
      fc.record({ op: fc.constant('rod' as const), glass: side, steps: fc.integer({ min: 5, max: 120 }) }),
      fc.record({ op: fc.constant('transfer' as const), from: side, mL: fc.double({ min: 0.01, max: 5, noNaN: true }) }),
      fc.record({ op: fc.constant('dispense' as const), from: side, mL: fc.double({ min: 0.05, max: 1, noNaN: true }) }),
      fc.record({ op: fc.constant('solid' as const), into: side }),
      // a disturbed surface takes some 5000 steps (its damping time is about 5 s) to sleep
      fc.record({ op: fc.constant('rest' as const), steps: fc.integer({ min: 1, max: 7000 }) }),
    );
    let slept = 0;
    // disturbances that found a glass asleep
    let touched = 0;
    fc.assert(
      fc.property(fc.array(op, { minLength: 1, maxLength: 5 }), (ops) => {
        const on = calmBench(true);
        const off = calmBench(false);
        for (const o of ops) {
          if (o.op !== 'rest') touched += on.sleepingCount();
          apply(on, o);
          apply(off, o);
          const a = state(on);
          const b = state(off);
          expect(a.volumes).toEqual(b.volumes);
          expect(maxDiff(a, b)).toBeLessThanOrEqual(1e-12);
          slept += on.sleepingCount();
        }
        // conservation, against the world's own accounts of what came in
        const t = on.totals();
        expect(Math.abs(t.drift)).toBeLessThan(1e-15);
        const drift = on.tracerDrift(new Float64Array(on.tracers));
        for (const v of drift) expect(Math.abs(v)).toBeLessThan(1e-12);
        for (const c of on.containers) for (let k = 0; k < 3; k++) expect(c.mixing.totalQ(k) * 1e-6).toBeCloseTo(c.tracer[k], 12);
      }),
      { numRuns: 16, seed: 20261225 },
    );
    // the property means something only if glasses did sleep during it
    expect(slept).toBeGreaterThan(0);
    expect(touched).toBeGreaterThan(8);
  });
});
