// The preferences store: defaults from the media queries, validated saves that
// survive a reload, a bad saved field keeping only its default, locks, subscriptions.

import { describe, expect, it } from 'vitest';
import { PreferencesStore, STORAGE_KEY } from '../../src/app/preferences';

function memory(initial: Record<string, string> = {}) {
  const m = new Map(Object.entries(initial));
  return { getItem: (k: string) => m.get(k) ?? null, setItem: (k: string, v: string) => void m.set(k, v), m };
}

describe('PreferencesStore', () => {
  it('defaults follow prefers-reduced-motion and prefers-contrast', () => {
    const plain = new PreferencesStore({ storage: memory() }).get();
    expect(plain.reducedMotion).toBe(false);
    expect(plain.highContrast).toBe(false);
    const asked = new PreferencesStore({ storage: memory(), matches: (q) => q.includes('reduce') || q.includes('more') }).get();
    expect(asked.reducedMotion).toBe(true);
    expect(asked.highContrast).toBe(true);
    expect(asked.shortcuts).toBe(true);
    expect(asked.quality).toBe('auto');
  });

  it('saves a change and a new store (a reload) reads it back', () => {
    const storage = memory();
    const a = new PreferencesStore({ storage });
    a.set({ volume: 0.25, shortcuts: false, seatedVR: true, benchHeight_m: 0.75, quality: 'low', lang: 'ja' });
    const b = new PreferencesStore({ storage }).get();
    expect(b).toMatchObject({ volume: 0.25, shortcuts: false, seatedVR: true, benchHeight_m: 0.75, quality: 'low', lang: 'ja' });
  });

  it('refuses a value out of range, naming the field, and keeps the old one', () => {
    const s = new PreferencesStore({ storage: memory() });
    expect(() => s.set({ volume: 2 })).toThrow(/volume/);
    expect(() => s.set({ quality: 'ultra' as never })).toThrow(/quality/);
    expect(s.get().volume).toBe(0.6);
  });

  it('a saved file with one bad field keeps the others', () => {
    const storage = memory({ [STORAGE_KEY]: JSON.stringify({ volume: 'loud', sound: false, benchHeight_m: 0.8 }) });
    const p = new PreferencesStore({ storage }).get();
    expect(p.volume).toBe(0.6);
    expect(p.sound).toBe(false);
    expect(p.benchHeight_m).toBe(0.8);
    expect(new PreferencesStore({ storage: memory({ [STORAGE_KEY]: '{not json' }) }).get().sound).toBe(true);
  });

  it('tells subscribers what changed, and a lock overrides the choice without saving it', () => {
    const storage = memory();
    const s = new PreferencesStore({ storage });
    const seen: [boolean, boolean][] = [];
    const off = s.subscribe((now, before) => seen.push([before.hudReadouts, now.hudReadouts]));
    s.lock('hudReadouts', false);
    expect(s.get().hudReadouts).toBe(false);
    expect(s.isLocked('hudReadouts')).toBe(true);
    s.set({ hudReadouts: true }); // the learner's choice is kept, the lock still wins
    expect(s.get().hudReadouts).toBe(false);
    s.unlock('hudReadouts');
    expect(s.get().hudReadouts).toBe(true);
    expect(seen).toEqual([[true, false], [false, true]]);
    off();
    s.set({ sound: false });
    expect(seen).toHaveLength(2);
    expect(JSON.parse(storage.m.get(STORAGE_KEY)!).hudReadouts).toBe(true);
  });
});
