// The lattices' and the waves' sub-steps against MODEL.md's update rules written out plainly
// (§2 the leapfrog wave step with mirrored walls and the mean held at zero; §3 the FTCS step of
// P and Q with mirrored neighbours, and the donor-cell fluxes face by face). The model's kernels
// walk runs of open cells, several layers at a time, with rotating buffers; whatever the mask
// (holes, one-cell rows, a single open cell), every value must be the same double as the plain
// rule's: a re-ordering that rounds differently would make replays drift.
import { describe, expect, it } from 'vitest';
import { SurfaceLattice } from '../../src/liquid/colour/surface-lattice';
import * as pm from '../../src/liquid/math/portable';
import { CFL_SQ_TARGET, Heightfield } from '../../src/liquid/surface/heightfield';

/** a deterministic pseudo-random sequence in [0, 1) */
function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s * 1664525 + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

/** an irregular mask: a disc with holes, a notch and a lone cell */
function raggedMask(n: number, r: () => number): Uint8Array {
  const m = new Uint8Array(n * n);
  for (let iz = 0; iz < n; iz++) {
    for (let ix = 0; ix < n; ix++) {
      const x = ix + 0.5 - n / 2;
      const z = iz + 0.5 - n / 2;
      m[ix + n * iz] = x * x + z * z <= (n / 2 - 0.5) ** 2 && r() > 0.12 ? 1 : 0;
    }
  }
  m[0] = 1; // a lone open cell in a corner
  return m;
}

function sameBits(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let bad = 0;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) bad++;
  return bad;
}

/** MODEL.md §3 FTCS, one sub-step, every field: f⁺ = f + λx(E + W − 2f) + λz(N + S − 2f) + λy(U + D − 2f) */
function ftcs(src: Float64Array, mask: Uint8Array, nx: number, nz: number, layers: number, fields: number, lx: number, lz: number, ly: number): Float64Array {
  const out = src.slice();
  const n2 = nx * nz;
  const on = (ix: number, iz: number) => ix >= 0 && iz >= 0 && ix < nx && iz < nz && mask[ix + nx * iz] === 1;
  for (let f = 0; f < fields; f++) {
    for (let l = 0; l < layers; l++) {
      for (let iz = 0; iz < nz; iz++) {
        for (let ix = 0; ix < nx; ix++) {
          if (!on(ix, iz)) continue;
          const at = (x: number, z: number, y: number) => src[f * n2 * layers + n2 * y + x + nx * z];
          const c = at(ix, iz, l);
          const E = on(ix + 1, iz) ? at(ix + 1, iz, l) : c;
          const W = on(ix - 1, iz) ? at(ix - 1, iz, l) : c;
          const N = on(ix, iz + 1) ? at(ix, iz + 1, l) : c;
          const S = on(ix, iz - 1) ? at(ix, iz - 1, l) : c;
          const U = l > 0 ? at(ix, iz, l - 1) : c;
          const D = l < layers - 1 ? at(ix, iz, l + 1) : c;
          out[f * n2 * layers + n2 * l + ix + nx * iz] = c + lx * (E + W - 2 * c) + lz * (N + S - 2 * c) + ly * (U + D - 2 * c);
        }
      }
    }
  }
  return out;
}

/** MODEL.md §3 donor-cell advection, face by face: all x-faces, then all z-faces, in row-major order */
function donorCell(src: Float64Array, mask: Uint8Array, nx: number, nz: number, layers: number, fields: number, cx: Float64Array, cz: Float64Array): Float64Array {
  const out = src.slice();
  const n2 = nx * nz;
  for (let f = 0; f < fields; f++) {
    for (let l = 0; l < layers; l++) {
      const o = f * n2 * layers + n2 * l;
      for (let iz = 0; iz < nz; iz++) {
        for (let ix = 0; ix + 1 < nx; ix++) {
          const i = ix + nx * iz;
          if (!mask[i] || !mask[i + 1]) continue;
          const c = cx[i];
          const flux = c > 0 ? c * src[o + i] : c * src[o + i + 1];
          out[o + i] -= flux;
          out[o + i + 1] += flux;
        }
      }
      for (let iz = 0; iz + 1 < nz; iz++) {
        for (let ix = 0; ix < nx; ix++) {
          const i = ix + nx * iz;
          if (!mask[i] || !mask[i + nx]) continue;
          const c = cz[i];
          const flux = c > 0 ? c * src[o + i] : c * src[o + i + nx];
          out[o + i] -= flux;
          out[o + i + nx] += flux;
        }
      }
    }
  }
  return out;
}

/** P then the colour masses, as one array laid out field-major like the reference wants */
function fieldsOf(l: SurfaceLattice): Float64Array {
  const out = new Float64Array(l.n3 * (1 + l.channels));
  out.set(l.weights, 0);
  out.set(l.masses, l.n3);
  return out;
}

describe('colour lattice kernels', () => {
  for (const layers of [1, 2, 3]) {
    it(`diffusion and advection on ${layers} layer(s) of a ragged mask are the plain rules, bit for bit`, () => {
      const r = rng(17 + layers);
      const n = 13;
      const d = 0.002;
      const mask = raggedMask(n, r);
      const l = new SurfaceLattice({ nx: n, nz: n, cell: d, layers, channels: 3, mask });
      l.fill(1, [0.5, 0.2, 0.9]);
      for (let k = 0; k < 40; k++) l.inject(Math.floor(r() * n), Math.floor(r() * n), Math.floor(r() * layers), r() * 3, [r(), r(), r()]);
      // one diffusion sub-step (2Σλ ≤ 0.8): λ = DΔt/d² exactly
      const D = 1e-4;
      const dt = (0.1 * d * d) / D;
      const lam = (D * dt) / (d * d);
      const want = ftcs(fieldsOf(l), mask, n, n, layers, 4, lam, lam, layers > 1 ? lam : 0);
      l.step(dt, D);
      expect(l.lastSubsteps).toBe(1);
      expect(sameBits(fieldsOf(l), want)).toBe(0);
      // one advection sub-step of a random face field, both signs (Courant ≤ 0.5)
      const u = new Float64Array(n * n).map(() => (r() - 0.5) * 0.02);
      const w = new Float64Array(n * n).map(() => (r() - 0.5) * 0.02);
      const adt = 0.02;
      const cx = u.map((v) => v * (adt / d));
      const cz = w.map((v) => v * (adt / d));
      const want2 = donorCell(fieldsOf(l), mask, n, n, layers, 4, cx, cz);
      l.advectFaces(u, w, adt);
      expect(l.lastAdvectSubsteps).toBe(1);
      expect(sameBits(fieldsOf(l), want2)).toBe(0);
    });
  }
});

describe('wave kernel', () => {
  for (const radius of [0.0007, 0.009, 0.016]) {
    it(`the leapfrog sub-steps on a disc of radius ${radius * 1e3} mm are the plain rule, bit for bit`, () => {
      const r = rng(5);
      const n = 16;
      const h = new Heightfield(n, 0.016);
      h.setRadius(radius);
      h.speed = 0.4;
      const mask = h.mask;
      let w = new Float64Array(n * n);
      let wPrev = new Float64Array(n * n);
      for (let i = 0; i < n * n; i++) {
        if (!mask[i]) continue;
        w[i] = (r() - 0.5) * 1e-3;
        wPrev[i] = w[i] + (r() - 0.5) * 1e-4;
      }
      h.w.set(w);
      h.wPrev.set(wPrev);
      const dt = 1 / 120;
      const subs = Math.max(1, Math.ceil((h.speed * dt) / (h.cell * Math.sqrt(CFL_SQ_TARGET))));
      const sub = dt / subs;
      const c2 = pm.pow((h.speed * sub) / h.cell, 2);
      const damp = pm.exp(-sub / Math.max(1e-3, h.dampingTime));
      const on = (ix: number, iz: number) => ix >= 0 && iz >= 0 && ix < n && iz < n && mask[ix + n * iz] === 1;
      let active = 0;
      for (let i = 0; i < n * n; i++) active += mask[i];
      for (let step = 0; step < 3; step++) {
        h.step(dt);
        for (let s = 0; s < subs; s++) {
          const next = new Float64Array(n * n);
          let sum = 0;
          for (let iz = 0; iz < n; iz++) {
            for (let ix = 0; ix < n; ix++) {
              const i = ix + n * iz;
              if (!mask[i]) continue;
              const zc = w[i];
              const E = on(ix + 1, iz) ? w[i + 1] : zc;
              const W = on(ix - 1, iz) ? w[i - 1] : zc;
              const N = on(ix, iz + 1) ? w[i + n] : zc;
              const S = on(ix, iz - 1) ? w[i - n] : zc;
              let z = zc + damp * (zc - wPrev[i]) + c2 * (E + W + N + S - 4 * zc);
              z = Math.min(h.limit, Math.max(-h.limit, z));
              next[i] = z;
              sum += z;
            }
          }
          const mean = sum / active;
          const p = new Float64Array(n * n);
          const c = new Float64Array(n * n);
          for (let i = 0; i < n * n; i++) {
            if (!mask[i]) continue;
            p[i] = w[i] - mean;
            c[i] = next[i] - mean;
          }
          wPrev = p;
          w = c;
        }
        // heights: w (no slope, no extra field) less its mean over the open cells, 0 on the walls
        let hs = 0;
        for (let i = 0; i < n * n; i++) if (mask[i]) hs += w[i];
        const hm = hs / active;
        const heights = w.map((v, i) => (mask[i] ? v - hm : 0));
        expect(sameBits(h.w, w)).toBe(0);
        expect(sameBits(h.wPrev, wPrev)).toBe(0);
        expect(sameBits(h.heights, heights)).toBe(0);
      }
    });
  }
});
