// The hot plates' magnetic stirrers: each plate's stirrer speed, and which glass stands on a
// running plate (the world's per-glass stirrer speeds, solids.stirrerRpm, set before each world
// step; the stir bar in that glass spins). `standsOn` is the one test of a glass on a plate the
// heater (hotplate.ts) shares. Units: SI (m), rpm.

import type { Container } from '../../../liquid/container';
import { Vec3 } from '../../../liquid/math/vec3';
import type { LiquidWorld } from '../../../liquid/world';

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
