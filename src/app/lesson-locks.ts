// What a lesson fixes in the learner's preferences, applied through the store's
// lock() when the lesson loads: the HUD readouts follow the lesson file's `show_volume` (the
// field that makes the HUD volume readout a teacher-controlled option). Given in
// the file, it is locked to that value; left out, a lesson that asks for a reading locks the
// readouts off (they would give the answer away) and any other leaves them to the learner.

import type { Lesson } from '../lesson/index';
import type { PreferencesStore } from './preferences';

/** The HUD readouts a lesson locks: true or false, or null for the learner's own choice. */
export function hudReadoutsLock(lesson: Pick<Lesson, 'showVolume'> & { data: { show_volume?: boolean | undefined } }): boolean | null {
  if (lesson.data.show_volume !== undefined) return lesson.data.show_volume;
  return lesson.showVolume ? null : false;
}

/** Locks (or unlocks) the fields a lesson decides; null (free exploration) unlocks them. */
export function applyLessonLocks(store: Pick<PreferencesStore, 'lock' | 'unlock'>, lesson: Parameters<typeof hudReadoutsLock>[0] | null): void {
  const hud = lesson ? hudReadoutsLock(lesson) : null;
  if (hud === null) store.unlock('hudReadouts');
  else store.lock('hudReadouts', hud);
}
