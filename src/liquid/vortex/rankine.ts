// The Rankine combined vortex of MODEL.md §4 (paper eq. 4 with the corrected sign): a forced
// core of radius a turning rigidly at Ω, a free vortex outside. ω = 2Ω is the core's
// vorticity. Free-surface height relative to the level far away:
//   z(r) =  ω²/(8g)·(r² − 2a²)     r < a
//   z(r) = −ω²a⁴/(8g·r²)           r ≥ a
// In a container of radius R the area-weighted mean is subtracted (volume unchanged).
// Tangential velocity: v_θ = Ωr inside a, Ωa²/r outside. Signs: Ω, ω > 0 is counter-clockwise
// seen from above, i.e. right-handed about +y (the local frame has y up): a positive turn
// carries +x toward −z, so v = Ω·ŷ × r = (Ω_r·z, −Ω_r·x). Units: m, s, rad/s, m/s².
// Grid fields use the surface grid's layout: cell (ix, iz) has its centre at
// ((ix + ½)d, (iz + ½)d); (cx, cz) is the container axis in that frame (for a grid centred on
// the axis, cx = nx·d/2).

import * as pm from '../math/portable';

export const G = 9.81;

/** z(r), m; omega is vorticity (1/s), signed (only ω² matters) */
export function rankineHeight(r: number, omega: number, a: number, g = G): number {
  if (!Number.isFinite(r) || !Number.isFinite(omega) || !(a > 0) || !Number.isFinite(a) || !(g > 0)) return 0;
  const k = (omega * omega) / (8 * g);
  const rr = Math.abs(r);
  return rr < a ? k * (rr * rr - 2 * a * a) : (-k * a * a * a * a) / (rr * rr);
}

/** height at the wall minus height at the centre, m: ω²a²/(8g)·(2 − a²/R²) for a < R, ω²R²/(8g) for a ≥ R */
export function dipDepth_m(omega: number, a: number, R: number, g = G): number {
  if (!Number.isFinite(omega) || !(a > 0) || !(R > 0) || !Number.isFinite(a) || !Number.isFinite(R) || !(g > 0)) return 0;
  const w2 = omega * omega;
  if (a < R) return ((w2 * a * a) / (8 * g)) * (2 - (a * a) / (R * R));
  return (w2 * R * R) / (8 * g);
}

/** how far the centre sits below the mean level, per ω², m·s²: z(0) − mean = −ω²·centreDropPerOmega2 */
function centreDropPerOmega2(a: number, R: number, g: number): number {
  if (a < R) return ((a * a) / (4 * g)) * (1 - ((a * a) / (R * R)) * (0.75 + pm.log(R / a)));
  return (R * R) / (16 * g);
}

/** the largest |ω| (1/s) whose centre stays `depth` m below the mean level or less (the
 * container's liquid depth at the axis, times any safety fraction). Infinity when a or R is
 * 0 (no dip); 0 when depth ≤ 0. */
export function maxOmegaForDepth(a: number, R: number, depth: number, g = G): number {
  if (!(depth > 0) || !Number.isFinite(depth)) return 0;
  if (!(a > 0) || !(R > 0) || !Number.isFinite(a) || !Number.isFinite(R) || !(g > 0)) return Number.POSITIVE_INFINITY;
  const k = centreDropPerOmega2(a, R, g);
  return k > 0 ? Math.sqrt(depth / k) : Number.POSITIVE_INFINITY;
}

/** Writes the dip z (m) over the active cells of a surface grid, the mean over active cells
 * subtracted (so it adds no volume); inactive cells get 0. a is clamped to R. Returns the
 * gridded height at the wall minus the centre (max − min over active cells). */
export function fillDipField(
  mask: ArrayLike<number>,
  nx: number,
  nz: number,
  d: number,
  cx: number,
  cz: number,
  omega: number,
  a: number,
  R: number,
  out: Float64Array,
  g = G,
): number {
  const aa = R > 0 ? Math.min(a, R) : a;
  // rankineHeight's constants, worked out once (the same expressions, so the same values); a
  // cell's radius is finite, so only these decide whether the height is 0
  const valid = Number.isFinite(omega) && aa > 0 && Number.isFinite(aa) && g > 0;
  const k = (omega * omega) / (8 * g);
  const inner = 2 * aa * aa;
  const outer = -k * aa * aa * aa * aa;
  let sum = 0;
  let count = 0;
  for (let iz = 0; iz < nz; iz++) {
    const z = (iz + 0.5) * d - cz;
    for (let ix = 0; ix < nx; ix++) {
      const i = ix + nx * iz;
      if (!mask[i]) {
        out[i] = 0;
        continue;
      }
      const x = (ix + 0.5) * d - cx;
      const rr = Math.sqrt(x * x + z * z);
      const h = !valid || !Number.isFinite(rr) ? 0 : rr < aa ? k * (rr * rr - inner) : outer / (rr * rr);
      out[i] = h;
      sum += h;
      count++;
    }
  }
  if (count === 0) return 0;
  const mean = sum / count;
  let lo = Number.POSITIVE_INFINITY;
  let hi = Number.NEGATIVE_INFINITY;
  for (let i = 0; i < nx * nz; i++) {
    if (!mask[i]) continue;
    out[i] -= mean;
    if (out[i] < lo) lo = out[i];
    if (out[i] > hi) hi = out[i];
  }
  return hi - lo;
}

/** the angular speed of the liquid at radius r, rad/s: Ω inside a, Ωa²/r² outside */
export function rankineAngularSpeed(r: number, Omega: number, a: number): number {
  if (!Number.isFinite(Omega) || !Number.isFinite(r)) return 0;
  if (!(a > 0) || !Number.isFinite(a)) return 0;
  const rr = Math.abs(r);
  return rr < a ? Omega : (Omega * a * a) / (rr * rr);
}

/** the tangential velocity at (x, z) relative to the axis into out = [vx, vz], m/s; Omega is the
 * core's angular velocity (ω/2), positive counter-clockwise seen from above */
export function rankineVelocity(x: number, z: number, Omega: number, a: number, out: Float64Array | number[]): void {
  if (!Number.isFinite(x) || !Number.isFinite(z)) {
    out[0] = 0;
    out[1] = 0;
    return;
  }
  const s = rankineAngularSpeed(Math.sqrt(x * x + z * z), Omega, a);
  out[0] = s * z;
  out[1] = -s * x;
}

/** the Rankine stream function ψ(r) = ∫v_θ dr, m²/s (u = ∂ψ/∂z, w = −∂ψ/∂x) */
function streamFunction(r: number, Omega: number, a: number): number {
  if (r < a) return 0.5 * Omega * r * r;
  return Omega * a * a * (0.5 + pm.log(r / a));
}

/** 1 if cell (ix, iz) is in range and active */
function cellOn(mask: ArrayLike<number>, nx: number, nz: number, ix: number, iz: number): number {
  return ix >= 0 && iz >= 0 && ix < nx && iz < nz && mask[ix + nx * iz] !== 0 ? 1 : 0;
}

/** corner stream function values, grown on demand (module scratch: no allocation per call) */
let psiCorners = new Float64Array(0);

/** Face velocities (m/s) for SurfaceLattice.advectFaces: uFace[i] through the +x face of cell i,
 * wFace[i] through its +z face, from differences of the stream function at the cell corners
 * (u = ∂ψ/∂z, w = −∂ψ/∂x give v = (Ω_r·z, −Ω_r·x)), so the discrete flow has no divergence and
 * colour weight does not pile up. With a mask, every corner that touches a wall (an inactive or
 * out-of-range cell) gets one common ψ (the mean of ψ over those corners): the staircase wall is
 * then a streamline and no flow is lost into it. The field is linear in Omega: compute it once
 * for Omega = 1 and pass Ω as advectFaces' scale while a stays put. */
export function fillRankineFaceVelocity(
  mask: ArrayLike<number> | null,
  nx: number,
  nz: number,
  d: number,
  cx: number,
  cz: number,
  Omega: number,
  a: number,
  uFace: Float64Array,
  wFace: Float64Array,
): void {
  const n = nx * nz;
  if (!(Number.isFinite(Omega) && a > 0 && Number.isFinite(a) && d > 0 && Number.isFinite(d))) {
    uFace.fill(0, 0, n);
    wFace.fill(0, 0, n);
    return;
  }
  const sx = nx + 1;
  const nc = sx * (nz + 1);
  if (psiCorners.length < nc) psiCorners = new Float64Array(nc);
  const psi = psiCorners;
  let wallSum = 0;
  let wallCount = 0;
  for (let kz = 0; kz <= nz; kz++) {
    const z = kz * d - cz;
    for (let kx = 0; kx <= nx; kx++) {
      const v = streamFunction(Math.sqrt((kx * d - cx) * (kx * d - cx) + z * z), Omega, a);
      if (mask !== null) {
        // corner (kx, kz) touches cells kx−1..kx × kz−1..kz
        const c = cellOn(mask, nx, nz, kx - 1, kz - 1) + cellOn(mask, nx, nz, kx, kz - 1) + cellOn(mask, nx, nz, kx - 1, kz) + cellOn(mask, nx, nz, kx, kz);
        if (c < 4) {
          psi[kx + sx * kz] = Number.NaN; // a wall corner, set below
          if (c > 0) {
            wallSum += v;
            wallCount++;
          }
          continue;
        }
      }
      psi[kx + sx * kz] = v;
    }
  }
  if (mask !== null) {
    const psiWall = wallCount > 0 ? wallSum / wallCount : 0;
    for (let k = 0; k < nc; k++) if (Number.isNaN(psi[k])) psi[k] = psiWall;
  }
  for (let iz = 0; iz < nz; iz++) {
    for (let ix = 0; ix < nx; ix++) {
      const i = ix + nx * iz;
      const p11 = psi[ix + 1 + sx * (iz + 1)];
      // +x face: x = (ix+1)d, from corner (ix+1, iz) to (ix+1, iz+1)
      uFace[i] = (p11 - psi[ix + 1 + sx * iz]) / d;
      // +z face: z = (iz+1)d, from corner (ix, iz+1) to (ix+1, iz+1)
      wFace[i] = -(p11 - psi[ix + sx * (iz + 1)]) / d;
    }
  }
}
