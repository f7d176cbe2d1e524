/**
 * Settling of precipitate: per solid, the suspended and settled amounts (mol).
 * New precipitate appears suspended; the suspended part settles as first-order decay,
 *   suspended(t + dt) = suspended(t) · exp(−dt / τ),  τ = SETTLING_TIME_S (20 s default,
 * "settles over tens of seconds" as fine precipitates do in a beaker). Dissolution
 * removes suspended solid first, then settled. `stir()` resuspends everything.
 * A pure model object: the liquid world calls `update(speciation.solids_mol, dt)` each
 * step and reads `suspended_mol` for the turbidity. Units: mol, s.
 */
import { SYSTEM } from './database';

export const SETTLING_TIME_S = 20;

export class Sediment {
  readonly suspended_mol = new Float64Array(SYSTEM.nSolids);
  readonly settled_mol = new Float64Array(SYSTEM.nSolids);

  constructor(readonly settlingTime_s = SETTLING_TIME_S) {
    if (!(settlingTime_s > 0)) throw new Error(`Sediment: settling time must be > 0 s, got ${settlingTime_s}`);
  }

  /** Follow the equilibrium solid amounts (mol) and settle for dt seconds. */
  update(solids_mol: ArrayLike<number>, dt_s: number): void {
    const decay = Math.exp(-Math.max(0, dt_s) / this.settlingTime_s);
    const sus = this.suspended_mol;
    const set = this.settled_mol;
    for (let s = 0; s < sus.length; s++) {
      const target = Math.max(solids_mol[s] , 0);
      const delta = target - (sus[s] + set[s]);
      if (delta > 0) sus[s] += delta;
      else if (delta < 0) {
        const fromSus = Math.min(sus[s], -delta);
        sus[s] -= fromSus;
        set[s] = Math.max(0, set[s] + delta + fromSus);
      }
      const settling = sus[s] * (1 - decay);
      sus[s] -= settling;
      set[s] += settling;
    }
  }

  /** Stirring lifts all settled solid back into suspension. */
  stir(): void {
    for (let s = 0; s < this.suspended_mol.length; s++) {
      this.suspended_mol[s] += this.settled_mol[s];
      this.settled_mol[s] = 0;
    }
  }

  /** Settled mass of every solid, mg, keyed by solid id (for reports). Allocates. */
  settledReport_mg(): Record<string, number> {
    const out: Record<string, number> = {};
    this.settled_mol.forEach((n, s) => {
      if (n > 0) out[SYSTEM.solidIds[s]] = n * SYSTEM.solidMolarMass[s] * 1e3;
    });
    return out;
  }
}
