// Property (fast-check): over random scripts of pours in and out, swirls, diffusion, level
// changes and plane coupling, nothing becomes NaN and the colour sums move only by what the
// explicit inject / extract calls put in or took out (MODEL.md §3).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { InteriorPlane } from '../../src/liquid/colour/interior-plane';
import { SurfaceLattice } from '../../src/liquid/colour/surface-lattice';
import { diffusionBoost } from '../../src/liquid/vortex/diffusion-boost';
import { fillRankineFaceVelocity } from '../../src/liquid/vortex/rankine';
import { discMask } from './helpers';

const N = 12;
const D_CELL = 0.003;
const R = (N * D_CELL) / 2;

const colour = fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }));
const cell = fc.integer({ min: -2, max: N + 1 });
const op = fc.oneof(
  fc.record({ kind: fc.constant('inject' as const), ix: cell, iz: cell, layer: fc.integer({ min: 0, max: 2 }), dP: fc.double({ min: 0, max: 10, noNaN: true }), c: colour }),
  fc.record({ kind: fc.constant('extract' as const), ix: cell, iz: cell, dP: fc.double({ min: 0, max: 20, noNaN: true }) }),
  fc.record({ kind: fc.constant('stir' as const), omega: fc.double({ min: -40, max: 40, noNaN: true }), a: fc.double({ min: 0.001, max: 0.05, noNaN: true }), dt: fc.double({ min: 0, max: 0.2, noNaN: true }) }),
  fc.record({ kind: fc.constant('diffuse' as const), dt: fc.double({ min: 0, max: 0.3, noNaN: true }), omega: fc.double({ min: -40, max: 40, noNaN: true }) }),
  fc.record({ kind: fc.constant('level' as const), r: fc.double({ min: 0, max: R, noNaN: true }), level: fc.double({ min: -0.01, max: 0.05, noNaN: true }) }),
  fc.record({ kind: fc.constant('couple' as const), rate: fc.double({ min: 0, max: 100, noNaN: true }) }),
);

describe('colour conservation property', () => {
  it('random scripts: no NaN, ΣP and ΣQ change only through inject and extract', () => {
    fc.assert(
      fc.property(fc.array(op, { maxLength: 30 }), (script) => {
        const s = new SurfaceLattice({ nx: N, nz: N, cell: D_CELL, layers: 3, channels: 3, mask: discMask(N, D_CELL, R) });
        const p = new InteriorPlane({ radius: R, columns: N, rowHeight: 0.004, maxHeight: 0.05, channels: 3, level: 0.02 });
        s.fill(1, [1, 1, 1]);
        p.fill(1, [1, 1, 1]);
        const expP = [s.totalP(), p.totalP()];
        const expQ = [0, 1, 2].map((k) => s.totalQ(k) + p.totalQ(k));
        let scale = expP[0] + expP[1];
        const u = new Float64Array(N * N);
        const w = new Float64Array(N * N);
        const out = [0, 0, 0];
        for (const o of script) {
          switch (o.kind) {
            case 'inject': {
              const a = s.inject(o.ix, o.iz, o.layer, o.dP, o.c);
              const b = p.inject((o.ix - N / 2) * D_CELL, o.iz * 0.003, o.dP, o.c);
              expP[0] += a;
              expP[1] += b;
              for (let k = 0; k < 3; k++) expQ[k] += (a + b) * o.c[k];
              scale += a + b;
              break;
            }
            case 'extract': {
              const a = s.extract(o.ix, o.iz, o.dP, out);
              expP[0] -= a;
              for (let k = 0; k < 3; k++) expQ[k] -= a * out[k];
              const b = p.extract((o.ix - N / 2) * D_CELL, o.iz * 0.003, o.dP, out);
              expP[1] -= b;
              for (let k = 0; k < 3; k++) expQ[k] -= b * out[k];
              break;
            }
            case 'stir':
              fillRankineFaceVelocity(s.mask, N, N, D_CELL, R, R, o.omega / 2, o.a, u, w);
              s.advectFaces(u, w, o.dt);
              break;
            case 'diffuse':
              s.step(o.dt, 5e-5 * diffusionBoost(o.omega));
              p.step(o.dt, 5e-5 * diffusionBoost(o.omega));
              break;
            case 'level':
              s.remask(discMask(N, D_CELL, o.r));
              p.resize(o.level);
              break;
            case 'couple':
              p.couple(s, R, R, o.rate, 1 / 90);
              break;
          }
        }
        const tol = 1e-9 * Math.max(1, scale);
        expect(Math.abs(s.totalP() - expP[0])).toBeLessThan(tol);
        expect(Math.abs(p.totalP() - expP[1])).toBeLessThan(tol);
        for (let k = 0; k < 3; k++) expect(Math.abs(s.totalQ(k) + p.totalQ(k) - expQ[k])).toBeLessThan(tol);
        for (const v of s.weights) expect(v).toBeGreaterThanOrEqual(-tol);
        for (const arr of [s.weights, s.masses, p.lattice.weights, p.lattice.masses]) for (const v of arr) expect(Number.isFinite(v)).toBe(true);
        const m = s.mixedness();
        expect(m).toBeGreaterThanOrEqual(0);
        expect(m).toBeLessThanOrEqual(1);
        s.meanColour(out);
        for (const v of out) expect(Number.isFinite(v)).toBe(true);
        p.colourAt(0.001, 0.01, out);
        for (const v of out) expect(Number.isFinite(v)).toBe(true);
      }),
      { numRuns: 60 },
    );
  });
});
