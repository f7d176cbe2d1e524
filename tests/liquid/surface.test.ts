// The wave heightfield: reflection at walls, damping, volume-neutral waves, sloshing.
import { describe, expect, it } from 'vitest';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { CFL_SQ_TARGET, Heightfield } from '../../src/liquid/surface/heightfield';
import { makeWorld } from './helpers';

function square(n: number): Heightfield {
  const h = new Heightfield(n, 0.05);
  h.setRadius(1); // every cell active: a square tank with straight walls
  h.speed = 0.3;
  return h;
}

describe('wave heightfield', () => {
  it('takes the sub-steps the CFL limit needs', () => {
    const h = square(64);
    h.kick(32 + 64 * 32, 1e-4);
    h.step(1 / 30);
    const dtSub = 1 / 30 / h.lastSubsteps;
    expect(((h.speed * dtSub) / h.cell) ** 2).toBeLessThanOrEqual(CFL_SQ_TARGET + 1e-12);
    expect(h.lastSubsteps).toBeGreaterThan(1);
  });

  it('a pulse travels to the wall and reflects back', () => {
    const n = 80;
    const h = square(n);
    const row = 40;
    // a line pulse near the left wall, moving right
    for (let iz = 0; iz < n; iz++) {
      h.w[10 + n * iz] = 1e-3;
      h.wPrev[9 + n * iz] = 1e-3;
    }
    h.removeMean();
    const peakX = () => {
      let best = 0;
      let bx = 0;
      for (let ix = 0; ix < n; ix++) {
        const v = h.w[ix + n * row];
        if (v > best) {
          best = v;
          bx = ix;
        }
      }
      return bx;
    };
    const travel = (0.1 * 0.5) / h.speed; // half the tank width at speed v
    const xs: number[] = [];
    const dt = 1 / 240;
    for (let t = 0; t < travel * 3.2; t += dt) {
      h.step(dt);
      xs.push(peakX());
    }
    const maxX = Math.max(...xs);
    const iMax = xs.indexOf(maxX);
    expect(maxX).toBeGreaterThan(n - 8); // reached the right wall
    expect(xs[xs.length - 1]).toBeLessThan(maxX - 20); // and came back
    expect(iMax).toBeLessThan(xs.length - 10);
  });

  it('damping decays the wave energy, and waves never change the volume', () => {
    const h = square(48);
    h.kick(24 + 48 * 24, 2e-3);
    h.step(1 / 90);
    const e0 = h.energy();
    let maxMean = 0;
    for (let i = 0; i < 90 * 4; i++) {
      h.step(1 / 90);
      maxMean = Math.max(maxMean, Math.abs(h.mean()));
    }
    expect(h.energy()).toBeLessThan(e0 * 1e-2);
    expect(maxMean).toBeLessThan(1e-15);
  });
});

describe('sloshing', () => {
  // A glass of water set down sloshes for many seconds (boundary-layer damping,
  // e-folding ≈ 11 s for this beaker, tests/liquid/slosh.test.ts), not under one second;
  // after 60 s the slosh is gone.
  it('a shaken beaker sloshes, and one set down settles within a minute', () => {
    const w = makeWorld('beaker-250', 0.5);
    const c = w.container('C');
    const p = new Vec3();
    const q = new Quat();
    let peak = 0;
    for (let s = 0; s < 120 * 1.5; s++) {
      p.set(0.008 * Math.sin(2 * Math.PI * 3 * s * w.dt), 0, 0);
      w.setPose('C', p, q);
      w.step();
      peak = Math.max(peak, c.surface.rms());
    }
    expect(peak).toBeGreaterThan(0.5e-3); // a visible slosh, > 0.5 mm rms
    w.setPose('C', new Vec3(0, 0, 0), q);
    for (let s = 0; s < 120 * 4; s++) w.step();
    expect(c.surface.rms()).toBeGreaterThan(peak * 0.1); // still sloshing after 4 s
    for (let s = 0; s < 120 * 56; s++) w.step();
    expect(c.surface.rms()).toBeLessThan(peak * 0.02);
    expect(w.nanCount()).toBe(0);
  });
});
