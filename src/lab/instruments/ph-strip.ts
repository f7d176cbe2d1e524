// pH test strips, universal indicator paper: a pad of strips; each dip wets a fresh
// strip in the liquid at the glass's surface (the top of the interior plane, where a strip
// dipped a few mm meets it), and the strip takes the universal indicator's colour at the pH of
// that local mixture (src/chem/indicator-paper.ts), to compare with the printed chart. A strip
// keeps its colour once dipped (it does not dry or bleed here). Units: pH, m.

import { nearestChartPH, paperColour } from '../../chem/index';

/** how far below the surface the strip's pad sits, m */
export const STRIP_DEPTH = 0.004;

export class PhStrips {
  /** the glass the last strip was dipped in, or null (none dipped yet) */
  in: string | null = null;
  /** the pH the last strip met, or null */
  pH: number | null = null;
  /** strips used */
  used = 0;

  constructor(readonly id: string) {}

  /** The last strip's colour, '#rrggbb' (DRY_PAPER before any dip). */
  get color(): string {
    return this.pH === null ? DRY_PAPER : paperColour(this.pH);
  }

  /** The chart entry the last strip matches by colour, pH, or null. */
  get chartPH(): number | null {
    return this.pH === null ? null : nearestChartPH(this.color);
  }
}

/** dry universal indicator paper (pale yellow-orange) */
export const DRY_PAPER = '#f4e3b0';
