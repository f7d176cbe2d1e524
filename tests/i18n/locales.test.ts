// Both languages are complete: the same keys, no empty strings, the same
// {{placeholders}}; every key the code uses through t('…') exists; the strings the app shows
// today all have a key (so the app can switch to t()); and the language switches at runtime.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { createI18n, localeKeys, pickLanguage, RESOURCES } from '../../src/i18n/index';

const ROOT = join(import.meta.dirname, '../..');
const get = (obj: unknown, key: string): unknown => key.split('.').reduce<unknown>((o, k) => (o as Record<string, unknown> | undefined)?.[k], obj);
const placeholders = (s: string) => [...s.matchAll(/\{\{\s*(\w+)\s*\}\}/g)].map((m) => m[1]).sort();

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? sources(p) : /\.(ts|mts|js|mjs)$/.test(f) ? [p] : [];
  });
}

describe('locales', () => {
  const en = localeKeys(RESOURCES.en).sort();
  const ja = localeKeys(RESOURCES.ja).sort();

  it('have the same keys in ja and en', () => {
    expect(ja.filter((k) => !en.includes(k)), 'in ja only').toEqual([]);
    expect(en.filter((k) => !ja.includes(k)), 'in en only').toEqual([]);
  });

  it('have no empty strings and the same placeholders in both languages', () => {
    for (const k of en) {
      const e = get(RESOURCES.en, k);
      const j = get(RESOURCES.ja, k);
      expect(typeof e === 'string' && e.length > 0, `en ${k}`).toBe(true);
      expect(typeof j === 'string' && j.length > 0, `ja ${k}`).toBe(true);
      expect(placeholders(j as string), `placeholders of ${k}`).toEqual(placeholders(e as string));
    }
  });

  it("define every key the code uses with t('…')", () => {
    const used = new Set<string>();
    for (const f of sources(join(ROOT, 'src'))) {
      for (const m of readFileSync(f, 'utf8').matchAll(/\bt\(\s*['"`]([a-zA-Z0-9_.]+)['"`]/g)) used.add(m[1]);
    }
    expect(used.size).toBeGreaterThan(10);
    const missing = [...used].filter((k) => !en.includes(k) || !ja.includes(k));
    expect(missing, 'used but undefined').toEqual([]);
  });

  it('hold every string the app shows today (hud, VR button)', () => {
    const values = new Set(en.map((k) => get(RESOURCES.en, k) as string));
    const shown: string[] = [];
    for (const f of ['src/app/hud.ts', 'src/input/vr-button.ts']) {
      const text = readFileSync(join(ROOT, f), 'utf8');
      for (const m of text.matchAll(/textContent = '([^']+)'/g)) shown.push(m[1]);
      for (const m of text.matchAll(/\bmk\('([^']+)'/g)) shown.push(m[1]);
      for (const m of text.matchAll(/\['([^']+)', '([^']+)'\]/g)) shown.push(m[1], m[2]);
      for (const m of text.matchAll(/el\('h2', '[^']*', '([^']+)'\)/g)) shown.push(m[1]);
    }
    expect(shown.filter((s) => !values.has(s)), 'app strings with no key').toEqual([]);
  });

  it('switch language at runtime and interpolate', async () => {
    const i = createI18n('en');
    const seen: string[] = [];
    i.onChange((l) => seen.push(l));
    expect(i.t('hud.button.reset')).toBe('Reset bench');
    expect(i.t('lesson.step', { n: 2, total: 5 })).toBe('Step 2 of 5');
    await i.setLanguage('ja');
    expect(i.language).toBe('ja');
    expect(i.t('hud.button.reset')).toBe('実験台をリセット');
    expect(i.t('lesson.step', { n: 2, total: 5 })).toBe('ステップ 2 / 5');
    expect(seen).toEqual(['ja']);
    // the strings kept made are the language's and the values' own (the same key, other values; a listener reads the new language)
    expect(i.t('lesson.step', { n: 3, total: 5 })).toBe('ステップ 3 / 5');
    expect(i.t('lesson.step', { n: '3', total: 5 })).toBe('ステップ 3 / 5');
    const heard: string[] = [];
    i.onChange(() => heard.push(i.t('lesson.step', { n: 2, total: 5 })));
    await i.setLanguage('en');
    expect(heard).toEqual(['Step 2 of 5']);
    expect(i.t('a11y.volume', { volume: '12.5' })).toBe('12.5 mL');
    expect(i.t('a11y.volume', { volume: '12.6' })).toBe('12.6 mL');
    // a separate instance is not affected
    expect(createI18n('en').t('vr.enter')).toBe('Enter VR');
  });

  it('picks a language from query, saved choice or browser', () => {
    expect(pickLanguage(null, undefined, 'ja-JP')).toBe('ja');
    expect(pickLanguage('fr', 'en')).toBe('en');
    expect(pickLanguage('<script>')).toBe('en');
  });
});
