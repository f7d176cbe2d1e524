// Buoyancy and displacement (docs/model.md "Beyond the paper: solids in the liquid"):
// ice floats with ρ_ice/ρ_water of its volume under the surface (Archimedes: the submerged
// volume is m/ρ_l), the level of a cylinder rises by exactly that volume over its cross-section,
// and the glass's level is the upright level of its liquid plus the submerged volume. Sinking
// bodies rest on the bottom; a cube dropped on an edge rights itself onto a face.
import { describe, expect, it } from 'vitest';
import { Vec3 } from '../../src/liquid/math/vec3';
import { Quat } from '../../src/liquid/math/quat';
import { ICE_DENSITY, LIQUID_DENSITY } from '../../src/liquid/solids/kinds';
import { addBody, glassWorld, run } from './helpers';

describe('ice floats', () => {
  it('with ρ_ice/ρ_water of its volume under the surface, and raises the level by m/(ρ_l·πR²)', () => {
    const R = 0.03;
    const w = glassWorld({ radius: R });
    const c = w.container('g');
    const level0 = c.level;
    // put it in at about its floating depth, so it settles without a splash
    const b = addBody(w, 'ice', 'ice', 0.02, level0 - 0.006);
    run(w, 6);
    let frac = 0;
    let rise = 0;
    let n = 0;
    run(w, 4, () => {
      frac += b.fraction;
      rise += c.level - level0;
      n++;
    });
    frac /= n;
    rise /= n;
    expect(frac).toBeGreaterThan((ICE_DENSITY / LIQUID_DENSITY) * 0.99);
    expect(frac).toBeLessThan((ICE_DENSITY / LIQUID_DENSITY) * 1.01);
    // Archimedes: the displaced volume weighs what the ice weighs
    const closed = b.mass / LIQUID_DENSITY / (Math.PI * R * R);
    expect(Math.abs(rise - closed) / closed).toBeLessThan(0.01);
    // and the glass's level is exactly its liquid plus the body's submerged volume
    expect(c.level).toBe(c.shape.profile.levelFor(c.volume + w.solids.displaced[0]));
    expect(c.volume).toBe(150e-6);
  });

  it('a cube let go tipped on an edge turns onto a face', () => {
    const w = glassWorld({ radius: 0.04 });
    const c = w.container('g');
    const q = new Quat().setAxisAngle(new Vec3(1, 0, 0.3), 0.6);
    const b = addBody(w, 'ice', 'ice', 0.02, c.level + 0.005, 0, 0, q);
    run(w, 10);
    // one of the cube's axes is vertical again (a face up)
    let best = 0;
    for (const axis of [new Vec3(1, 0, 0), new Vec3(0, 1, 0), new Vec3(0, 0, 1)]) {
      const v = b.orientation.rotate(axis, new Vec3());
      best = Math.max(best, Math.abs(v.y));
    }
    expect(best).toBeGreaterThan(Math.cos((6 * Math.PI) / 180));
    expect(b.fraction).toBeGreaterThan(0.85);
  });
});

describe('sinking bodies', () => {
  for (const [kind, size] of [
    ['marble', 0.008],
    ['zinc', 0.004],
  ] as const) {
    it(`a ${kind} sinks and rests on the bottom`, () => {
      const w = glassWorld();
      const c = w.container('g');
      const level0 = c.level;
      const b = addBody(w, kind, kind, size, c.level + 0.03);
      run(w, 4);
      expect(b.host).toBe(0);
      expect(b.position.y).toBeCloseTo(size / 2, 4);
      expect(b.velocity.length()).toBeLessThan(0.02);
      expect(b.fraction).toBe(1);
      // fully under: the level rises by its whole volume
      const V = (Math.PI / 6) * size ** 3;
      expect((c.level - level0) * Math.PI * 0.03 * 0.03).toBeCloseTo(V, 12);
    });
  }
});
