// How much liquid leaves a container over its rim in one step (MODEL.md §1, pouring).
// The volume above the capacity at the current tilt stands as a head over the rim and flows
// out at the rim-integrated weir rate (rim-weir.ts). Over a step the free surface falls as
// liquid leaves, ds = −dV/A with A the free surface's area there, so the outflow obeys
//   dx/dt = Q(s₀ − x/A),   x ≤ the excess,
// which is integrated in fixed sub-steps of at most OVERFLOW_SUBSTEP (midpoint rule): the
// volume that leaves no longer depends on the caller's time step. Liquid above the very top of
// the cavity (an upright glass filled past its brim) stands in a bulge of the mouth's area.
// Units: m, m³, s.

import type { RadiusProfile } from '../geometry/profile';
import { planeRange, volumeUnderPlane } from '../geometry/tilted';
import type { RimWeir } from './rim-weir';

/** the longest sub-step of the outflow integration, s */
export const OVERFLOW_SUBSTEP = 1 / 960;
/** at most this many sub-steps per step (a huge dt takes longer sub-steps, never a hang) */
export const MAX_OVERFLOW_SUBSTEPS = 4096;
/** the plane offset difference over which the free surface's area is measured, m */
const AREA_DELTA = 5e-4;

export interface OverflowState {
  /** the free surface's plane offset at the start of the step (above the top when overfull), m */
  s0: number;
  /** the free surface's area there, m² */
  area: number;
  /** volume that leaves this step, m³ */
  out: number;
  /** the plane offset when half of this step's outflow has left (for the stream's emitter), m */
  sMid: number;
  /** the plane offset at the end of the step, m */
  sEnd: number;
}

const _range = new Float64Array(2);

/**
 * The free surface for `vol` (m³, may exceed the cavity) at up-vector n: its plane offset and
 * area, into out.s0 and out.area. `s` is the plane offset the container found for min(vol, total).
 */
export function freeSurface(profile: RadiusProfile, nx: number, ny: number, nz: number, vol: number, s: number, out: OverflowState): OverflowState {
  planeRange(profile, nx, ny, nz, _range);
  const top = _range[1];
  const sa = Math.min(s, top);
  const below = volumeUnderPlane(profile, nx, ny, nz, sa - AREA_DELTA);
  const at = vol >= profile.totalVolume ? profile.totalVolume : volumeUnderPlane(profile, nx, ny, nz, sa);
  const rTop = profile.radiusAt(profile.height);
  // The mouth's horizontal area bounds the area from below (a bulge over the brim stands on it).
  const mouth = Math.PI * rTop * rTop * Math.max(0.05, Math.abs(ny));
  const area = Math.max((at - below) / AREA_DELTA, vol >= profile.totalVolume ? mouth : 1e-8);
  out.area = area;
  out.s0 = vol > profile.totalVolume ? top + (vol - profile.totalVolume) / area : s;
  return out;
}

/**
 * The volume leaving in dt (s): `excess` is the volume above the capacity (m³), `available` the
 * most that may leave (the liquid itself). Fills out.out, out.sMid, out.sEnd; needs out.s0 and
 * out.area (freeSurface) and the rim's tilt set.
 */
export function integrateOverflow(rim: RimWeir, excess: number, available: number, dt: number, out: OverflowState): OverflowState {
  const cap = Math.max(0, Math.min(excess, available));
  out.out = 0;
  out.sMid = out.s0;
  out.sEnd = out.s0;
  if (!(cap > 0) || !(dt > 0)) return out;
  const n = Math.min(MAX_OVERFLOW_SUBSTEPS, Math.max(1, Math.ceil(dt / OVERFLOW_SUBSTEP - 1e-9)));
  const h = dt / n;
  const invA = 1 / out.area;
  const s0 = out.s0;
  let x = 0;
  for (let i = 0; i < n; i++) {
    const k1 = rim.flow(s0 - x * invA);
    if (!(k1 > 0)) break;
    const xm = Math.min(cap, x + 0.5 * h * k1);
    const k2 = rim.flow(s0 - xm * invA);
    x = Math.min(cap, x + h * k2);
    if (x >= cap) break;
  }
  out.out = Number.isFinite(x) ? x : 0;
  out.sMid = s0 - 0.5 * out.out * invA;
  out.sEnd = s0 - out.out * invA;
  return out;
}
