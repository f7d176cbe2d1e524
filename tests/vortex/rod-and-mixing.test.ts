// The rod's wake and displaced volume, and "stirring mixes faster" at the module level
// (MODEL.md §4: while stirring, colour diffusion runs faster; the colour also swirls).
import { describe, expect, it } from 'vitest';
import { SurfaceLattice, VISUAL_DIFFUSIVITY } from '../../src/liquid/colour/surface-lattice';
import { diffusionBoost, MAX_BOOST } from '../../src/liquid/vortex/diffusion-boost';
import { fillRankineFaceVelocity } from '../../src/liquid/vortex/rankine';
import { applyRodWake, rodSubmergedVolume } from '../../src/liquid/vortex/rod-wake';
import { discMask } from '../colour/helpers';

describe('the glass rod', () => {
  it('displaces a cylinder of its radius times the submerged depth', () => {
    expect(rodSubmergedVolume(0.003, 0.04)).toBeCloseTo(Math.PI * 9e-6 * 0.04, 18);
    expect(rodSubmergedVolume(0.003, -0.01)).toBe(0);
    expect(rodSubmergedVolume(Number.NaN, 0.01)).toBe(0);
  });

  it('heaps liquid ahead of the moving rod and lowers it behind, adding no volume', () => {
    const n = 32;
    const d = 0.002;
    const mask = discMask(n, d, 0.032);
    const z = new Float64Array(n * n);
    const touched = applyRodWake(z, mask, n, n, d, 0.032, 0.032, 0.2, 0, 0.003, 1 / 90);
    expect(touched).toBeGreaterThan(10);
    const ahead = z[18 + n * 15];
    const behind = z[13 + n * 15];
    expect(ahead).toBeGreaterThan(0);
    expect(behind).toBeLessThan(0);
    let s = 0;
    for (let i = 0; i < n * n; i++) s += z[i];
    expect(Math.abs(s)).toBeLessThan(1e-18);
    // a teleport (absurd speed) is clamped, not a splash
    const z2 = new Float64Array(n * n);
    applyRodWake(z2, mask, n, n, d, 0.032, 0.032, 1e6, 0, 0.003, 1 / 90);
    for (const v of z2) expect(Math.abs(v)).toBeLessThan(0.005);
    expect(applyRodWake(z2, mask, n, n, d, Number.NaN, 0.03, 1, 0, 0.003, 1 / 90)).toBe(0);
  });
});

describe('stirring mixes faster', () => {
  it('diffusionBoost is 1 at rest, grows with |ω|, and is capped', () => {
    expect(diffusionBoost(0)).toBe(1);
    expect(diffusionBoost(-8)).toBe(diffusionBoost(8));
    expect(diffusionBoost(8)).toBeGreaterThan(2);
    expect(diffusionBoost(1e9)).toBe(MAX_BOOST);
    expect(diffusionBoost(Number.NaN)).toBe(1);
  });

  /** seconds until a red blob in white liquid reaches 95% mixedness */
  function timeTo95(omega: number, boost = true): number {
    const n = 32;
    const d = 0.002;
    const R = (n * d) / 2;
    const l = new SurfaceLattice({ nx: n, nz: n, cell: d, layers: 2, channels: 3, mask: discMask(n, d, R) });
    l.fill(1, [1, 1, 1]);
    for (let iz = 14; iz <= 17; iz++) for (let ix = 22; ix <= 25; ix++) l.inject(ix, iz, 0, 3, [1, 0, 0]);
    const u = new Float64Array(n * n);
    const w = new Float64Array(n * n);
    const a = 0.012;
    fillRankineFaceVelocity(l.mask, n, n, d, R, R, omega / 2, a, u, w);
    const dt = 1 / 30;
    const D = VISUAL_DIFFUSIVITY * (boost ? diffusionBoost(omega) : 1);
    for (let t = 0; t < 600; t += dt) {
      if (l.mixedness() >= 0.95) return t;
      if (omega !== 0) l.advectFaces(u, w, dt);
      l.step(dt, D);
    }
    return Number.POSITIVE_INFINITY;
  }

  it('a blob reaches 95% mixedness in at most half the time when stirred (ω = 10/s)', () => {
    const still = timeTo95(0);
    const stirred = timeTo95(10);
    expect(Number.isFinite(still)).toBe(true);
    expect(still).toBeGreaterThan(5);
    expect(stirred).toBeLessThanOrEqual(0.5 * still);
  });

  it('the swirl alone (advection, no boost) already mixes faster than standing still', () => {
    expect(timeTo95(10, false)).toBeLessThan(0.7 * timeTo95(0));
  });
});
