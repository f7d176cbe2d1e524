// The volumetric pipette with its filler as a model object. The filler's modes:
// 'draw' sucks liquid up through the tip at PIPETTE_DRAW_RATE from the glass whose liquid the tip
// is in (LiquidWorld.transfer); 'to-mark' does the same and stops when the meniscus bottom is on
// the ring mark (the careful hand that closes the filler's valve; the script's filler); 'hold'
// keeps it; 'release' lets it run out freely through the tip by the orifice law
// Q = C_d·(π d²/4)·√(2 g h) (C_d 0.61, d 0.7 mm, as the burette's tip: 10 mL in about 25 s) until
// only the tip's residue is left, which a pipette keeps (it is calibrated to deliver: the mark
// holds nominal + residue, src/liquid/volumetric/glassware.ts). Units: SI (m, m³, s).

import { PIPETTE_DRAW_RATE, tipOutflow } from '../../../liquid/volumetric/delivery';

export { PIPETTE_DRAW_RATE };
/** The filler's modes, in the order the action log numbers them (op 8). */
export const SUCTION_MODES = ['hold', 'draw', 'to-mark', 'release'] as const;
export type SuctionMode = (typeof SUCTION_MODES)[number];

/** Free outflow through the pipette's tip under head h (m), m³/s. */
export function pipetteOutflow(h: number, g: number): number {
  return tipOutflow(h, g);
}

export class Pipette {
  mode: SuctionMode = 'hold';

  constructor(
    /** the pipette's container id */
    readonly id: string,
    /** what the pipette holds with the meniscus bottom on its mark, m³ */
    readonly markVolume: number,
    /** what stays in the tip after free delivery, m³ */
    readonly residue: number,
  ) {}
}
