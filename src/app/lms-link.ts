// What the app needs from a learning platform once it is launched, whichever it is:
// the learner's seed and language, the pass mark, the progress the LMS kept, and hooks for the
// lesson's life (connect, "Start again", leaving the page, exit). Types only: the plain lab
// imports nothing of the LMS layer (src/app/lms, src/lms), which main.ts loads with import().

import type { Language } from '../i18n/index';
import type { LessonPlayer } from '../lesson/lesson-player';
import type { KeyValueStore } from '../storage/kv';

/** What the app lends an LMS link: the storage, and the notices it may show the learner. */
export interface LmsHooks {
  kv: KeyValueStore;
  /** a message for the learner in one notice slot: an i18n key (with values), or null to clear it */
  notify(slot: 'lms' | 'lms-moveon' | 'lms-rejected', key: string | null, values?: Record<string, string | number>): void;
}

export interface LmsLink {
  readonly kind: 'cmi5' | 'scorm12';
  /** the seed of the learner's unknowns: cmi5 registration + actor, or SCORM cmi.core.student_id */
  readonly seed: string;
  /** the storage scope of this learner's saved progress and lab on this device */
  readonly scope: string;
  /** the learner's language from the LMS, when it gives one */
  readonly language: Language | null;
  /** the pass mark from the LMS (0..1), when it gives one */
  readonly passAt?: number;
  /** the player snapshot the LMS kept (SCORM suspend_data, the cmi5 State API), or null */
  readonly saved: unknown;
  /** browse or review (cmi5 launchMode, SCORM lesson_mode): no results are recorded */
  readonly readOnly: boolean;
  /** messages for the console (never credentials) */
  readonly problems: readonly string[];
  /** starts reporting this lesson */
  connect(player: LessonPlayer | null): Promise<void>;
  /** the learner started again: forget the kept progress */
  restarted(player: LessonPlayer): void;
  /** the page goes away (pagehide): the last report, sent so that it outlives the page */
  leave(): void;
  /** the learner leaves the lesson (an Exit button): report, then where to go (cmi5 returnURL), or null */
  exit(): Promise<string | null>;
}
