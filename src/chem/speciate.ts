/**
 * Convenience entry point: `speciate(solution, opts)` solves with a shared Speciator.
 * Pass `opts.out` to reuse a result object and `opts.warm` (often the same object)
 * to warm-start from the container's previous solve. Units: see speciation.ts.
 */
import { Speciation } from './speciation';
import { type SpeciateOptions, Speciator } from './speciator';
import type { Solution } from './solution';

const shared = new Speciator();

export interface SpeciateCallOptions extends SpeciateOptions {
  /** Result object to fill (reused, no allocation); a new one when omitted. */
  readonly out?: Speciation;
}

export function speciate(solution: Solution, opts: SpeciateCallOptions = {}): Speciation {
  return shared.solve(solution, opts.out ?? new Speciation(), opts);
}
