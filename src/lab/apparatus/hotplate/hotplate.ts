// The hot plates' heaters (docs/chemistry-in-the-liquid.md "Heat"): each plate of the
// bench (the same plates whose magnetic stirrers stirrers.ts runs) has a heater that is
// off or on at a set temperature. Its ceramic top follows the setting with a first-order lag
// (PLATE_TAU_S: a plate takes minutes to come up to temperature and stays hot for minutes after
// it is switched off — the view's HOT warning); a glass standing on the top (upright, its base
// within PLATE_HALF_WIDTH of the centre each way and ON_PLATE_HEIGHT of the top) is heated through
// its bottom (heat.ts ContainerHeat.plate_C, PLATE_H_W_M2K). Inputs come only through LabModel
// (setHotplate). Units: SI inside, °C.

import * as pm from '../../../liquid/math/portable';
import type { Vec3 } from '../../../liquid/math/vec3';
import { ROOM_TEMPERATURE_C } from '../../heat';
import type { LabChemistry } from '../../lab-chemistry';
import { type BenchPlate, PLATE_HALF_WIDTH, standsOn } from './stirrers';

/** the settings a plate takes, °C (a laboratory hot plate's range; the liquid itself stops at boiling) */
export const PLATE_SET_RANGE_C: readonly [number, number] = [30, 350];
/** time constant of the plate's top following its setting, s (a ceramic-top plate: ≈ 5 min to 350 °C) */
export const PLATE_TAU_S = 90;
/** the top counts as hot (the view's warning) above this, °C */
export const PLATE_HOT_C = 45;

export interface HeaterState {
  readonly id: string;
  /** the top's centre, m */
  readonly position: Vec3;
  readonly halfWidth: number;
  /** the setting, °C, or null: off */
  set_C: number | null;
  /** the top's temperature now, °C */
  surface_C: number;
}

export interface HotplateReport {
  /** the setting, °C, or "off" */
  set_C: number | 'off';
  /** the top's temperature, °C to 0.1 */
  surface_C: number;
  /** the glasses standing on it */
  under: string[];
}

export class Heaters {
  readonly plates = new Map<string, HeaterState>();
  private readonly decay: number;

  constructor(specs: readonly BenchPlate[], dt: number) {
    for (const p of specs) this.plates.set(p.id, { id: p.id, position: p.position.clone(), halfWidth: p.halfWidth ?? PLATE_HALF_WIDTH, set_C: null, surface_C: ROOM_TEMPERATURE_C });
    this.decay = pm.exp(-dt / PLATE_TAU_S);
  }

  /** Switches a plate's heater to `set_C` °C (clamped to PLATE_SET_RANGE_C) or off (null). False for an unknown plate or a non-finite setting. */
  set(id: string, set_C: number | null): boolean {
    const p = this.plates.get(id);
    if (!p || (set_C !== null && !Number.isFinite(set_C))) return false;
    p.set_C = set_C === null ? null : Math.max(PLATE_SET_RANGE_C[0], Math.min(PLATE_SET_RANGE_C[1], set_C));
    return true;
  }

  /** One fixed step: the tops follow their settings; each glass with chemistry learns the top it stands on (or null). */
  step(chemistry: LabChemistry): void {
    if (!this.plates.size) return;
    const a = this.decay;
    for (const p of this.plates.values()) {
      const target = p.set_C ?? ROOM_TEMPERATURE_C;
      p.surface_C = target + (p.surface_C - target) * a;
    }
    for (const cc of chemistry.containers) {
      const h = cc.heat;
      if (!h) continue;
      h.plate_C = null;
      for (const p of this.plates.values()) {
        if (standsOn(cc.container, p)) {
          h.plate_C = p.surface_C;
          break;
        }
      }
    }
  }

  reset(): void {
    for (const p of this.plates.values()) {
      p.set_C = null;
      p.surface_C = ROOM_TEMPERATURE_C;
    }
  }

  snapshot(): Record<string, { set_C: number | null; surface_C: number }> | undefined {
    if (!this.plates.size) return undefined;
    const o: Record<string, { set_C: number | null; surface_C: number }> = Object.create(null);
    for (const p of this.plates.values()) o[p.id] = { set_C: p.set_C, surface_C: p.surface_C };
    return o;
  }

  /** Restores saved heaters; anything missing or malformed is off and at room temperature. */
  restore(saved: unknown): void {
    this.reset();
    if (typeof saved !== 'object' || saved === null) return;
    const o = saved as Record<string, { set_C?: unknown; surface_C?: unknown } | undefined>;
    for (const p of this.plates.values()) {
      const s = o[p.id];
      if (!s) continue;
      if (typeof s.set_C === 'number') this.set(p.id, s.set_C);
      if (typeof s.surface_C === 'number' && Number.isFinite(s.surface_C)) p.surface_C = Math.max(-50, Math.min(500, s.surface_C));
    }
  }

  report(chemistry: LabChemistry): Record<string, HotplateReport> {
    const r: Record<string, HotplateReport> = Object.create(null);
    for (const p of this.plates.values()) {
      const under = chemistry.containers.filter((cc) => standsOn(cc.container, p)).map((cc) => cc.container.id);
      r[p.id] = { set_C: p.set_C ?? 'off', surface_C: Math.round(p.surface_C * 10) / 10, under };
    }
    return r;
  }
}
