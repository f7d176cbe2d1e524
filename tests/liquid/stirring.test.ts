// Stirring in the whole world: the rod from an experiment script makes a vortex that turns
// the way it was stirred, displaces liquid, mixes colour faster, and conserves colour mass.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseExperiment } from '../../src/experiment/index';
import { ExperimentRun } from '../../src/lab/experiment-run';
import { preset } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { LiquidWorld } from '../../src/liquid/world';

function run(doc: unknown, until?: number): ExperimentRun {
  const r = new ExperimentRun(parseExperiment(JSON.stringify(doc), 'test.json'));
  r.runUntil(until ?? r.untilS);
  return r;
}

const beakerWithColours = (stir: null | 'cw' | 'ccw', until = 40) => ({
  title: 'mix',
  until_s: until,
  containers: [
    { id: 'B', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { volume_mL: 120, color: '#1f5fd6' } },
    { id: 'Y', preset: 'beaker-100', position_mm: [-130, 0, 0], contents: { volume_mL: 40, color: '#e8d12a' } },
  ],
  actions: [
    { at_s: 0.2, pour: { from: 'Y', into: 'B', tilt_deg: 115, for_s: 2.5 } },
    ...(stir ? [{ at_s: 6, stir: { in: 'B', turns_per_s: 1.5, direction: stir, radius_mm: 16, for_s: until - 7 } }] : []),
  ],
});

describe('the stirring rod in a beaker', () => {
  it('stirring counter-clockwise (seen from above) makes a ccw vortex, clockwise a cw one', () => {
    for (const dir of ['ccw', 'cw'] as const) {
      const r = run(beakerWithColours(dir, 12), 11);
      const v = r.report().containers.B.vortex;
      expect(v.direction).toBe(dir);
      expect(v.omega).toBeGreaterThan(1);
      expect(v.dip_mm).toBeGreaterThan(0);
    }
  });

  it('the dipped rod raises the level by its submerged volume', () => {
    const w = new LiquidWorld();
    const c = w.addContainer({ id: 'B', shape: preset('cylinder-70'), position: new Vec3(), orientation: new Quat(), volume_m3: 150e-6 });
    w.addRod({ id: 'rod', position: new Vec3(0.3, 0.2, 0), orientation: new Quat(), radius: 0.004, length: 0.2 });
    w.step();
    const before = c.level;
    w.setPose('rod', new Vec3(0.01, c.shape.wall + 0.005, 0), new Quat());
    for (let i = 0; i < 3; i++) w.step();
    const submerged = before - 0.005;
    const area = Math.PI * 0.035 ** 2;
    const rise = (Math.PI * 0.004 ** 2 * submerged) / area;
    expect(c.level - before).toBeGreaterThan(rise * 0.9);
    expect(c.level - before).toBeLessThan(rise * 1.25);
    expect(c.volume).toBeCloseTo(150e-6, 15);
  });

  it('stirring mixes at least twice as fast: time to 95% mixedness', () => {
    const timeTo95 = (stir: 'ccw' | null) => {
      const r = new ExperimentRun(parseExperiment(JSON.stringify(beakerWithColours(stir, 80)), 't.json'));
      r.runUntil(6);
      const start = r.time;
      while (r.time < 80) {
        r.runUntil(r.time + 0.25);
        if (r.report().containers.B.mixedness >= 0.95) return r.time - start;
      }
      return Number.POSITIVE_INFINITY;
    };
    const still = timeTo95(null);
    const stirred = timeTo95('ccw');
    expect(stirred).toBeLessThan(Number.POSITIVE_INFINITY);
    expect(stirred).toBeLessThanOrEqual(still / 2);
  }, 120_000);

  it('colour mass on each lattice is conserved: what is there = initial + injected − extracted', () => {
    const r = run(beakerWithColours('ccw', 14));
    for (const id of ['B', 'Y']) {
      const c = r.world.container(id);
      const m = r.report().containers[id].color_mass;
      const initial = r.experiment.containers.find((x) => x.id === id)!.contents.volume * 1e6;
      expect(m.P).toBeCloseTo(initial + m.injected_P - m.extracted_P, 9);
      expect(m.P).toBeCloseTo(c.volume * 1e6, 6);
      // the surface lattice and the interior plane share the liquid half and half
      expect(m.surface_P).toBeCloseTo(m.plane_P, 6);
      // the container's colour amounts are the lattices' colour mass
      for (let k = 0; k < 3; k++) {
        expect(c.tracer[k] * 1e6).toBeCloseTo(m.Q[k], 6);
        expect(m.surface_Q[k] + m.plane_Q[k]).toBeCloseTo(m.Q[k], 9);
      }
    }
  });
});

describe('property: random pour and stir scripts', () => {
  it('no NaN; volume and colour mass conserved', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 10, max: 240 }),
        fc.integer({ min: 5, max: 90 }),
        fc.integer({ min: 30, max: 150 }),
        fc.constantFrom('cw', 'ccw'),
        fc.double({ min: 0.3, max: 3, noNaN: true }),
        fc.integer({ min: 3, max: 30 }),
        (volA, volB, tilt, dir, turns, radius) => {
          const doc = {
            title: 'p',
            until_s: 9,
            containers: [
              { id: 'A', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { volume_mL: volA, color: '#c02040' } },
              { id: 'B', preset: 'beaker-250', position_mm: [150, 0, 0], contents: { volume_mL: volB, color: '#2040c0' } },
            ],
            actions: [
              { at_s: 0.1, pour: { from: 'A', into: 'B', tilt_deg: tilt, for_s: 1.5 } },
              { at_s: 5, stir: { in: 'B', turns_per_s: turns, direction: dir, radius_mm: radius, for_s: 3 } },
            ],
          };
          const r = run(doc);
          const rep = r.report();
          expect(rep.diagnostics.nan_count).toBe(0);
          expect(Math.abs(rep.totals.drift_mL)).toBeLessThanOrEqual(1e-9 * rep.totals.initial_mL);
          const td = r.world.tracerDrift(new Float64Array(3));
          for (const v of td) expect(Math.abs(v)).toBeLessThan(1e-12);
        },
      ),
      { numRuns: 8, seed: 7 },
    );
  }, 120_000);
});
