// What a cmi5 LMS tells the AU before it starts: the `LMS.LaunchData` State
// document (cmi5 §10: contextTemplate, launchMode, launchParameters, masteryScore, moveOn,
// returnURL, entitlementKey) and the learner's `cmi5LearnerPreferences` Agent Profile document
// (cmi5 §11: languagePreference, audioPreference), validated with zod. Anything that does not
// fit is refused whole and named, and the AU goes on with the defaults.

import { z } from 'zod';

export const LAUNCH_DATA_STATE_ID = 'LMS.LaunchData';
export const LEARNER_PREFS_PROFILE_ID = 'cmi5LearnerPreferences';

const MoveOn = z.enum(['Passed', 'Completed', 'CompletedAndPassed', 'CompletedOrPassed', 'NotApplicable']);
export type MoveOn = z.infer<typeof MoveOn>;
const LaunchMode = z.enum(['Normal', 'Browse', 'Review']);
export type LaunchMode = z.infer<typeof LaunchMode>;

export const LaunchData = z.object({
  /** cmi5 §10.2.1: merged into the context of every statement the AU sends */
  contextTemplate: z.record(z.string(), z.unknown()),
  /** cmi5 §10.2.2 */
  launchMode: LaunchMode,
  /** cmi5 §10.2.3 */
  launchParameters: z.string().max(10_000).optional(),
  /** cmi5 §10.2.4: the scaled score that passes, 0..1 */
  masteryScore: z.number().min(0).max(1).optional(),
  /** cmi5 §10.2.5 */
  moveOn: MoveOn,
  /** cmi5 §10.2.6: where the AU goes after `terminated` */
  returnURL: z
    .string()
    .max(2000)
    .refine((s) => /^https?:\/\//i.test(s), 'expected an http(s) URL')
    .optional(),
  /** cmi5 §10.2.7 */
  entitlementKey: z.record(z.string(), z.unknown()).optional(),
});
export type LaunchData = z.infer<typeof LaunchData>;

/** cmi5 §11 */
export const LearnerPreferences = z.object({
  languagePreference: z.string().max(500).optional(),
  audioPreference: z.enum(['on', 'off']).optional(),
});
export type LearnerPreferences = z.infer<typeof LearnerPreferences>;

/** What the AU assumes when the LMS gave no usable LaunchData (a non-conformant LMS): Normal, passed to move on. */
export const DEFAULT_LAUNCH_DATA: LaunchData = { contextTemplate: {}, launchMode: 'Normal', moveOn: 'CompletedAndPassed' };

/** The document, or the defaults and why not. */
export function readLaunchData(raw: unknown): { data: LaunchData; problem: string | null } {
  if (raw === undefined) return { data: DEFAULT_LAUNCH_DATA, problem: 'the LMS has no LaunchData for this launch (cmi5 §10); using Normal mode' };
  const r = LaunchData.safeParse(raw);
  if (r.success) return { data: r.data, problem: null };
  const i = r.error.issues[0];
  return { data: DEFAULT_LAUNCH_DATA, problem: `LaunchData ${i?.path.join('.') || '(root)'}: ${i?.message ?? 'invalid'}; using Normal mode` };
}

export function readLearnerPreferences(raw: unknown): LearnerPreferences {
  const r = LearnerPreferences.safeParse(raw);
  return r.success ? r.data : {};
}

/** The first language of a preference list ("ja-JP,en-US") that `supported` has, e.g. 'ja'. */
export function preferredLanguage<L extends string>(pref: string | undefined, supported: readonly L[]): L | null {
  for (const tag of (pref ?? '').split(',')) {
    const short = tag.trim().slice(0, 2).toLowerCase();
    const hit = supported.find((l) => l === short);
    if (hit) return hit;
  }
  return null;
}

/**
 * Whether the learner has met the LMS's moveOn criterion (cmi5 §10.2.5), from what the AU
 * knows: the lesson completed and/or passed.
 */
export function movedOn(moveOn: MoveOn, completed: boolean, passed: boolean): boolean {
  switch (moveOn) {
    case 'Passed':
      return passed;
    case 'Completed':
      return completed;
    case 'CompletedAndPassed':
      return completed && passed;
    case 'CompletedOrPassed':
      return completed || passed;
    case 'NotApplicable':
      return true;
  }
}
