// The learner's launch parameters, validated with zod in the style of params.ts: a
// bad value is refused whole and named in `warnings`. `?seed=` (in a lesson) is the learner's
// seed for their hidden unknowns, set by a teacher; `?lms=scorm12` asks for the SCORM 1.2 API
// of the LMS around the page; cmi5 launch parameters (cmi5 §8.1: endpoint, fetch, registration…)
// are recognised here by name only — the LMS layer (src/lms, loaded on demand) validates them.

import { z } from 'zod';
import { isCmi5Launch } from '../lms/launch';

export interface LearnerParams {
  /** the teacher's seed for this learner's unknowns, or null (the per-browser id) */
  seed: string | null;
  lms: 'cmi5' | 'scorm12' | null;
  warnings: string[];
}

const SEED = z.string().regex(/^[\p{L}\p{N}_.@:-]{1,64}$/u, 'expected 1–64 letters, digits or _ . @ : -');
const LMS = z.enum(['scorm12']);

export function parseLearnerParams(search: string): LearnerParams {
  const q = new URLSearchParams(search.slice(0, 8192));
  const warnings: string[] = [];
  const read = <T>(key: string, schema: z.ZodType<T>): T | null => {
    const raw = q.get(key);
    if (raw === null) return null;
    const r = schema.safeParse(raw);
    if (r.success) return r.data;
    warnings.push(`?${key}: ${r.error.issues[0]?.message ?? 'invalid'}`);
    return null;
  };
  const cmi5 = isCmi5Launch(q);
  const lms = read('lms', LMS);
  return { seed: read('seed', SEED), lms: cmi5 ? 'cmi5' : lms, warnings };
}
