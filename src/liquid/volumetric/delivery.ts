// Free delivery through a glass tip: the orifice law Q = C_d·(π d²/4)·√(2 g h) on the
// head h above the tip, shared by the burette's stopcock and the pipette (src/lab/burette.ts,
// src/lab/pipette.ts), and the time a volumetric pipette takes to run out to its residue, which
// the `pipette` action waits for. C_d = 0.61 (a sharp-edged orifice), d = 0.7 mm. SI units.

import type { ContainerShape } from '../geometry/shape';

/** Discharge coefficient of a glass tip (a sharp-edged orifice). */
export const TIP_DISCHARGE_COEFFICIENT = 0.61;
/** Bore of a burette's or pipette's tip, m. */
export const TIP_BORE = 0.0007;
/** A pipette filler draws this fast, m³/s (2 mL/s). */
export const PIPETTE_DRAW_RATE = 2e-6;

/** The orifice law through a glass bore of diameter `bore` (m) under head h (m), m³/s: a tip, a funnel's stem. */
export function orificeOutflow(bore: number, h: number, g: number): number {
  return h > 0 ? (TIP_DISCHARGE_COEFFICIENT * Math.PI * bore * bore * Math.sqrt(2 * g * h)) / 4 : 0;
}

/** Outflow through the tip fully open under head h (m), m³/s. */
export function tipOutflow(h: number, g: number): number {
  return orificeOutflow(TIP_BORE, h, g);
}

/** How long a volumetric pipette filled to its mark takes to run out freely to its residue, s (the model's own outflow, stepped at 1/120 s). */
export function pipetteDeliveryTime(shape: ContainerShape, g = 9.80665, dt = 1 / 120): number {
  const s = shape.scale;
  if (s?.direction !== 'mark') return 0;
  const residue = s.zero - s.range;
  let v = s.zero;
  let t = 0;
  while (v > residue + 1e-15 && t < 600) {
    v -= Math.min(v - residue, tipOutflow(shape.profile.levelFor(v), g) * dt);
    t += dt;
  }
  return t;
}
