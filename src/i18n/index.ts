// UI languages: Japanese and English through i18next, every UI string in
// locales/{en,ja}.json, switchable at runtime. Lesson text is in the lesson files themselves
// ({ ja, en }) and is picked by LessonPlayer.text(); this module carries the app's own strings.
// `createI18n` gives an isolated instance (tests, several panels); `t` / `setLanguage` on it.
// `t` keeps the strings it has made, by key and values, until the language changes.

import i18next, { type i18n as I18nInstance } from 'i18next';
import en from '../../locales/en.json';
import ja from '../../locales/ja.json';

export const LANGUAGES = ['ja', 'en'] as const;
export type Language = (typeof LANGUAGES)[number];
export const RESOURCES = { en, ja } as const;

export interface I18n {
  readonly language: Language;
  t(key: string, values?: Record<string, string | number>): string;
  setLanguage(lang: Language): Promise<void>;
  /** Calls `fn` after every language change; returns the unsubscribe function. */
  onChange(fn: (lang: Language) => void): () => void;
  readonly instance: I18nInstance;
}

export function isLanguage(x: unknown): x is Language {
  return x === 'ja' || x === 'en';
}

/** The learner's language from a query value, a saved choice or the browser, else English. */
export function pickLanguage(...candidates: readonly (string | null | undefined)[]): Language {
  for (const c of candidates) {
    const short = c?.slice(0, 2).toLowerCase();
    if (isLanguage(short)) return short;
  }
  return 'en';
}

/** the most strings kept made; past it they are made afresh */
const MEMO_SIZE = 4096;

/** A key and its values as one string (the separators never occur in keys or the app's values). */
function memoKey(key: string, values: Record<string, string | number>): string {
  let k = key;
  for (const name in values) k += `\u0001${name}\u0002${typeof values[name]}${values[name]}`;
  return k;
}

export function createI18n(lang: Language = 'en'): I18n {
  const instance = i18next.createInstance();
  // initImmediate: false → resources are in memory, so init completes synchronously
  void instance.init({
    lng: lang,
    fallbackLng: false,
    supportedLngs: [...LANGUAGES],
    resources: { en: { translation: en }, ja: { translation: ja } },
    interpolation: { escapeValue: false }, // the UI writes with textContent, never innerHTML
    returnNull: false,
    initAsync: false,
  });
  const listeners = new Set<(l: Language) => void>();
  // the strings already made, by key and values: the bench's words are remade every quarter
  // second for the screen reader and the voice, mostly the same, and i18next's translate and
  // interpolation were the costly part of that (a 4 ms frame at a headset's speed)
  const memo = new Map<string, string>();
  instance.on('languageChanged', (l) => {
    memo.clear();
    if (isLanguage(l)) for (const f of listeners) f(l);
  });
  return {
    get language() {
      return (isLanguage(instance.language) ? instance.language : 'en') as Language;
    },
    t: (key, values) => {
      const k = values ? memoKey(key, values) : key;
      let text = memo.get(k);
      if (text === undefined) {
        text = instance.t(key, values ?? {}) as string;
        if (memo.size >= MEMO_SIZE) memo.clear();
        memo.set(k, text);
      }
      return text;
    },
    async setLanguage(l) {
      await instance.changeLanguage(l);
    },
    onChange(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
    instance,
  };
}

/** Every leaf key of a locale object, dotted ("hud.button.reset"). */
export function localeKeys(obj: unknown, prefix = ''): string[] {
  if (typeof obj !== 'object' || obj === null) return [prefix];
  return Object.entries(obj).flatMap(([k, v]) => localeKeys(v, prefix ? `${prefix}.${k}` : k));
}
