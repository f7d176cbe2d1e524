// The electronic balance under a glass: reads the glass plus its contents to 0.01 g.
// Approximations (docs/model.md "Instruments"): the glass's mass is its wall — the inner
// surface (side by the radius profile, plus the base disc) times the wall thickness times
// borosilicate glass's density 2230 kg/m³ (fittings such as a stopcock are not counted); the
// liquid's mass is water's density at 25 °C (997.05 kg/m³) times its volume plus the dissolved
// components' mass (Σ n·M; volumes are additive in the model, so solutes add mass, not volume:
// 0.1 M NaCl reads 5.8 g/L over water where the real solution is 4.1 g/L heavier). Units: kg, m, g.

import { SYSTEM } from '../../chem/index';
import type { ContainerShape } from '../../liquid/geometry/shape';

export const GLASS_DENSITY = 2230;
export const WATER_DENSITY_25C = 997.05;
/** the balance's resolution, g */
export const BALANCE_RESOLUTION_G = 0.01;

/** The glass's own mass, kg. */
export function glassMass(shape: ContainerShape): number {
  const p = shape.profile;
  const n = 64;
  let area = Math.PI * p.radiusAt(0) * p.radiusAt(0);
  for (let i = 0; i < n; i++) {
    const h0 = (p.height * i) / n;
    const h1 = (p.height * (i + 1)) / n;
    const r0 = p.radiusAt(h0);
    const r1 = p.radiusAt(h1);
    area += Math.PI * (r0 + r1) * Math.sqrt((h1 - h0) * (h1 - h0) + (r1 - r0) * (r1 - r0));
  }
  return area * shape.wall * GLASS_DENSITY;
}

/** The liquid's mass, kg, from its volume (m³) and its component amounts (mol). */
export function liquidMass(volume: number, amounts: ArrayLike<number>): number {
  let m = volume * WATER_DENSITY_25C;
  for (let j = 0; j < SYSTEM.nComp; j++) m += amounts[j] * SYSTEM.componentMolarMass[j] * 1e-3;
  return Math.max(0, m);
}

/** What the balance shows, g (to its resolution). */
export function balanceReading(mass_kg: number): number {
  return Math.round((mass_kg * 1e3) / BALANCE_RESOLUTION_G) * BALANCE_RESOLUTION_G;
}
