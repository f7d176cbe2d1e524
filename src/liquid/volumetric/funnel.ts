// Where a funnel stands (docs/model.md "The funnel"): a funnel set over a narrow glass
// — a burette's top, a volumetric flask's neck — whose mouth is wider than its stem and narrower
// than its cone stands in that mouth, the stem FUNNEL_STEM_INSERT inside the rim. Shared by the
// experiment loader (a file that places a funnel over a burette) and the lab (a funnel let go
// over one, src/lab/funnel.ts). Pure geometry, SI units (m).

import type { ContainerShape } from '../geometry/shape';
import type { Quat } from '../math/quat';
import { Vec3 } from '../math/vec3';
import { FUNNEL_STEM_BORE, FUNNEL_STEM_INSERT } from './glassware';

/** the stem's outside radius (bore plus the glass wall), m */
export const FUNNEL_STEM_OUTER_RADIUS = FUNNEL_STEM_BORE / 2 + 0.00125;

export function isFunnel(shape: ContainerShape): boolean {
  return shape.kind === 'funnel';
}

/** Whether the funnel's stem fits the glass's mouth and its cone rests on it. */
export function fitsMouth(funnel: ContainerShape, glass: ContainerShape): boolean {
  const mouth = glass.profile.radiusAt(glass.profile.height);
  return !isFunnel(glass) && mouth > FUNNEL_STEM_OUTER_RADIUS + 0.0005 && mouth < funnel.profile.radiusAt(funnel.profile.height) * 0.6;
}

/** A glass the funnel might stand in: its shape and pose (position of its inside bottom). */
export interface SeatCandidate {
  readonly shape: ContainerShape;
  readonly position: Readonly<Vec3>;
  readonly orientation: Readonly<Quat>;
}

const _a = new Vec3();

/**
 * Where a funnel let go at (x, z) stands: in the mouth of the upright glass under it that it
 * fits, nearest first, written to `out` (the funnel's pose origin, its stem's end). Null when no
 * such glass is under its cone.
 */
export function funnelSeat(funnel: ContainerShape, glasses: Iterable<SeatCandidate>, x: number, z: number, out: Vec3): Vec3 | null {
  const cone = funnel.profile.radiusAt(funnel.profile.height);
  let best: SeatCandidate | null = null;
  let bestD = cone;
  for (const c of glasses) {
    if (c.shape === funnel || !fitsMouth(funnel, c.shape)) continue;
    c.orientation.rotate(_a.set(0, 1, 0), _a);
    if (_a.y < 0.99) continue;
    c.orientation.rotate(_a.set(0, c.shape.profile.height, 0), _a).add(c.position);
    const d = Math.hypot(_a.x - x, _a.z - z);
    if (d < bestD) {
      best = c;
      bestD = d;
    }
  }
  if (!best) return null;
  best.orientation.rotate(out.set(0, best.shape.profile.height - FUNNEL_STEM_INSERT, 0), out).add(best.position);
  return out;
}
