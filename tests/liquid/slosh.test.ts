// The first sloshing mode of a cylinder against ω² = g k tanh(kh), k = 1.8412/R, and
// its e-folding time against the Stokes-layer estimate computed here by quadrature; the
// spin-down of a stirred glass against h/√(νΩ); the surface stays stable.
import { describe, expect, it } from 'vitest';
import { cylinder, preset } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { LiquidWorld } from '../../src/liquid/world';
import { NU, besselJ, sloshOmega, stokesDecayRate } from './closed-forms';

const HZ = 240;

/** A glass nudged 3 mm sideways, then left: the first mode's amplitude (projection on J₁(kr)cosθ) over time. */
function ringDown(shape: ReturnType<typeof cylinder>, volume: number, seconds: number): { t: number[]; a: number[]; nan: number; maxAbs: number } {
  const w = new LiquidWorld({ dt: 1 / HZ });
  const c = w.addContainer({ id: 'C', shape, position: new Vec3(), orientation: new Quat(), volume_m3: volume });
  const g = c.surface;
  const R = g.radius;
  const k = 1.8412 / R;
  const n = g.nx;
  const basis = new Float64Array(n * n);
  for (let iz = 0; iz < n; iz++)
    for (let ix = 0; ix < n; ix++) {
      const r = Math.hypot(g.xs[ix], g.zs[iz]);
      basis[ix + n * iz] = r > 0 ? besselJ(1, k * r) * (g.xs[ix] / r) : 0;
    }
  const p = new Vec3();
  const q = new Quat();
  const t: number[] = [];
  const a: number[] = [];
  let maxAbs = 0;
  for (let s = 0; s < HZ * seconds; s++) {
    const time = s / HZ;
    p.set(time < 0.1 ? (0.003 * (1 - Math.cos((Math.PI * time) / 0.1))) / 2 : 0.003, 0, 0);
    w.setPose('C', p, q);
    w.step();
    let sum = 0;
    for (let i = 0; i < n * n; i++) if (g.mask[i]) sum += g.heights[i] * basis[i];
    t.push(time);
    a.push(sum);
    for (let i = 0; i < n * n; i++) maxAbs = Math.max(maxAbs, Math.abs(g.heights[i]));
  }
  return { t, a, nan: w.nanCount(), maxAbs };
}

/** Upward zero crossings after `from` s, interpolated. */
function crossings(t: number[], a: number[], from: number): number[] {
  const out: number[] = [];
  for (let s = 1; s < a.length; s++) if (t[s] > from && a[s - 1] < 0 && a[s] >= 0) out.push(t[s - 1] + (t[s] - t[s - 1]) * (a[s - 1] / (a[s - 1] - a[s])));
  return out;
}

/** e-folding time of the amplitude: least squares of ln(peak |a| per period) against time. */
function eFolding(t: number[], a: number[], cross: number[]): number {
  const xs: number[] = [];
  const ys: number[] = [];
  for (let j = 0; j + 1 < cross.length; j++) {
    let m = 0;
    for (let s = 0; s < a.length; s++) if (t[s] >= cross[j] && t[s] < cross[j + 1]) m = Math.max(m, Math.abs(a[s]));
    xs.push(0.5 * (cross[j] + cross[j + 1]));
    ys.push(Math.log(m));
  }
  const mx = xs.reduce((u, v) => u + v, 0) / xs.length;
  const my = ys.reduce((u, v) => u + v, 0) / ys.length;
  let sxy = 0;
  let sxx = 0;
  for (let j = 0; j < xs.length; j++) {
    sxy += (xs[j] - mx) * (ys[j] - my);
    sxx += (xs[j] - mx) ** 2;
  }
  return -sxx / sxy;
}

describe('the first sloshing mode', () => {
  const R = 0.035;
  for (const h of [0.01, 0.025, 0.05, 0.08]) {
    it(`of a cylinder R = 35 mm at depth ${h * 1000} mm: period within 3% of 2π/√(g k tanh kh), e-folding within ×2 of the Stokes-layer estimate`, () => {
      const r = ringDown(cylinder({ radius: R, height: 0.1 }), Math.PI * R * R * h, 8);
      const cross = crossings(r.t, r.a, 0.5);
      const T = (cross[cross.length - 1] - cross[0]) / (cross.length - 1);
      const Tclosed = (2 * Math.PI) / sloshOmega(R, h);
      expect(Math.abs(T / Tclosed - 1)).toBeLessThan(0.03);
      const tau = eFolding(r.t, r.a, cross);
      const estimate = 1 / stokesDecayRate(R, h);
      expect(tau).toBeGreaterThan(estimate / 2);
      expect(tau).toBeLessThan(estimate * 2);
      // water in a clean glass keeps sloshing for many seconds
      expect(tau).toBeGreaterThan(3);
      expect(r.nan).toBe(0);
      expect(r.maxAbs).toBeLessThan(0.01);
    });
  }

  it('a beaker-250 half full: e-folding within ×2 of the estimate for its radius and depth', () => {
    const shape = preset('beaker-250');
    const r = ringDown(shape, 150e-6, 10);
    const cross = crossings(r.t, r.a, 0.5);
    const R = 0.0335;
    const h = 150e-6 / (Math.PI * R * R); // the heel is 3 mm: close enough for a factor-2 estimate
    const tau = eFolding(r.t, r.a, cross);
    const estimate = 1 / stokesDecayRate(R, h);
    expect(tau).toBeGreaterThan(estimate / 2);
    expect(tau).toBeLessThan(estimate * 2);
  });
});

describe('spin-down of a stirred glass', () => {
  it('after stirring stops, |Ω| e-folds in a time within ×2 of h/√(νΩ₀); the dip and the spiral waves are there while it turns', () => {
    const w = new LiquidWorld();
    const R = 0.035;
    const c = w.addContainer({ id: 'C', shape: cylinder({ radius: R, height: 0.1 }), position: new Vec3(), orientation: new Quat(), volume_m3: Math.PI * R * R * 0.05 });
    w.addRod({ id: 'rod', position: new Vec3(0.3, 0.3, 0), orientation: new Quat(), radius: 0.003, length: 0.2 });
    const q = new Quat();
    const p = new Vec3();
    // stir: the rod's tip 15 mm from the axis, 1.5 turns per second, for 6 s
    for (let s = 0; s < 120 * 6; s++) {
      const th = 2 * Math.PI * 1.5 * (s / 120);
      p.set(0.015 * Math.cos(th), c.shape.wall + 0.01, -0.015 * Math.sin(th));
      w.setPose('rod', p, q);
      w.step();
    }
    const rep = c.stirring.report();
    expect(rep.direction).toBe('ccw');
    expect(rep.dip_mm).toBeGreaterThan(0.3);
    expect(Math.max(...c.stirring.spiral.heights.map(Math.abs))).toBeGreaterThan(1e-5); // spiral arms, > 10 µm
    w.setPose('rod', new Vec3(0.3, 0.3, 0), q);
    w.step();
    const W0 = c.stirring.detector.Omega;
    const h = c.level;
    const estimate = h / Math.sqrt(NU * W0);
    let t = 0;
    while (c.stirring.detector.Omega > W0 / Math.E && t < 200) {
      w.step();
      t += w.dt;
    }
    expect(t).toBeGreaterThan(estimate / 2);
    expect(t).toBeLessThan(estimate * 2);
    // a stirred glass swirls for tens of seconds
    expect(t).toBeGreaterThan(10);
    expect(w.nanCount()).toBe(0);
  });
});
