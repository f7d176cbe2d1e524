// The solids on a bench (docs/model.md "Beyond the paper: solids in the liquid"): the bodies
// the bench starts with (ice cubes, marble chips, zinc granules, stir bars), as the lab model
// holds them, and their report: each body's glass, pose, size, mass, wetted area and melt — the
// account a surface reaction draws on. Units: SI inside; mm, g, mm², mL, rpm in the report.

import type { Quat } from '../../../liquid/math/quat';
import { Vec3 } from '../../../liquid/math/vec3';
import { MOLAR_MASS, type SolidKind } from '../../../liquid/solids/kinds';
import type { LiquidWorld } from '../../../liquid/world';

export interface BenchSolid {
  id: string;
  kind: SolidKind;
  /** edge, diameter or length, m */
  size: number;
  /** where its centre starts, m */
  position: Vec3;
  orientation?: Quat;
}

export interface SolidReport {
  kind: SolidKind;
  /** the glass it is in, or null (on the bench, in the air, in a hand) */
  in: string | null;
  held: boolean;
  position_mm: [number, number, number];
  size_mm: number;
  mass_g: number;
  /** the fraction of its volume below the liquid's surface */
  submerged_fraction: number;
  /** the wetted surface, mm² (the area a surface reaction works on) */
  wetted_area_mm2: number;
  /** ice melted so far, as water, mL */
  melted_mL: number;
  /** a stir bar's spin, rpm */
  spin_rpm: number;
  /** its material taken by surface reactions so far, mg (marble dissolved in acid, zinc corroded) */
  reacted_mg: number;
  /** metal plated on it by a displacement (copper on zinc), mg */
  deposit_mg: number;
}

const _p = new Vec3();

/** Each body's report, by id. */
export function solidsReport(world: LiquidWorld): Record<string, SolidReport> {
  const out: Record<string, SolidReport> = Object.create(null);
  const S = world.solids;
  for (const b of S.bodies) {
    if (b.host >= 0) world.containers[b.host].toWorld(b.position, _p);
    else _p.copy(b.position);
    out[b.id] = {
      kind: b.kind,
      in: b.host >= 0 ? world.containers[b.host].id : null,
      held: b.held,
      position_mm: [_p.x * 1e3, _p.y * 1e3, _p.z * 1e3],
      size_mm: b.size * 1e3,
      mass_g: b.mass * 1e3,
      submerged_fraction: b.host >= 0 ? b.fraction : 0,
      wetted_area_mm2: b.host >= 0 ? b.wettedArea * 1e6 : 0,
      melted_mL: (b.melted / 1000) * 1e6,
      spin_rpm: (b.spin * 60) / (2 * Math.PI),
      reacted_mg: b.reacted * (MOLAR_MASS[b.kind] ?? 0) * 1e6,
      deposit_mg: b.deposit * 1e6,
    };
  }
  return out;
}
