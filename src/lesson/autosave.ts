// Lesson progress autosave, so that nothing is lost: the player's
// snapshot and the notebook go to a key-value store (IndexedDB in the browser) after every
// change, and come back after a reload or a crash. Saved data that cannot be restored is set
// aside under another key, with a message for the learner (i18n key `lesson.corruptSave`), and
// the lesson starts fresh; it never throws. A full quota is reported and the lab keeps running.

import { LessonStateError } from './errors';
import { LessonPlayer, type PlayerOptions } from './lesson-player';
import type { Lesson } from './load';
import { Notebook, type NotebookEntry } from './notebook';
import type { KeyValueStore } from '../storage/kv';

export { IndexedDbKV, type KeyValueStore, MemoryKV } from '../storage/kv';

export interface Restored {
  player: LessonPlayer;
  notebook: Notebook;
  /** true when saved progress was restored */
  restored: boolean;
  /** an i18n key for the learner when saved data was set aside, else null */
  problem: 'lesson.corruptSave' | null;
}

const progressKey = (id: string) => `lesson:${id}:progress`;
const notebookKey = (id: string) => `lesson:${id}:notebook`;

/** The saved player and notebook of a lesson, or fresh ones; never throws on bad data. */
export async function restoreProgress(kv: KeyValueStore, lesson: Lesson, opts: PlayerOptions = {}): Promise<Restored> {
  const notebook = new Notebook();
  let raw: unknown;
  let rawNb: unknown;
  try {
    [raw, rawNb] = await Promise.all([kv.get(progressKey(lesson.id)), kv.get(notebookKey(lesson.id))]);
  } catch {
    return { player: new LessonPlayer(lesson, { ...opts, notebook }), notebook, restored: false, problem: 'lesson.corruptSave' };
  }
  if (raw === undefined || raw === null) return { player: new LessonPlayer(lesson, { ...opts, notebook }), notebook, restored: false, problem: null };
  try {
    const entries = (rawNb as { entries?: unknown } | undefined)?.entries;
    if (Array.isArray(entries)) for (const e of entries) if (isEntry(e)) notebook.add(e);
    const player = LessonPlayer.restore(lesson, raw, { notebook, ...(opts.passAt !== undefined ? { passAt: opts.passAt } : {}), ...(opts.lang ? { lang: opts.lang } : {}) });
    return { player, notebook, restored: true, problem: null };
  } catch (e) {
    if (!(e instanceof LessonStateError)) throw e;
    const aside = `lesson:${lesson.id}:corrupt:${Date.now()}`;
    await kv.put(aside, { progress: raw, notebook: rawNb, error: e.message }).catch(() => {});
    await clearProgress(kv, lesson.id).catch(() => {});
    notebook.clear();
    return { player: new LessonPlayer(lesson, { ...opts, notebook }), notebook, restored: false, problem: 'lesson.corruptSave' };
  }
}

/** Saves after every player change and (debounced) notebook entry; returns the stop function. */
export function autosave(kv: KeyValueStore, player: LessonPlayer, notebook: Notebook, onProblem: (key: 'lms.storageFull', e: unknown) => void = () => {}, debounce_ms = 500): () => void {
  const id = player.lesson.id;
  let timer: ReturnType<typeof setTimeout> | null = null;
  const save = () => {
    timer = null;
    Promise.all([kv.put(progressKey(id), player.snapshot()), kv.put(notebookKey(id), notebook.toJSON())]).catch((e) => onProblem('lms.storageFull', e));
  };
  const later = () => {
    timer ??= setTimeout(save, debounce_ms);
  };
  const offP = player.subscribe((_s, e) => {
    if (e) save();
  });
  const offN = notebook.subscribe(later);
  return () => {
    offP();
    offN();
    if (timer) {
      clearTimeout(timer);
      save();
    }
  };
}

/** Forgets a lesson's saved progress and notebook (a save that cannot be read). */
export async function clearProgress(kv: KeyValueStore, lessonId: string): Promise<void> {
  await kv.delete(progressKey(lessonId));
  await kv.delete(notebookKey(lessonId));
}

function isEntry(e: unknown): e is NotebookEntry {
  return typeof e === 'object' && e !== null && typeof (e as NotebookEntry).t_s === 'number' && typeof (e as NotebookEntry).kind === 'string';
}
