// The liquid at one point of a glass: the mixing fractions of the lab's primary
// solutions in the container's interior colour plane (the vertical lattice through the axis,
// src/liquid/colour/interior-plane.ts) at a local offset and height, as a one-litre Solution,
// and its equilibrium pH from its own Speciator (warm-started). What a pH electrode or a test
// strip meets is this local mixture, not the bulk: an unstirred glass is uneven until the
// lattice's diffusion (or stirring, or inverting) evens it. It is solved at the glass's temperature
// (heat is carried well mixed, src/lab/heat.ts). Units: m (offsets, heights), mol/L, °C.
// Allocation-free after construction.

import { Solution, Speciation, Speciator, SYSTEM } from '../../chem/index';
import type { Container } from '../../liquid/container';
import { COLOUR_CHANNELS } from '../../liquid/mixing';
import type { PrimaryTable } from '../primaries';

export class LocalMixture {
  readonly solution = new Solution(1);
  readonly speciation = new Speciation();
  private readonly speciator = new Speciator();
  private readonly cell: Float64Array;
  private solved = false;

  constructor(
    readonly table: PrimaryTable,
    channels: number,
  ) {
    this.cell = new Float64Array(Math.max(COLOUR_CHANNELS + table.size, channels));
  }

  /**
   * The pH of the liquid at local offset `x` (m, along the interior plane) and `h` (m above the
   * inside bottom) in `c`; null where there is no liquid there (above the level, or an empty glass).
   */
  pHAt(c: Container, x: number, h: number, temperature_C = 25): number | null {
    if (!(c.volume > 0) || !(h >= 0) || h > c.level) return null;
    c.mixing.plane.colourAt(x, h, this.cell);
    const s = this.solution;
    const a = s.amounts_mol;
    a.fill(0);
    let f = 0;
    const P = this.table.size;
    for (let j = 0; j < P; j++) {
      const fj = Math.max(0, this.cell[COLOUR_CHANNELS + j]);
      if (!(fj > 0)) continue;
      f += fj;
      const per = this.table.list[j].perLitre.amounts_mol;
      for (let i = 0; i < SYSTEM.nComp; i++) a[i] += fj * per[i];
    }
    if (!(f > 0)) return null;
    for (let i = 0; i < SYSTEM.nComp; i++) a[i] /= f;
    s.volume_L = 1;
    const warm = this.solved && this.speciation.converged && this.speciation.status === 'ok' ? this.speciation : null;
    this.speciator.solve(s, this.speciation, { warm, temperature_C });
    if (!this.speciation.converged && warm) this.speciator.solve(s, this.speciation, { temperature_C });
    this.solved = true;
    const pH = this.speciation.pH;
    return Number.isFinite(pH) ? pH : null;
  }
}
