// Properties of the liquid model over random pose scripts, presets and fill levels
// (fast-check): conservation, no NaN, volumes within capacity, surface mean zero.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PRESET_NAMES, preset } from '../../src/liquid/geometry/shape';
import { Quat, tiltQuat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { LiquidWorld } from '../../src/liquid/world';

const keyframe = fc.record({
  x: fc.double({ min: -0.3, max: 0.3, noNaN: true }),
  y: fc.double({ min: 0, max: 0.4, noNaN: true }),
  z: fc.double({ min: -0.3, max: 0.3, noNaN: true }),
  tilt: fc.double({ min: 0, max: Math.PI, noNaN: true }),
  az: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  steps: fc.integer({ min: 1, max: 40 }),
});

describe('liquid model properties', () => {
  it('conserves liquid, never NaN, keeps 0 ≤ volume ≤ capacity and the surface mean at zero', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...PRESET_NAMES),
        fc.constantFrom(...PRESET_NAMES),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.array(keyframe, { minLength: 1, maxLength: 6 }),
        (pa, pb, fa, fb, frames) => {
          const w = new LiquidWorld({ particleCapacity: 4000 });
          const sa = preset(pa);
          const sb = preset(pb);
          w.addContainer({ id: 'A', shape: sa, position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: fa * sa.profile.totalVolume, tracer: [1, 0, 0] });
          w.addContainer({ id: 'B', shape: sb, position: new Vec3(0.12, 0, 0), orientation: new Quat(), volume_m3: fb * sb.profile.totalVolume, tracer: [0, 0, 1] });
          const from = new Vec3();
          const to = new Vec3();
          const q = new Quat();
          const qa = new Quat();
          for (const f of frames) {
            to.set(f.x, f.y, f.z);
            tiltQuat(f.tilt, f.az, 0, q);
            for (let s = 1; s <= f.steps; s++) {
              const t = s / f.steps;
              qa.copy(w.container('A').orientation).slerp(q, t);
              w.setPose('A', new Vec3().copy(from).lerp(to, t), qa);
              w.step();
              for (const c of w.containers) {
                expect(c.volume).toBeGreaterThanOrEqual(0);
                expect(c.volume).toBeLessThanOrEqual(c.shape.profile.totalVolume * (1 + 1e-12));
                expect(Math.abs(c.surface.mean())).toBeLessThan(1e-12);
              }
            }
            from.copy(to);
          }
          const tot = w.totals();
          expect(Math.abs(tot.drift)).toBeLessThanOrEqual(1e-9 * Math.max(tot.initial, 1e-9));
          expect(w.nanCount()).toBe(0);
          const td = w.tracerDrift(new Float64Array(3));
          for (const v of td) expect(Math.abs(v)).toBeLessThanOrEqual(1e-9 * Math.max(tot.initial, 1e-9));
        },
      ),
      { numRuns: 40, seed: 20261214 },
    );
  });
});
