// The digital probe thermometer (heat: src/lab/heat.ts). It reads the
// temperature around its tip — the liquid's when the tip is under the surface of the glass it is
// in, else the room's air — through the probe's first-order lag: a stainless-steel probe's t90 is
// about 9 s in water (τ = t90/ln 10 ≈ 4 s, typical of a school probe thermometer's data sheet)
// and several times longer in still air (τ ≈ 30 s). The liquid's temperature is the container's
// bulk value (heat is carried well mixed, heat.ts). Units: °C, m, s.

import * as pm from '../../liquid/math/portable';
import { ROOM_TEMPERATURE_C } from '../heat';

export { ROOM_TEMPERATURE_C };

/** the probe's time constant in liquid and in air, s */
export const THERMOMETER_TAU_LIQUID_S = 4;
export const THERMOMETER_TAU_AIR_S = 30;

export class Thermometer {
  /** the glass the probe is in, or null */
  in: string | null = null;
  /** the tip's offset from the axis and height above the inside bottom, m */
  x = 0;
  h = 0;
  /** the probe's own temperature: what the display shows, °C */
  value = ROOM_TEMPERATURE_C;
  private readonly kLiquid: number;
  private readonly kAir: number;

  constructor(
    readonly id: string,
    dt = 1 / 120,
  ) {
    this.kLiquid = 1 - pm.exp(-dt / THERMOMETER_TAU_LIQUID_S);
    this.kAir = 1 - pm.exp(-dt / THERMOMETER_TAU_AIR_S);
  }

  /** One fixed step: the probe follows the temperature around its tip (°C; null: in air). */
  advance(surrounding_C: number | null): void {
    const target = surrounding_C ?? ROOM_TEMPERATURE_C;
    if (!Number.isFinite(target)) return;
    this.value += (target - this.value) * (surrounding_C === null ? this.kAir : this.kLiquid);
  }

  /** the reading, °C */
  get reading(): number {
    return this.value;
  }
}
