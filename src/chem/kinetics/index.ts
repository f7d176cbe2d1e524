// The registry of slow processes (docs/kinetics.md): every RateProcess a run may use.
// The lab gives a channel (one extent tracer) only to those whose reactants some primary of the
// run holds (src/lab/rate-channels.ts), so a bench without them carries nothing extra.
// Add a process here and it is integrated in every container's chemistry step.

import { GAS_PROCESSES } from './gases';
import type { RateProcess } from './rate-process';
import { REDOX_PROCESSES } from './redox';
import { SURFACE_PROCESSES } from './surface';

export { requiredComponents, type OutsideTerm, type RateProcess, type RateState } from './rate-process';
export { SURFACE_PROCESSES, SurfaceReaction } from './surface';
export { GAS_IDS, GAS_PROCESSES, HENRY, henryConstant, type HenryData } from './gases';
export { REDOX_PROCESSES, RedoxReaction, type RedoxRateLaw } from './redox';

export const RATE_PROCESSES: readonly RateProcess[] = [...GAS_PROCESSES, ...REDOX_PROCESSES, ...SURFACE_PROCESSES];
