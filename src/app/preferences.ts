// The learner's preferences: one typed store, validated with zod, saved in
// localStorage and followed by subscription. Language, sound and its volume, reduced motion,
// high-contrast outlines, the single-key shortcuts, the HUD readouts, seated VR and the bench
// height, self-voicing in VR and its speech rate, the sounds' captions in VR, the quality level. The defaults follow prefers-reduced-motion and prefers-contrast.
// A lesson may lock a field (lock(): not saved, the learner's own choice comes back after it).
// The app hands this store to the view (quality) and the input (seated mode, bench height) as
// their own narrow interfaces, so those layers never import it; the preferences dialog
// (src/ui/preferences-dialog.ts) shows every field.

import { z } from 'zod';
import { BENCH_HEIGHT } from '../input/bench-height';

export const QUALITY_LEVELS = ['auto', 'low', 'medium', 'high'] as const;
export type Quality = (typeof QUALITY_LEVELS)[number];

/** the bench top's height above the floor, m: the range the VR rig can fit (src/input/bench-height.ts) */
export { BENCH_HEIGHT };

export const PreferencesSchema = z.object({
  /** the UI language; null: from the URL, the LMS or the browser */
  lang: z.enum(['ja', 'en']).nullable(),
  sound: z.boolean(),
  /** 0–1 */
  volume: z.number().min(0).max(1),
  reducedMotion: z.boolean(),
  highContrast: z.boolean(),
  /** the single-key shortcuts (WCAG 2.1.4: they can be turned off) */
  shortcuts: z.boolean(),
  hudReadouts: z.boolean(),
  seatedVR: z.boolean(),
  /** the lab speaks in a VR session (src/app/sound/voice.ts) */
  selfVoicing: z.boolean(),
  /** the speech's rate, 0.5–2 (1: the engine's normal speed) */
  speechRate: z.number().min(0.5).max(2),
  /** the lab's sounds in words in VR (src/app/sound/captions.ts) */
  captions: z.boolean(),
  benchHeight_m: z.number().min(BENCH_HEIGHT.min).max(BENCH_HEIGHT.max),
  quality: z.enum(QUALITY_LEVELS),
});

export type Preferences = z.infer<typeof PreferencesSchema>;
export type PreferenceKey = keyof Preferences;

export const STORAGE_KEY = 'meniscus.preferences';

export interface PreferencesEnvironment {
  /** where they are saved (null: not saved, e.g. storage blocked) */
  storage?: Pick<Storage, 'getItem' | 'setItem'> | null;
  /** a media query's answer (prefers-reduced-motion, prefers-contrast) */
  matches?: (query: string) => boolean;
}

/** The defaults, from the browser's own settings. */
export function defaultPreferences(matches: (q: string) => boolean = () => false): Preferences {
  return {
    lang: null,
    sound: true,
    volume: 0.6,
    reducedMotion: matches('(prefers-reduced-motion: reduce)'),
    highContrast: matches('(prefers-contrast: more)'),
    shortcuts: true,
    hudReadouts: true,
    seatedVR: false,
    // offered at once to a learner who asked the browser for reduced motion
    selfVoicing: matches('(prefers-reduced-motion: reduce)'),
    speechRate: 1,
    captions: true,
    benchHeight_m: BENCH_HEIGHT.default,
    quality: 'auto',
  };
}

/** A saved value, field by field: a field that does not fit keeps its default, the others stay. */
export function parsePreferences(raw: unknown, defaults: Preferences): Preferences {
  const out: Preferences = { ...defaults };
  if (typeof raw !== 'object' || raw === null) return out;
  const shape = PreferencesSchema.shape;
  for (const key of Object.keys(shape) as PreferenceKey[]) {
    if (!Object.hasOwn(raw, key)) continue;
    const r = shape[key].safeParse((raw as Record<string, unknown>)[key]);
    if (r.success) (out as Record<PreferenceKey, unknown>)[key] = r.data;
  }
  return out;
}

export type PreferencesListener = (now: Readonly<Preferences>, before: Readonly<Preferences>) => void;

export class PreferencesStore {
  private own: Preferences;
  private readonly locks: Partial<Preferences> = {};
  private readonly listeners = new Set<PreferencesListener>();
  private readonly storage: Pick<Storage, 'getItem' | 'setItem'> | null;

  constructor(env: PreferencesEnvironment = {}) {
    this.storage = env.storage ?? null;
    const defaults = defaultPreferences(env.matches);
    let saved: unknown = null;
    try {
      const text = this.storage?.getItem(STORAGE_KEY);
      saved = text ? JSON.parse(text) : null;
    } catch {
      saved = null; // unreadable or blocked: the defaults
    }
    this.own = parsePreferences(saved, defaults);
  }

  /** The preferences in effect (a lesson's locks over the learner's choices). */
  get(): Readonly<Preferences> {
    return { ...this.own, ...this.locks };
  }

  /** The learner's own choice for one field (without a lock). */
  choice<K extends PreferenceKey>(key: K): Preferences[K] {
    return this.own[key];
  }

  isLocked(key: PreferenceKey): boolean {
    return Object.hasOwn(this.locks, key);
  }

  /** Changes fields (each validated; throws naming the field when one does not fit) and saves. */
  set(patch: Partial<Preferences>): Readonly<Preferences> {
    const before = this.get();
    const next = PreferencesSchema.parse({ ...this.own, ...patch });
    this.own = next;
    this.save();
    this.emit(before);
    return this.get();
  }

  /** A lesson fixes a field to a value (not saved); unlock() gives the learner's choice back. */
  lock<K extends PreferenceKey>(key: K, value: Preferences[K]): void {
    const before = this.get();
    PreferencesSchema.shape[key].parse(value);
    (this.locks as Record<PreferenceKey, unknown>)[key] = value;
    this.emit(before);
  }

  unlock(key: PreferenceKey): void {
    const before = this.get();
    delete this.locks[key];
    this.emit(before);
  }

  /** Calls `fn` after every change with the new and the previous values; returns the unsubscribe. */
  subscribe(fn: PreferencesListener): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private emit(before: Readonly<Preferences>): void {
    const now = this.get();
    if ((Object.keys(now) as PreferenceKey[]).every((k) => now[k] === before[k])) return;
    for (const f of [...this.listeners]) f(now, before);
  }

  private save(): void {
    try {
      this.storage?.setItem(STORAGE_KEY, JSON.stringify(this.own));
    } catch {
      // storage full or blocked: the choice lasts for this page
    }
  }
}

let shared: PreferencesStore | null = null;

/** The page's one store (localStorage, the browser's media queries); made on first use. */
export function preferences(): PreferencesStore {
  if (shared) return shared;
  let storage: Storage | null = null;
  try {
    storage = typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    storage = null;
  }
  const matches = (q: string) => typeof matchMedia === 'function' && matchMedia(q).matches;
  shared = new PreferencesStore({ storage, matches });
  return shared;
}
