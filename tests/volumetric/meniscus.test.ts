// The meniscus against closed forms and an independent computation: a hemisphere in
// a capillary (a ≪ l_c: wall height a, mean height a/3), the plate meniscus √2·l_c at the wall of
// a wide tube (a ≫ l_c), the vertical force balance 2πaγ = ρg·(volume of the meniscus) +
// (2γ/b)·πa² that any solution of the Young–Laplace equation obeys, and at the burette's own
// radius an independent integration of the Young–Laplace equation in the slope angle ψ
// (Bashforth–Adams form: dr/dψ = cos ψ / κ, dz/dψ = sin ψ / κ, κ = z/l_c² + 2/b − sin ψ / r)
// with a midpoint rule and a secant search for b, written here.
import { describe, expect, it } from 'vitest';
import { burette50 } from '../../src/liquid/volumetric/glassware';
import { meniscus, WATER_CAPILLARY_LENGTH } from '../../src/liquid/volumetric/meniscus';
import { meniscusBottom, markHeight, scaleMarks, trueReading } from '../../src/liquid/volumetric/scale';

const lc = WATER_CAPILLARY_LENGTH;

/** Wall height and mean height of the meniscus in a tube of radius a, by integrating in ψ from the bottom (contact angle 0). */
function bashforthAdams(a: number): { wall: number; mean: number } {
  const run = (b: number) => {
    const n = 20000;
    const dpsi = Math.PI / 2 / n;
    // start on the spherical cap a little way up: r = b sin ψ0, z = b(1 − cos ψ0)
    let psi = 1e-4;
    let r = b * Math.sin(psi);
    let z = b * (1 - Math.cos(psi));
    let m = (z * r * r) / 4; // ∫ z r dr over the cap, to leading order
    const k = (rr: number, zz: number, pp: number) => zz / (lc * lc) + 2 / b - Math.sin(pp) / rr;
    while (psi < Math.PI / 2 - 1e-12) {
      const h = Math.min(dpsi, Math.PI / 2 - psi);
      const k1 = k(r, z, psi);
      const rm = r + (0.5 * h * Math.cos(psi)) / k1;
      const zm = z + (0.5 * h * Math.sin(psi)) / k1;
      const k2 = k(rm, zm, psi + 0.5 * h);
      const dr = (h * Math.cos(psi + 0.5 * h)) / k2;
      m += zm * rm * dr;
      r += dr;
      z += (h * Math.sin(psi + 0.5 * h)) / k2;
      psi += h;
    }
    return { r, z, m };
  };
  // secant on log b so that the surface meets the wall (r = a) vertically
  let x0 = Math.log(a);
  let x1 = Math.log(a * 1.5);
  let f0 = run(Math.exp(x0)).r - a;
  let f1 = run(Math.exp(x1)).r - a;
  for (let i = 0; i < 60 && Math.abs(f1) > 1e-12; i++) {
    const x2 = x1 - (f1 * (x1 - x0)) / (f1 - f0);
    x0 = x1;
    f0 = f1;
    x1 = x2;
    f1 = run(Math.exp(x1)).r - a;
  }
  const s = run(Math.exp(x1));
  return { wall: s.z, mean: (2 * s.m) / (a * a) };
}

describe('the meniscus', () => {
  it('water: the capillary length is √(γ/(ρg)) ≈ 2.7 mm', () => {
    expect(lc * 1e3).toBeGreaterThan(2.6);
    expect(lc * 1e3).toBeLessThan(2.8);
  });

  it('a narrow capillary (a = 0.05 l_c): a hemisphere, wall height a, mean height a/3 (within 1 %)', () => {
    const a = 0.05 * lc;
    const m = meniscus(a);
    expect(Math.abs(m.wallHeight - a) / a).toBeLessThan(0.01);
    expect(Math.abs(m.meanHeight - a / 3) / (a / 3)).toBeLessThan(0.01);
  });

  it('a wide tube (a = 40 l_c): the plate meniscus √2·l_c at the wall (within 2 %)', () => {
    const m = meniscus(40 * lc);
    expect(Math.abs(m.wallHeight - Math.SQRT2 * lc) / (Math.SQRT2 * lc)).toBeLessThan(0.02);
  });

  for (const a of [0.5 * lc, 0.00575, 0.0135]) {
    it(`r = ${(a * 1e3).toFixed(2)} mm: the vertical force balance holds (1e-4)`, () => {
      const m = meniscus(a);
      // 2πaγ = ρg·2π∫z r dr + (2γ/b)·πa²  ⇔  2a = meanHeight·a²/l_c² + 2a²/b
      const lhs = 2 * a;
      const rhs = (m.meanHeight * a * a) / (lc * lc) + (2 * a * a) / m.bottomRadius;
      expect(Math.abs(lhs - rhs) / lhs).toBeLessThan(1e-4);
    });
  }

  it("at the burette's radius (5.75 mm) the height matches an independent Young–Laplace integration within 1 %", () => {
    const a = 0.00575;
    const m = meniscus(a);
    const ref = bashforthAdams(a);
    expect(Math.abs(m.wallHeight - ref.wall) / ref.wall).toBeLessThan(0.01);
    expect(Math.abs(m.meanHeight - ref.mean) / ref.mean).toBeLessThan(0.01);
    // between the hemisphere (a) and the plate (√2 l_c): the tube is neither narrow nor wide
    expect(m.wallHeight).toBeLessThan(Math.min(a, Math.SQRT2 * lc));
  });

  it('the burette scale: the mark for a reading sits where the meniscus bottom is when the burette holds that reading', () => {
    const s = burette50();
    const marks = scaleMarks(s);
    expect(marks.length).toBe(501);
    expect(marks.filter((k) => k.label).length).toBe(51);
    for (const reading_mL of [0, 12.34, 50]) {
      const v = s.scale!.zero - reading_mL * 1e-6;
      expect(trueReading(s, v)! * 1e6).toBeCloseTo(reading_mL, 9);
      // the flat level of that volume in the 11.5 mm bore, less the meniscus's mean height
      const flat = 0.03 + ((50 - reading_mL) * 1e-6) / (Math.PI * 0.00575 ** 2);
      expect(markHeight(s, reading_mL * 1e-6)).toBeCloseTo(flat - meniscus(0.00575).meanHeight, 9);
      expect(meniscusBottom(s, v)).toBeCloseTo(flat - meniscus(0.00575).meanHeight, 9);
    }
    // 0.1 mL apart is 0.96 mm of scale
    expect((marks[0].h - marks[1].h) * 1e3).toBeCloseTo(0.1e-6 / (Math.PI * 0.00575 ** 2) * 1e3, 6);
  });
});
