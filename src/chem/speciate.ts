/**
 * Convenience entry point: `speciate(solution, opts)` solves with a shared Speciator.
 * Pass `opts.out` to reuse a result object and `opts.warm` (often the same object)
 * to warm-start from the container's previous solve. Units: see Speciation.ts.
 */
import { Speciation } from './Speciation';
import { type SpeciateOptions, Speciator } from './Speciator';
import type { Solution } from './Solution';

const shared = new Speciator();

export interface SpeciateCallOptions extends SpeciateOptions {
  /** Result object to fill (reused, no allocation); a new one when omitted. */
  readonly out?: Speciation;
}

export function speciate(solution: Solution, opts: SpeciateCallOptions = {}): Speciation {
  return shared.solve(solution, opts.out ?? new Speciation(), opts);
}
