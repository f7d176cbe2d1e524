// URL parameters, validated with zod against fixed vocabularies and ranges.
// Nothing from the URL reaches the DOM as markup. A malformed value falls back to its
// default (the lab still starts); `warnings` names each rejected parameter so the app can log it.
// Each value is checked whole: no cut before the check, numbers in plain decimal
// only (no '0x10', no spaces, no empty value). `?stress` is bounded by the particle pool;
// `?frameclock=90` (24–240 Hz) is the browser bench's fixed frame clock.

import { z } from 'zod';
import { PARTICLE_CAPACITY } from '../lab/bench-layout';

/** the longest value accepted, characters */
const MAX_VALUE_LENGTH = 64;
/** the most `?stress` particles per second: the lab's particle pool holds this many at once */
export const STRESS_MAX = PARTICLE_CAPACITY;

export interface LaunchParams {
  /** install the IWER emulated headset (Quest 3) before the VR button is made */
  xrEmulate: boolean;
  /** show the frame-time overlay from the start */
  perf: boolean;
  /** particle renderer, for measurement: 'points' (default) or 'instanced' */
  particles: 'points' | 'instanced';
  /** keep the faucet running at this many particles per second into the sink (bench), 0 = off */
  stress: number;
  /** advance every frame by 1/frameClock s whatever the display does (the bench's honest
   * per-frame figures at a headset's rate on a slow renderer), null = real time */
  frameClock: number | null;
  /** drive the lab with seeded random input (PhET's ?fuzz) */
  fuzz: boolean;
  /** the fuzzer's seed (a 32-bit unsigned integer) */
  seed: number;
  /** fuzz input events per second */
  fuzzRate: number;
  /** runtime assertions of the model's invariants (PhET's ?ea) */
  ea: boolean;
  /** no autosave and no restore (tests and the fuzzer start from the bench layout) */
  noAutosave: boolean;
  /** parameters that were present but rejected, with why (never echoed into markup) */
  warnings: string[];
}

const flag = z.enum(['', '1', 'true', 'on']);
/** a plain decimal number, the whole value */
const decimal = z
  .string()
  .regex(/^(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/, 'expected a plain decimal number')
  .transform(Number);
const FIELDS = {
  xr: z.literal('emulate'),
  perf: flag,
  particles: z.enum(['points', 'instanced']),
  stress: z.string().regex(/^\d{1,9}$/, 'expected a whole number of particles per second').transform(Number),
  frameclock: decimal.pipe(z.number().min(24).max(240)),
  fuzz: flag,
  seed: z.string().regex(/^\d{1,10}$/).transform(Number).pipe(z.number().int().min(0).max(0xffffffff)),
  fuzzRate: decimal.pipe(z.number().min(0.1).max(500)),
  ea: flag,
  autosave: z.literal('off'),
} as const;

type Field = keyof typeof FIELDS;

export function parseParams(search: string): LaunchParams {
  const warnings: string[] = [];
  // Read whole, never cut: a cut query could end inside a value and pass what is left.
  // Parsing is linear, and each value is refused past MAX_VALUE_LENGTH before it is checked.
  const q = new URLSearchParams(search);
  const get = <K extends Field>(key: K): z.output<(typeof FIELDS)[K]> | undefined => {
    const raw = q.get(key);
    if (raw === null) return undefined;
    if (raw.length > MAX_VALUE_LENGTH) {
      warnings.push(`?${key}: longer than ${MAX_VALUE_LENGTH} characters`);
      return undefined;
    }
    const r = FIELDS[key].safeParse(raw);
    if (r.success) return r.data as z.output<(typeof FIELDS)[K]>;
    warnings.push(`?${key}: ${r.error.issues[0]?.message ?? 'invalid'}`);
    return undefined;
  };
  return {
    xrEmulate: get('xr') === 'emulate',
    perf: get('perf') !== undefined,
    particles: get('particles') ?? 'points',
    stress: boundStress(get('stress') ?? 0, warnings),
    frameClock: get('frameclock') ?? null,
    fuzz: get('fuzz') !== undefined,
    seed: get('seed') ?? 1,
    fuzzRate: get('fuzzRate') ?? 30,
    ea: get('ea') !== undefined,
    noAutosave: get('autosave') === 'off',
    warnings,
  };
}

/** `?stress` above what the particle pool holds runs at the bound, with a warning naming it. */
function boundStress(v: number, warnings: string[]): number {
  if (v <= STRESS_MAX) return v;
  warnings.push(`?stress: at most ${STRESS_MAX} particles/s (the particle pool holds ${PARTICLE_CAPACITY}); running at ${STRESS_MAX}`);
  return STRESS_MAX;
}
