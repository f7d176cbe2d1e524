// URL parameters, validated with zod against fixed vocabularies and ranges (issue 7 "Bad
// input"). Nothing from the URL reaches the DOM as markup. A malformed value falls back to its
// default (the lab still starts); `warnings` names each rejected parameter so the app can log it.

import { z } from 'zod';

export interface LaunchParams {
  /** install the IWER emulated headset (Quest 3) before the VR button is made */
  xrEmulate: boolean;
  /** show the frame-time overlay from the start */
  perf: boolean;
  /** particle renderer, for measurement: 'points' (default) or 'instanced' */
  particles: 'points' | 'instanced';
  /** keep the faucet running at this many particles per second into the sink (bench), 0 = off */
  stress: number;
  /** drive the lab with seeded random input (issue 7, PhET's ?fuzz) */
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
const FIELDS = {
  xr: z.literal('emulate'),
  perf: flag,
  particles: z.enum(['points', 'instanced']),
  stress: z.coerce.number().int().min(0).max(40000),
  fuzz: flag,
  seed: z.string().regex(/^\d{1,10}$/).transform(Number).pipe(z.number().int().min(0).max(0xffffffff)),
  fuzzRate: z.coerce.number().min(0.1).max(500),
  ea: flag,
  autosave: z.literal('off'),
} as const;

type Field = keyof typeof FIELDS;

export function parseParams(search: string): LaunchParams {
  const q = new URLSearchParams(search.slice(0, 4096));
  const warnings: string[] = [];
  const get = <K extends Field>(key: K): z.output<(typeof FIELDS)[K]> | undefined => {
    const raw = q.get(key);
    if (raw === null) return undefined;
    const r = FIELDS[key].safeParse(raw.slice(0, 64));
    if (r.success) return r.data as z.output<(typeof FIELDS)[K]>;
    warnings.push(`?${key}: ${r.error.issues[0]?.message ?? 'invalid'}`);
    return undefined;
  };
  return {
    xrEmulate: get('xr') === 'emulate',
    perf: get('perf') !== undefined,
    particles: get('particles') ?? 'points',
    stress: get('stress') ?? 0,
    fuzz: get('fuzz') !== undefined,
    seed: get('seed') ?? 1,
    fuzzRate: get('fuzzRate') ?? 30,
    ea: get('ea') !== undefined,
    noAutosave: get('autosave') === 'off',
    warnings,
  };
}
