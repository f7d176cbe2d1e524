// A lesson's locks on the preferences: the HUD readouts follow the lesson file's
// show_volume — given, locked to it; left out, locked off when a question asks for a reading,
// else the learner's own choice — and free exploration gives the learner's choice back.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { applyLessonLocks, hudReadoutsLock } from '../../src/app/lesson-locks';
import { PreferencesStore } from '../../src/app/preferences';
import { parseLesson } from '../../src/lesson/index';

const load = (f: string) => parseLesson(readFileSync(`lessons/${f}`, 'utf8'), f);

describe('lesson locks', () => {
  it('the reading lessons lock the HUD readouts off; the others leave them to the learner', () => {
    expect(hudReadoutsLock(load('02-titration.json'))).toBe(false);
    expect(hudReadoutsLock(load('07-reading-the-meniscus.json'))).toBe(false);
    expect(hudReadoutsLock(load('01-colour-mixing.json'))).toBe(null);
  });

  it('show_volume given in the file is locked either way; left out it follows the questions', () => {
    const base = load('01-colour-mixing.json');
    expect(hudReadoutsLock({ ...base, data: { ...base.data, show_volume: true } })).toBe(true);
    expect(hudReadoutsLock({ ...base, data: { ...base.data, show_volume: false } })).toBe(false);
    expect(hudReadoutsLock({ showVolume: false, data: {} })).toBe(false);
    expect(hudReadoutsLock({ showVolume: true, data: {} })).toBe(null);
  });

  it('applied to the store: locked, shown as locked, never saved; unlocked the choice comes back', () => {
    const saved = new Map<string, string>();
    const storage = { getItem: (k: string) => saved.get(k) ?? null, setItem: (k: string, v: string) => void saved.set(k, v) };
    const store = new PreferencesStore({ storage });
    store.set({ hudReadouts: true });
    applyLessonLocks(store, load('02-titration.json'));
    expect(store.get().hudReadouts).toBe(false);
    expect(store.isLocked('hudReadouts')).toBe(true);
    expect(JSON.parse(saved.get('meniscus.preferences') ?? '{}').hudReadouts).toBe(true);
    applyLessonLocks(store, load('01-colour-mixing.json'));
    expect(store.isLocked('hudReadouts')).toBe(false);
    expect(store.get().hudReadouts).toBe(true);
    applyLessonLocks(store, load('07-reading-the-meniscus.json'));
    applyLessonLocks(store, null);
    expect(store.get().hudReadouts).toBe(true);
  });
});
