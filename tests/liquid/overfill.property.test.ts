// Properties (fast-check) over random taps, fills and shakes of upright glasses:
// no glass holds more than its capacity plus the bulge for longer than 0.5 s (overfill.ts, the
// `?ea` bound), volume is conserved to 1e-9 at every step, and a run is deterministic.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { preset } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { OverfillWatch } from '../../src/liquid/overfill';
import { worldReport } from '../../src/liquid/report';
import { LiquidWorld } from '../../src/liquid/world';

const NAMES = ['beaker-250', 'beaker-100', 'cylinder-70', 'test-tube', 'graduated-cylinder-100', 'erlenmeyer-250'] as const;

const scenario = fc.record({
  name: fc.constantFrom(...NAMES),
  fill: fc.double({ min: 0.6, max: 1, noNaN: true }),
  flow_mL_s: fc.double({ min: 5, max: 200, noNaN: true }),
  tapOn: fc.double({ min: 0, max: 1, noNaN: true }),
  tapFor: fc.double({ min: 0, max: 2, noNaN: true }),
  shakeMm: fc.double({ min: 0, max: 8, noNaN: true }),
  shakeHz: fc.double({ min: 0.5, max: 4, noNaN: true }),
  dt: fc.constantFrom(1 / 60, 1 / 90, 1 / 120),
});

type Scenario = typeof scenario extends fc.Arbitrary<infer T> ? T : never;

function simulate(s: Scenario, onStep?: (w: LiquidWorld) => void): LiquidWorld {
  const w = new LiquidWorld({ dt: s.dt, particleCapacity: 6000 });
  const shape = preset(s.name);
  w.addContainer({ id: 'C', shape, position: new Vec3(), orientation: new Quat(), volume_m3: s.fill * shape.profile.totalVolume, tracer: [0.3, 0.2, 0.1] });
  w.addFaucet({ id: 'tap', position: new Vec3(0, shape.profile.height + 0.08, 0), flow: s.flow_mL_s * 1e-6 });
  const p = new Vec3();
  const q = new Quat();
  const steps = Math.round(3 / s.dt);
  for (let i = 0; i < steps; i++) {
    const t = i * s.dt;
    w.setFaucet('tap', t >= s.tapOn && t < s.tapOn + s.tapFor);
    p.set(s.shakeMm * 1e-3 * Math.sin(2 * Math.PI * s.shakeHz * t), 0, 0);
    w.setPose('C', p, q);
    w.step();
    onStep?.(w);
  }
  return w;
}

describe('overfill, conservation and determinism', () => {
  it('no upright glass holds more than capacity + bulge (+ the inflow head) for over 0.5 s; volume conserved to 1e-9; no NaN', () => {
    let overflowed = 0;
    fc.assert(
      fc.property(scenario, (s) => {
        const watch = new OverfillWatch();
        let worst: { id: string; excess: number } | null = null;
        let maxDrift = 0;
        let over = false;
        const w = simulate(s, (world) => {
          worst ??= watch.update(world.containers, world.dt);
          over ||= world.containers[0].volume > world.containers[0].capacity;
          const t = world.totals();
          maxDrift = Math.max(maxDrift, Math.abs(t.drift) / Math.max(1e-12, t.initial + t.sourced));
        });
        expect(worst).toBeNull();
        expect(maxDrift).toBeLessThan(1e-9);
        expect(w.nanCount()).toBe(0);
        if (over) overflowed++;
      }),
      { numRuns: 24, seed: 11 },
    );
    // the scenarios do reach the brim (else the bound was never tested)
    expect(overflowed).toBeGreaterThan(4);
  });

  it('the same scenario gives the same report, bit for bit', () => {
    fc.assert(
      fc.property(scenario, (s) => {
        const strip = (w: LiquidWorld) => {
          const r = worldReport(w);
          return JSON.stringify({ ...r, diagnostics: { ...r.diagnostics, step_ms_median: 0, step_ms_p99: 0 } });
        };
        expect(strip(simulate(s))).toBe(strip(simulate(s)));
      }),
      { numRuns: 6, seed: 12 },
    );
  });

  it('the watch does see an overfull glass (the bound can fail)', () => {
    const w = new LiquidWorld();
    const c = w.addContainer({ id: 'C', shape: preset('beaker-100'), position: new Vec3(), orientation: new Quat(), volume_m3: 60e-6 });
    const watch = new OverfillWatch();
    let seen: { id: string; excess: number } | null = null;
    for (let i = 0; i < 120; i++) {
      w.step();
      c.volume = c.capacity + 20e-6; // forced past the brim each step, as the old spout-only outflow left it
      c.updatePlane();
      seen ??= watch.update(w.containers, w.dt);
    }
    expect(seen?.id).toBe('C');
  });
});
