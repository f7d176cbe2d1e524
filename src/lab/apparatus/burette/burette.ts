// The burette's stopcock as a model object. Flow through the opened stopcock and
// the tip follows the orifice law on the head of liquid above the tip:
//   Q = C_d · A(open) · √(2 g h),   A(open) = open · π d²/4,
// with C_d = 0.61 (a sharp-edged orifice; docs/model.md "The burette") and d = 0.7 mm the
// tip's bore, so a full 50 mL burette runs at about 0.8 mL/s when fully open. The stopcock's
// plug is taken to expose its bore linearly with the turn `open` (0 closed … 1 fully open).
// Below BURETTE_JET_FLOW the liquid leaves drop by drop: it gathers in a pendant drop at the
// tip, still counted in the burette (so volume is conserved to the last bit), and falls as one
// drop when it reaches the Tate's-law volume V = 2π r γ f /(ρ g) of the tip (r = 1.2 mm outer
// radius, Harkins–Brown factor f = 0.62: 0.036 mL). Above it the liquid leaves as a stream.
// Units: SI (m, m³, s).

import { TIP_BORE, TIP_DISCHARGE_COEFFICIENT } from '../../../liquid/volumetric/delivery';
import { G0, WATER_DENSITY, WATER_SURFACE_TENSION } from '../../../liquid/volumetric/meniscus';

/** Discharge coefficient of the tip (a sharp-edged orifice; src/liquid/volumetric/delivery.ts). */
export const BURETTE_DISCHARGE_COEFFICIENT = TIP_DISCHARGE_COEFFICIENT;
/** Bore of the tip, m. */
export const BURETTE_TIP_BORE = TIP_BORE;
/** The tip's end below the cavity's bottom (the stopcock and a 60 mm tip), m. */
export const BURETTE_TIP_BELOW = 0.075;
/** Outer radius of the tip where the drop hangs, m. */
export const BURETTE_TIP_OUTER_RADIUS = 0.0012;
/** Harkins–Brown correction factor for the drop that falls (r/V^⅓ ≈ 1). */
export const HARKINS_BROWN = 0.62;
/** One drop from the burette's tip, m³ (Tate's law with the Harkins–Brown factor: about 0.036 mL). */
export const BURETTE_DROP_VOLUME = (2 * Math.PI * BURETTE_TIP_OUTER_RADIUS * WATER_SURFACE_TENSION * HARKINS_BROWN) / (WATER_DENSITY * G0);
/** Above this flow the tip runs a stream, below it drips, m³/s (0.15 mL/s, about four drops a second). */
export const BURETTE_JET_FLOW = 0.15e-6;
/** A drop leaves the tip at this speed, m/s; the stream at the orifice velocity √(2gh)·C_v (C_v ≈ 0.97, capped at 1 m/s). */
export const BURETTE_DROP_SPEED = 0.1;

/** The orifice's open area at stopcock opening `open` (0..1), m². */
export function stopcockArea(open: number): number {
  const o = Math.max(0, Math.min(1, open));
  return (o * Math.PI * BURETTE_TIP_BORE * BURETTE_TIP_BORE) / 4;
}

/** The orifice law: flow at opening `open` under head `h` (m) of liquid above the tip, m³/s. */
export function orificeFlow(open: number, h: number, g = G0): number {
  return h > 0 ? BURETTE_DISCHARGE_COEFFICIENT * stopcockArea(open) * Math.sqrt(2 * g * h) : 0;
}

export class Burette {
  /** 0 closed … 1 fully open */
  open = 0;
  /** liquid that has run into the hanging drop at the tip, m³ (still in the burette's volume) */
  pendant = 0;
  /** drops that have fallen */
  drops = 0;
  /** the flow in the last step, m³/s */
  flow = 0;
  /** the last step's flow left drop by drop (not a stream) */
  dripping = true;

  constructor(
    /** the burette's container id */
    readonly id: string,
  ) {}

  /**
   * One step: adds the flow at head `h` over `dt` to the pendant drop, capped at what the glass
   * holds, and returns how much leaves now (m³); `dripping` says whether as a drop or a stream.
   */
  advance(h: number, dt: number, held: number, g = G0): number {
    this.flow = this.open > 0 ? orificeFlow(this.open, h, g) : 0;
    this.pendant = Math.min(held, this.pendant + this.flow * dt);
    this.dripping = this.flow <= BURETTE_JET_FLOW;
    if (!this.dripping) return this.pendant;
    return this.pendant >= BURETTE_DROP_VOLUME ? BURETTE_DROP_VOLUME : 0;
  }

  /** The liquid that left (m³) leaves the pendant drop. */
  left(v: number): void {
    this.pendant = this.pendant - v > 1e-18 ? this.pendant - v : 0;
    if (this.dripping && v > 0) this.drops++;
  }
}
