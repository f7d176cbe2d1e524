// The solids on a bench (docs/model.md "Beyond the paper: solids in the liquid"): the
// bodies the bench starts with (ice cubes, marble chips, zinc granules, stir bars) and the
// magnetic stirrers of the hot plates, as the lab model holds them. Before each world step the
// stirrers tell the world which glass stands on a running plate (solids.stirrerRpm); the report
// gives each body's glass, pose, size, mass, wetted area and melt — the account a surface
// reaction draws on. Units: SI inside; mm, g, mm², mL, rpm in the report.

import type { Container } from '../liquid/container';
import type { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import { MOLAR_MASS, type SolidKind } from '../liquid/solids/kinds';
import type { LiquidWorld } from '../liquid/world';

export interface BenchSolid {
  id: string;
  kind: SolidKind;
  /** edge, diameter or length, m */
  size: number;
  /** where its centre starts, m */
  position: Vec3;
  orientation?: Quat;
}

/** A hot plate with a magnetic stirrer: its top's centre (m) and half its top's width (m). */
export interface BenchPlate {
  id: string;
  position: Vec3;
  halfWidth?: number;
}

/** the stirrer's range, rpm */
export const STIRRER_MAX_RPM = 1500;
/** a plate's top is this wide each way from its centre, m (a 180 mm square plate) */
export const PLATE_HALF_WIDTH = 0.09;
/** a glass stands on a plate when its base is within this height of the plate's top, m */
export const ON_PLATE_HEIGHT = 0.01;
/** and upright within this tilt, rad */
const ON_PLATE_TILT = 0.35;

/** Whether `c` stands on the plate `p` (upright, its base on the top): the one test the heater and the stirrer share. */
export function standsOn(c: Container, p: { position: Vec3; halfWidth: number }): boolean {
  const q = c.position;
  return Math.abs(q.x - p.position.x) < p.halfWidth && Math.abs(q.z - p.position.z) < p.halfWidth && Math.abs(q.y - p.position.y) < ON_PLATE_HEIGHT && c.tilt() < ON_PLATE_TILT;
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

export class Stirrers {
  readonly plates = new Map<string, { id: string; position: Vec3; halfWidth: number; rpm: number }>();

  constructor(specs: readonly BenchPlate[]) {
    for (const p of specs) this.plates.set(p.id, { id: p.id, position: new Vec3().copy(p.position), halfWidth: p.halfWidth ?? PLATE_HALF_WIDTH, rpm: 0 });
  }

  /** Sets a plate's stirrer, rpm (clamped to 0…STIRRER_MAX_RPM); false for an unknown plate or a non-finite speed. */
  set(id: string, rpm: number): boolean {
    const p = this.plates.get(id);
    if (!p || !Number.isFinite(rpm)) return false;
    p.rpm = Math.max(0, Math.min(STIRRER_MAX_RPM, rpm));
    return true;
  }

  /** Which glass stands on a running plate: the world's per-glass stirrer speeds for the next step. */
  apply(world: LiquidWorld): void {
    const rpm = world.solids.stirrerRpm;
    if (rpm.length !== world.containers.length) return;
    rpm.fill(0);
    if (!this.plates.size) return;
    for (let ci = 0; ci < world.containers.length; ci++) {
      const c = world.containers[ci];
      for (const p of this.plates.values()) {
        if (p.rpm > 0 && standsOn(c, p)) rpm[ci] = p.rpm;
      }
    }
  }

  reset(): void {
    for (const p of this.plates.values()) p.rpm = 0;
  }

  snapshot(): Record<string, number> | undefined {
    if (!this.plates.size) return undefined;
    const o: Record<string, number> = Object.create(null);
    for (const p of this.plates.values()) o[p.id] = p.rpm;
    return o;
  }

  restore(saved: Record<string, unknown> | undefined): void {
    for (const p of this.plates.values()) {
      const v = saved?.[p.id];
      p.rpm = typeof v === 'number' && Number.isFinite(v) ? Math.max(0, Math.min(STIRRER_MAX_RPM, v)) : 0;
    }
  }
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
