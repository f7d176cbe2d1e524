// The app launched as a SCORM 1.2 SCO (?lms=scorm12 from the manifest's item
// parameters): LMSInitialize through the LMS's API (found on a parent window or the opener);
// the learner's seed is cmi.core.student_id; the language cmi.student_preference.language; the
// pass mark cmi.student_data.mastery_score; saved progress cmi.suspend_data. On pagehide:
// exit = suspend, session time, LMSCommit, LMSFinish.

import { isLanguage } from '../../i18n/index';
import type { LessonPlayer } from '../../lesson/lesson-player';
import { findScorm12Api, Scorm12Adapter } from '../../lms/scorm12-adapter';
import type { LmsHooks, LmsLink } from '../lms-link';

export function scormLink(win: Window, _hooks: LmsHooks): LmsLink {
  const api = findScorm12Api(win as never);
  if (!api) throw new Error('no SCORM 1.2 API (window.API) on this window, its parents or its opener');
  const scorm = new Scorm12Adapter(api);
  const saved = scorm.initialize();
  if (scorm.lastError?.startsWith('LMSInitialize')) throw new Error(scorm.lastError);
  const problems = scorm.lastError ? [scorm.lastError] : [];
  const id = scorm.studentId();
  const lang = scorm.language()?.slice(0, 2).toLowerCase();
  const mastery = scorm.masteryScore();
  return {
    kind: 'scorm12',
    seed: id ?? 'guest',
    scope: `scorm:${id ?? 'guest'}`,
    language: isLanguage(lang) ? lang : null,
    ...(mastery !== null ? { passAt: mastery } : {}),
    saved,
    readOnly: scorm.lessonMode() !== 'normal',
    problems,
    async connect(player: LessonPlayer | null) {
      if (player) scorm.connect(player);
    },
    restarted() {
      // the player's reset event set incomplete and the fresh suspend_data
    },
    leave: () => scorm.finish(),
    async exit() {
      scorm.finish();
      return null;
    },
  };
}
