// How full a glass may be (the `?ea` bound): liquid above the lowest point of the
// rim leaves at the weir rate, so a glass holds no more than its capacity at its tilt plus a
// meniscus bulge: a layer BULGE_HEIGHT deep over the free surface, plus a spout's notch (the
// notch alone passes only a few mL/s, so the liquid stands to the plain rim), plus the head
// the rim needs to pass what is flowing in. Checked on a glass standing (near) upright and
// steady for SETTLE_TIME: tilted further, a glass pours for seconds, as a real one does (the
// pour rate is checked against the rim-integrated weir instead). Units: m, m³, s.

import type { Container } from './container';
import { volumeUnderPlane } from './geometry/tilted';
import { exp } from './math/portable';

/** the meniscus bulge allowed over the rim, m */
export const BULGE_HEIGHT = 0.002;
/** how long an overfill may last on a steady, upright glass before it is a violation, s */
export const SETTLE_TIME = 0.5;
/** the plane offset step over which the free surface's area is measured, m */
const AREA_DELTA = 5e-4;

/** The free surface's area at the capacity plane (m²). */
export function lipArea(c: Container): number {
  const n = c.up;
  const below = volumeUnderPlane(c.shape.profile, n.x, n.y, n.z, c.lip.s - AREA_DELTA);
  return Math.max(1e-8, (c.capacity - below) / AREA_DELTA);
}

/**
 * Whether the bound applies: the whole plain rim lies within the allowed head of its lowest
 * point (an upright glass overflows all round), so any excess drains within SETTLE_TIME.
 */
export function overfillApplies(c: Container, inflowRate = 0): boolean {
  const rim = c.rim;
  rim.setTilt(c.up.x, c.up.y, c.up.z);
  return rim.highestPlain - rim.lowestPlain <= allowedHead(c, inflowRate);
}

/** The head over the lowest rim point the glass may hold, m: notch + bulge + the inflow's weir head. */
export function allowedHead(c: Container, inflowRate = 0): number {
  const rim = c.rim;
  rim.setTilt(c.up.x, c.up.y, c.up.z);
  return rim.lowestPlain - rim.lowest + BULGE_HEIGHT + rim.headFor(inflowRate);
}

/**
 * How much more the glass holds than its capacity at its tilt plus the bulge (m³; ≤ 0 when
 * within). `inflowRate` (m³/s) is what is arriving (a tap), whose head the rim needs.
 */
export function overfillViolation(c: Container, inflowRate = 0): number {
  const allowance = lipArea(c) * allowedHead(c, inflowRate);
  return c.volume + c.displaced - c.capacity - allowance;
}

interface Watched {
  upX: number;
  upY: number;
  upZ: number;
  steadyFor: number;
  overFor: number;
  inflow: number;
  rate: number;
}

/**
 * Watches a world's glasses over time: a glass standing steady and near upright that stays
 * over its bound for longer than SETTLE_TIME is reported. Call update after each step.
 */
export class OverfillWatch {
  private readonly state = new Map<Container, Watched>();

  /** Returns the first violation (container id and excess, m³) or null. */
  update(containers: readonly Container[], dt: number): { id: string; excess: number } | null {
    let bad: { id: string; excess: number } | null = null;
    for (const c of containers) {
      let s = this.state.get(c);
      if (!s) {
        s = { upX: c.up.x, upY: c.up.y, upZ: c.up.z, steadyFor: 0, overFor: 0, inflow: c.inflowTotal, rate: 0 };
        this.state.set(c, s);
      }
      // the inflow rate, held at its recent peak (decaying over SETTLE_TIME)
      const inst = dt > 0 ? Math.max(0, c.inflowTotal - s.inflow) / dt : 0;
      s.inflow = c.inflowTotal;
      s.rate = Math.max(inst, s.rate * exp(-dt / SETTLE_TIME));
      const turned = Math.abs(c.up.x - s.upX) + Math.abs(c.up.y - s.upY) + Math.abs(c.up.z - s.upZ) > 1e-4;
      s.upX = c.up.x;
      s.upY = c.up.y;
      s.upZ = c.up.z;
      s.steadyFor = turned ? 0 : s.steadyFor + dt;
      const over = s.steadyFor > 0 && c.volume + c.displaced > c.capacity && overfillApplies(c, s.rate) ? overfillViolation(c, s.rate) : 0;
      s.overFor = over > 0 ? s.overFor + dt : 0;
      if (!bad && over > 0 && s.overFor > SETTLE_TIME) bad = { id: c.id, excess: over };
    }
    return bad;
  }
}
