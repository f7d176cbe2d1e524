// The learner's lesson progress in the app: the player (steps, hints,
// answers) and the notebook come back from this device's IndexedDB, or from what the LMS kept
// (SCORM suspend_data, the cmi5 State API) when it has a snapshot of this learner, and are
// saved again after every change (src/lesson/autosave.ts). Everything is kept under the
// learner's scope (their seed, or the LMS registration / student id), so two learners on one
// browser, or a teacher's ?seed=, never get each other's bench.

import type { Language } from '../i18n/index';
import { autosave, restoreProgress } from '../lesson/autosave';
import { LessonStateError } from '../lesson/errors';
import { type Lesson, LessonPlayer, Notebook } from '../lesson/index';
import type { KeyValueStore } from '../storage/kv';

/** A key-value store whose keys are all under `prefix` (one learner's scope). */
export class ScopedKV implements KeyValueStore {
  constructor(
    private readonly inner: KeyValueStore,
    readonly prefix: string,
  ) {}
  get(key: string) {
    return this.inner.get(`${this.prefix}|${key}`);
  }
  put(key: string, value: unknown) {
    return this.inner.put(`${this.prefix}|${key}`, value);
  }
  delete(key: string) {
    return this.inner.delete(`${this.prefix}|${key}`);
  }
}

export interface ProgressOptions {
  seed: string;
  lang: Language;
  passAt?: number;
  /** the snapshot the LMS kept, or null */
  lmsSaved?: unknown;
  /** false: start fresh (a scripted replay); saving goes on */
  restore: boolean;
}

export interface LessonProgress {
  player: LessonPlayer;
  notebook: Notebook;
  restored: boolean;
  problem: 'lesson.corruptSave' | null;
}

export async function loadProgress(kv: KeyValueStore, lesson: Lesson, o: ProgressOptions): Promise<LessonProgress> {
  const opts = { seed: o.seed, lang: o.lang, ...(o.passAt !== undefined ? { passAt: o.passAt } : {}) };
  if (!o.restore) {
    const notebook = new Notebook();
    return { player: new LessonPlayer(lesson, { ...opts, notebook }), notebook, restored: false, problem: null };
  }
  const local = await restoreProgress(kv, lesson, opts);
  if (local.restored && local.player.seed !== o.seed) {
    // saved for another seed (cannot happen through the scope, but never mix two learners' unknowns)
    local.notebook.clear();
    return { player: new LessonPlayer(lesson, { ...opts, notebook: local.notebook }), notebook: local.notebook, restored: false, problem: null };
  }
  if (o.lmsSaved) {
    try {
      const player = LessonPlayer.restore(lesson, o.lmsSaved, { notebook: local.notebook, lang: o.lang, ...(o.passAt !== undefined ? { passAt: o.passAt } : {}) });
      if (player.seed === o.seed) return { player, notebook: local.notebook, restored: true, problem: null };
    } catch (e) {
      if (!(e instanceof LessonStateError)) throw e;
      console.warn(`lms: the progress the LMS kept could not be restored (${e.message})`);
    }
  }
  return local;
}

/** Saves the player after every change and the notebook soon after each entry; returns the stop function. */
export function keepProgress(kv: KeyValueStore, p: LessonProgress, onFull: () => void): () => void {
  return autosave(kv, p.player, p.notebook, onFull);
}
