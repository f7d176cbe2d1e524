// The funnel that fills a burette (docs/model.md "The funnel"). A funnel is a glass
// open at both ends: liquid poured into its cone runs out through its stem, always, by the
// orifice law Q = C_d·(π d²/4)·√(2 g h) on the head h of its liquid above the stem's end (or,
// when the stem's end is under another glass's liquid, above that liquid's surface), with
// C_d = 0.61 as for the glass tips (src/liquid/volumetric/delivery.ts `orificeOutflow`) and d its
// 5 mm bore.
// Set down over a narrow glass — a burette's top, a volumetric flask's neck — whose mouth is
// wider than the stem and narrower than the cone, it stands in that mouth with its stem
// FUNNEL_STEM_INSERT inside (src/liquid/volumetric/funnel.ts `funnelSeat`): the interaction
// layer asks the lab for the seat when a funnel is let go, and the experiment loader seats a
// funnel a file places over such a glass. Pure model code, SI units (m, m³, s).

import { Vec3 } from '../../../liquid/math/vec3';
import type { Container } from '../../../liquid/container';

export { funnelSeat, isFunnel } from '../../../liquid/volumetric/funnel';

const _a = new Vec3();
const _b = new Vec3();

/** The glass (other than `except`) whose cavity holds the world point p, or null. */
export function glassAround(p: Readonly<Vec3>, glasses: readonly Container[], except: Container): Container | null {
  for (const c of glasses) {
    if (c === except) continue;
    const l = c.toLocal(p, _a);
    if (l.y >= 0 && l.y <= c.shape.profile.height && l.x * l.x + l.z * l.z <= c.shape.profile.radiusAt(l.y) ** 2) return c;
  }
  return null;
}

/** The id of the glass a funnel stands in (its stem's end inside that glass), or null. */
export function funnelStandsIn(funnel: Container, glasses: readonly Container[]): string | null {
  return glassAround(funnel.toWorld(_b.set(0, 0, 0), _b), glasses, funnel)?.id ?? null;
}

/**
 * The head over the stem's end at world height `tip.y` (m): from the funnel's surface, less the
 * liquid the end dips into (a glass whose liquid is above it) — none when that liquid is above
 * the funnel's own.
 */
export function funnelHead(funnel: Container, glasses: readonly Container[], tip: Readonly<Vec3>, surfaceY: number): number {
  let h = surfaceY - tip.y;
  const c = glassAround(tip, glasses, funnel);
  if (c && c.volume > 0) {
    const level = c.toWorld(_a.set(0, c.level, 0), _a).y;
    if (level > tip.y) h = surfaceY - level;
  }
  // (NaN-proof: a non-finite head is no head)
  if (!(h > 0)) return 0;
  return h;
}
