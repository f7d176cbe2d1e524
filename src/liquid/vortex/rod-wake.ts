// The glass rod in the liquid, MODEL.md §4: its wake on the surface grid and the
// volume it displaces. The wake is a dipole kick: liquid heaps up ahead of the moving rod and
// drops behind it, Gaussian in the distance from the rod, added to the current heights only
// (a velocity kick in the leapfrog wave scheme of §2), with the mean over the touched active
// cells removed so that it adds no volume. Grid layout as in rankine.ts: cell centres at
// ((ix + ½)d, (iz + ½)d). Units: m, m/s, s, m³.

import * as pm from '../math/portable';

/** peak height kick per metre of rod travel (dimensionless): dz ≈ WAKE_GAIN·|v|·dt at the rod */
export const WAKE_GAIN = 0.15;
/** rod speeds are clamped to this (m/s): a teleport is not a splash */
export const WAKE_MAX_SPEED = 1.5;

/** Adds the rod's wake onto z (m) over the active cells near the rod at (rodX, rodZ) (grid
 * metres) moving at (vx, vz) m/s for dt s. The wake reaches about rodRadius + 2 cells.
 * Returns the number of cells touched. */
export function applyRodWake(
  z: Float64Array,
  mask: ArrayLike<number>,
  nx: number,
  nz: number,
  d: number,
  rodX: number,
  rodZ: number,
  vx: number,
  vz: number,
  rodRadius: number,
  dt: number,
): number {
  if (!(Number.isFinite(rodX) && Number.isFinite(rodZ) && Number.isFinite(vx) && Number.isFinite(vz))) return 0;
  if (!(dt > 0 && Number.isFinite(dt) && d > 0 && Number.isFinite(d))) return 0;
  const speed = pm.hypot(vx, vz);
  if (!(speed > 0)) return 0;
  const s = Math.min(speed, WAKE_MAX_SPEED) / speed;
  const ux = vx * s;
  const uz = vz * s;
  const rho = Math.max(0, Number.isFinite(rodRadius) ? rodRadius : 0) + 2 * d;
  const reach = 2.5 * rho;
  const ix0 = Math.max(0, Math.floor((rodX - reach) / d));
  const ix1 = Math.min(nx - 1, Math.floor((rodX + reach) / d));
  const iz0 = Math.max(0, Math.floor((rodZ - reach) / d));
  const iz1 = Math.min(nz - 1, Math.floor((rodZ + reach) / d));
  let sum = 0;
  let count = 0;
  // dipole: (r·u)/ρ·exp(−r²/ρ²); its peak at r = ρ/√2 is |u|·0.43, scaled so the peak is WAKE_GAIN·|u|·dt
  const k = (WAKE_GAIN * dt) / 0.4289;
  for (let iz = iz0; iz <= iz1; iz++) {
    const dz = (iz + 0.5) * d - rodZ;
    for (let ix = ix0; ix <= ix1; ix++) {
      const i = ix + nx * iz;
      if (!mask[i]) continue;
      const dx = (ix + 0.5) * d - rodX;
      const e = (dx * dx + dz * dz) / (rho * rho);
      if (e > 6.25) continue;
      const v = ((k * (dx * ux + dz * uz)) / rho) * pm.exp(-e);
      z[i] += v;
      sum += v;
      count++;
    }
  }
  if (count === 0) return 0;
  const mean = sum / count;
  for (let iz = iz0; iz <= iz1; iz++) {
    const dz = (iz + 0.5) * d - rodZ;
    for (let ix = ix0; ix <= ix1; ix++) {
      const i = ix + nx * iz;
      if (!mask[i]) continue;
      const dx = (ix + 0.5) * d - rodX;
      if ((dx * dx + dz * dz) / (rho * rho) > 6.25) continue;
      z[i] -= mean;
    }
  }
  return count;
}

/** the volume of a rod of radius r (m) dipped depth m into the liquid, m³ (a cylinder) */
export function rodSubmergedVolume(radius: number, depthSubmerged: number): number {
  if (!Number.isFinite(radius) || !Number.isFinite(depthSubmerged) || !(radius > 0) || !(depthSubmerged > 0)) return 0;
  return Math.PI * radius * radius * depthSubmerged;
}
