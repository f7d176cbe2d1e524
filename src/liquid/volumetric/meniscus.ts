// The meniscus in a round tube: the axisymmetric Young–Laplace surface of a liquid
// wetting the glass, from the capillary length l_c = √(γ/(ρg)) (2.71 mm for water at 20 °C) and
// the tube's inner radius a. In arc length s along the profile, with ψ the surface's slope angle,
//   dr/ds = cos ψ,  dz/ds = sin ψ,  dψ/ds = z/l_c² + 2/b − sin ψ / r
// (z measured up from the meniscus bottom, b the radius of curvature there; at r = 0 the last
// term is the other principal curvature, 1/b). b is shot so that the surface meets the wall at
// ψ = 90° − θ (θ the contact angle; 0 for water on clean glass). Limits: a ≪ l_c gives a
// hemisphere (wall height a); a ≫ l_c a flat middle and the plate meniscus √(2(1−sin θ))·l_c at
// the wall. docs/model.md "Reading the meniscus". Units: SI (m). Portable math only.

import * as pm from '../math/portable';

/** Surface tension of water at 20 °C, N/m. */
export const WATER_SURFACE_TENSION = 0.0728;
/** Density of water at 20 °C, kg/m³. */
export const WATER_DENSITY = 998.2;
/** Standard gravity, m/s². */
export const G0 = 9.80665;
/** The capillary length of water, m: √(γ/(ρg)) ≈ 2.72 mm. */
export const WATER_CAPILLARY_LENGTH = Math.sqrt(WATER_SURFACE_TENSION / (WATER_DENSITY * G0));

export interface Meniscus {
  /** tube radius, m */
  radius: number;
  /** how far the surface climbs the wall above its lowest point, m */
  wallHeight: number;
  /** the surface's mean height above its lowest point, m: the flat level holding the same volume sits this far above the bottom of the meniscus */
  meanHeight: number;
  /** radius of curvature at the bottom, m */
  bottomRadius: number;
  /** the profile, PROFILE_POINTS samples of (r, z) from the axis to the wall, m */
  r: Float64Array;
  z: Float64Array;
}

export const PROFILE_POINTS = 33;

interface Shot {
  r: number;
  z: number;
  /** ∫ z r dr */
  m: number;
}

/** steps per capillary length, per bottom radius /20, or per tube radius (the finest) */
const STEPS = 400;

/** Integrates from the bottom (curvature k0 = 1/b, in units of 1/l_c) until ψ reaches psiEnd or r passes rMax; lengths in l_c. */
function shoot(k0: number, psiEnd: number, a: number, rMax: number, out: Shot, sample?: { r: Float64Array; z: Float64Array; a: number }): void {
  // Step size: resolve the bottom curvature, the capillary length and the tube.
  const h = Math.min(1 / STEPS, 0.02 / Math.max(k0, 1e-3), a / STEPS);
  let r = 0;
  let z = 0;
  let psi = 0;
  let m = 0;
  const f = (rr: number, zz: number, pp: number, o: number[]) => {
    const c = pm.cos(pp);
    const sn = pm.sin(pp);
    o[0] = c;
    o[1] = sn;
    o[2] = rr > 1e-12 ? zz + 2 * k0 - sn / rr : k0 + zz;
    o[3] = zz * rr * c;
  };
  const k1 = [0, 0, 0, 0];
  const k2 = [0, 0, 0, 0];
  const k3 = [0, 0, 0, 0];
  const k4 = [0, 0, 0, 0];
  let next = 0;
  for (let i = 0; i < 1_000_000; i++) {
    if (sample) {
      while (next < PROFILE_POINTS && (next * sample.a) / (PROFILE_POINTS - 1) <= r) {
        sample.r[next] = r;
        sample.z[next] = z;
        next++;
      }
    }
    f(r, z, psi, k1);
    f(r + 0.5 * h * k1[0], z + 0.5 * h * k1[1], psi + 0.5 * h * k1[2], k2);
    f(r + 0.5 * h * k2[0], z + 0.5 * h * k2[1], psi + 0.5 * h * k2[2], k3);
    f(r + h * k3[0], z + h * k3[1], psi + h * k3[2], k4);
    const dr = (h / 6) * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    const dz = (h / 6) * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
    const dp = (h / 6) * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
    const dm = (h / 6) * (k1[3] + 2 * k2[3] + 2 * k3[3] + k4[3]);
    if (psi + dp >= psiEnd || r + dr >= rMax) {
      // Finish on the end condition by linear interpolation within the step.
      const tP = dp > 0 ? (psiEnd - psi) / dp : 1;
      const tR = dr > 0 ? (rMax - r) / dr : 1;
      const t = Math.max(0, Math.min(1, tP, tR));
      r += t * dr;
      z += t * dz;
      m += t * dm;
      break;
    }
    r += dr;
    z += dz;
    psi += dp;
    m += dm;
  }
  if (sample) {
    while (next < PROFILE_POINTS) {
      sample.r[next] = r;
      sample.z[next] = z;
      next++;
    }
  }
  out.r = r;
  out.z = z;
  out.m = m;
}

const cache = new Map<string, Meniscus>();

/**
 * The meniscus in a tube of inner radius `radius` (m), for a liquid of capillary length
 * `capillaryLength` (m) and contact angle `contactAngle` (rad). Cached per argument triple.
 */
export function meniscus(radius: number, capillaryLength = WATER_CAPILLARY_LENGTH, contactAngle = 0): Meniscus {
  const key = `${radius}|${capillaryLength}|${contactAngle}`;
  const hit = cache.get(key);
  if (hit) return hit;
  const lc = capillaryLength;
  const a = Math.max(1e-7, radius) / lc;
  const psiEnd = Math.PI / 2 - Math.max(0, Math.min(Math.PI / 2, contactAngle));
  const shot: Shot = { r: 0, z: 0, m: 0 };
  // r at ψ = psiEnd falls as the bottom curvature k0 grows: bisect on log k0.
  let lo = -30;
  let hi = 10;
  for (let i = 0; i < 80; i++) {
    const mid = 0.5 * (lo + hi);
    shoot(pm.exp(mid), psiEnd, a, 2 * a, shot);
    if (shot.r > a) lo = mid;
    else hi = mid;
  }
  const k0 = pm.exp(0.5 * (lo + hi));
  const r = new Float64Array(PROFILE_POINTS);
  const z = new Float64Array(PROFILE_POINTS);
  shoot(k0, psiEnd, a, a, shot, { r, z, a });
  for (let i = 0; i < PROFILE_POINTS; i++) {
    r[i] *= lc;
    z[i] *= lc;
  }
  const m: Meniscus = {
    radius,
    wallHeight: shot.z * lc,
    meanHeight: ((2 * shot.m) / (a * a)) * lc,
    bottomRadius: lc / k0,
    r,
    z,
  };
  if (cache.size > 256) cache.clear();
  cache.set(key, m);
  return m;
}
