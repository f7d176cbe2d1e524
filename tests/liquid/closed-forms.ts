// Independent computations the liquid tests compare the model with: Bessel
// functions by their series, the first sloshing mode of a cylinder, its Stokes-layer decay by
// direct numerical quadrature of the wall and bottom dissipation, the volume of a tilted
// cavity by brute-force quadrature over rings, and the weir integrated along the rim from the
// glass's rim points rotated into the world. None of it calls the model's own solvers.
import type { ContainerShape } from '../../src/liquid/geometry/shape';
import { lipHeight } from '../../src/liquid/geometry/shape';

export const G = 9.81;
export const NU = 1.0e-6;
export const CD = 0.62;

/** J_n(x) by its power series (fine for x < 10). */
export function besselJ(n: number, x: number): number {
  let term = (x / 2) ** n;
  for (let k = 1; k <= n; k++) term /= k;
  let s = 0;
  for (let m = 0; m < 80; m++) {
    s += term;
    term *= -((x / 2) ** 2) / ((m + 1) * (m + 1 + n));
    if (Math.abs(term) < 1e-20) break;
  }
  return s;
}

/** the first zero of J₁′ by bisection on J₁′ = (J₀ − J₂)/2 */
export function j1PrimeZero(): number {
  let a = 1.5;
  let b = 2.2;
  const f = (x: number) => besselJ(0, x) - besselJ(2, x);
  for (let i = 0; i < 80; i++) {
    const m = 0.5 * (a + b);
    if (f(a) * f(m) <= 0) b = m;
    else a = m;
  }
  return 0.5 * (a + b);
}

/** ω of the first sloshing mode, ω² = g k tanh(kh), k = 1.8412/R */
export function sloshOmega(R: number, h: number): number {
  const k = 1.8412 / R;
  return Math.sqrt(G * k * Math.tanh(k * h));
}

/**
 * The amplitude decay rate (1/s) of the first mode from the Stokes layers, by quadrature: the
 * potential φ = B·J₁(kr)·cosθ·cosh(k(z+h)), B = aω/(k sinh kh); slip velocities at the wall
 * (u_θ, u_z at r = R) and at the bottom (u_r, u_θ at z = −h) from finite differences of φ;
 * dissipation ½ρ|U|²√(νω/2) per area; energy ½ρg∫η²dA; plus the bulk 2νk².
 */
export function stokesDecayRate(R: number, h: number): number {
  const j = j1PrimeZero();
  const k = j / R;
  const w = Math.sqrt(G * k * Math.tanh(k * h));
  const a = 1;
  const B = (a * w) / (k * Math.sinh(k * h));
  const phi = (r: number, th: number, z: number) => B * besselJ(1, k * r) * Math.cos(th) * Math.cosh(k * (z + h));
  const e = 1e-6;
  const N = 200;
  let wall = 0;
  for (let i = 0; i < N; i++) {
    const th = ((i + 0.5) / N) * 2 * Math.PI;
    for (let l = 0; l < N; l++) {
      const z = -h + ((l + 0.5) / N) * h;
      const ut = (phi(R, th + e, z) - phi(R, th - e, z)) / (2 * e * R);
      const uz = (phi(R, th, z + e) - phi(R, th, z - e)) / (2 * e);
      wall += (ut * ut + uz * uz) * R * ((2 * Math.PI) / N) * (h / N);
    }
  }
  let bottom = 0;
  let energy = 0;
  for (let i = 0; i < N; i++) {
    const r = ((i + 0.5) / N) * R;
    for (let l = 0; l < N; l++) {
      const th = ((l + 0.5) / N) * 2 * Math.PI;
      const ur = (phi(r + e, th, -h) - phi(r - e, th, -h)) / (2 * e);
      const ut = (phi(r, th + e, -h) - phi(r, th - e, -h)) / (2 * e * r);
      const dA = r * (R / N) * ((2 * Math.PI) / N);
      bottom += (ur * ur + ut * ut) * dA;
      const eta = a * besselJ(1, k * r) * Math.cos(th);
      energy += 0.5 * G * eta * eta * dA;
    }
  }
  const D = 0.5 * Math.sqrt((NU * w) / 2) * (wall + bottom);
  return D / (2 * energy) + 2 * NU * k * k;
}

/** world up seen from a glass tilted by `tilt` rad toward local +x (tiltQuat(tilt, 0, 0)) */
export function upFor(tilt: number): [number, number, number] {
  return [Math.sin(tilt), Math.cos(tilt), 0];
}

/** The lowest rim point's plane offset n·p, by dense sampling of the rim. */
export function lowestRim(shape: ContainerShape, n: [number, number, number]): number {
  const r = shape.profile.radiusAt(shape.profile.height);
  let lo = Infinity;
  for (let i = 0; i < 20000; i++) {
    const p = (i / 20000) * 2 * Math.PI;
    lo = Math.min(lo, n[0] * r * Math.cos(p) + n[1] * lipHeight(shape, p) + n[2] * r * Math.sin(p));
  }
  return lo;
}

/** Volume of the cavity below the plane n·p = s, by midpoint quadrature over slices, rings and angles. */
export function cavityVolumeBelow(shape: ContainerShape, n: [number, number, number], s: number, slices = 300, rings = 60, angles = 96): number {
  const H = shape.profile.height;
  let v = 0;
  for (let i = 0; i < slices; i++) {
    const y = ((i + 0.5) / slices) * H;
    const R = shape.profile.radiusAt(y);
    for (let j = 0; j < rings; j++) {
      const r = ((j + 0.5) / rings) * R;
      for (let l = 0; l < angles; l++) {
        const t = ((l + 0.5) / angles) * 2 * Math.PI;
        if (n[0] * r * Math.cos(t) + n[1] * y + n[2] * r * Math.sin(t) < s) v += r * (R / rings) * ((2 * Math.PI) / angles) * (H / slices);
      }
    }
  }
  return v;
}

/** The capacity at a tilt: the cavity below the plane through the lowest rim point. */
export function capacityAt(shape: ContainerShape, tilt: number): number {
  const n = upFor(tilt);
  return cavityVolumeBelow(shape, n, lowestRim(shape, n));
}

/**
 * The weir integrated along the rim: Q = C_d (2/3) √(2g) ∮ h^{3/2} dl, with h = s − n·p(φ) and
 * dl the horizontal length of the rim element, from rim points p(φ) = (r cos φ, lip(φ), r sin φ).
 */
export function rimWeir(shape: ContainerShape, n: [number, number, number], s: number, samples = 20000): number {
  const r = shape.profile.radiusAt(shape.profile.height);
  const pt = (p: number): [number, number, number] => [r * Math.cos(p), lipHeight(shape, p), r * Math.sin(p)];
  let q = 0;
  for (let i = 0; i < samples; i++) {
    const p0 = (i / samples) * 2 * Math.PI;
    const p1 = ((i + 1) / samples) * 2 * Math.PI;
    const a = pt(p0);
    const b = pt(p1);
    const m = pt(0.5 * (p0 + p1));
    const h = s - (n[0] * m[0] + n[1] * m[1] + n[2] * m[2]);
    if (!(h > 0)) continue;
    const d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
    const dl = Math.sqrt(Math.max(0, d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - dn * dn));
    q += h ** 1.5 * dl;
  }
  return CD * (2 / 3) * Math.sqrt(2 * G) * q;
}

/** The plane offset holding volume v (bisection on cavityVolumeBelow, coarser quadrature). */
export function planeFor(shape: ContainerShape, n: [number, number, number], v: number): number {
  let a = -0.3;
  let b = 0.3;
  for (let i = 0; i < 40; i++) {
    const m = 0.5 * (a + b);
    if (cavityVolumeBelow(shape, n, m, 120, 30, 64) < v) a = m;
    else b = m;
  }
  return 0.5 * (a + b);
}
