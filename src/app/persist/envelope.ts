// What the lab autosave writes: a versioned
// envelope around the lab snapshot (src/lab/lab-snapshot.ts), validated with zod on load so a
// damaged or foreign record is recognised before anything is restored from it.

import { z } from 'zod';

export const AUTOSAVE_VERSION = 1;

export const AutosaveEnvelope = z.strictObject({
  app: z.literal('meniscus'),
  kind: z.literal('lab-autosave'),
  version: z.literal(AUTOSAVE_VERSION),
  savedAt: z.string().max(40),
  /** the bench the lab was built for: 'explore' or a lesson id */
  bench: z.string().min(1).max(100),
  lab: z.unknown(),
});

export type AutosaveEnvelope = z.infer<typeof AutosaveEnvelope>;

export function envelope(bench: string, lab: unknown, now = new Date()): AutosaveEnvelope {
  return { app: 'meniscus', kind: 'lab-autosave', version: AUTOSAVE_VERSION, savedAt: now.toISOString(), bench, lab };
}

/** The envelope, or an error naming the first bad field. */
export function readEnvelope(raw: unknown): { ok: true; value: AutosaveEnvelope } | { ok: false; error: string } {
  const r = AutosaveEnvelope.safeParse(raw);
  if (r.success) return { ok: true, value: r.data };
  const i = r.error.issues[0];
  return { ok: false, error: `${i.path.join('.') || '(root)'}: ${i.message}` };
}
