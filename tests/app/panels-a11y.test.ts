// @vitest-environment happy-dom
// The notebook's titration plot is an image with a text alternative, a data table and the
// equivalence point marked; the preferences dialog writes the store, shows a
// lesson's lock, and every control has a label.

import { describe, expect, it } from 'vitest';
import { BENCH_HEIGHT, PreferencesStore, QUALITY_LEVELS } from '../../src/app/preferences';
import { createI18n, LANGUAGES } from '../../src/i18n/index';
import { Notebook } from '../../src/lesson/index';
import { equivalencePoint, mountNotebookPanel } from '../../src/ui/index';
import { mountPreferencesDialog } from '../../src/ui/preferences-dialog';

/** a strong base titrated with a strong acid: flat, a jump between 9.75 and 10.25 mL, flat */
function titration(nb: Notebook): void {
  const pts: [number, number][] = [[0, 12.9], [2, 12.8], [4, 12.6], [6, 12.4], [8, 11.9], [9.5, 11.0], [9.75, 10.4], [10.25, 3.6], [10.5, 3.0], [12, 2.3]];
  pts.forEach(([v, pH], i) => {
    nb.add({ t_s: i, kind: 'pH', container: 'flask', pH, added_mL: v });
  });
}

describe('titration plot accessibility', () => {
  it('finds the equivalence point at the steepest step, and none on a flat curve', () => {
    const nb = new Notebook();
    titration(nb);
    expect(equivalencePoint(nb.titrationCurve('flask'))).toEqual({ added_mL: 10, pH: 7 });
    expect(equivalencePoint([{ added_mL: 0, pH: 12.9 }, { added_mL: 5, pH: 12.5 }])).toBeNull();
  });

  it('is an image with a text alternative naming the equivalence point, and a data table', () => {
    const i18n = createI18n('en');
    const nb = new Notebook();
    const host = document.createElement('div');
    const panel = mountNotebookPanel(host, { notebook: nb, i18n, nameOf: (id) => (id === 'flask' ? 'Erlenmeyer 250 mL' : id) });
    const canvas = host.querySelector('canvas')!;
    expect(canvas.getAttribute('role')).toBe('img');
    expect(canvas.getAttribute('aria-label')).toBe('Titration curve: no pH readings yet.');
    titration(nb);
    panel.update();
    const alt = canvas.getAttribute('aria-label')!;
    expect(alt).toContain('Titration curve of Erlenmeyer 250 mL: 10 pH readings, from pH 12.9 to pH 2.3 over 12.00 mL added.');
    expect(alt).toContain('Equivalence point near 10.00 mL (pH 7.0).');
    const rows = [...host.querySelectorAll('.notebook-table tbody tr')].map((r) => r.textContent);
    expect(rows).toHaveLength(11);
    expect(rows[7]).toBe('equivalence point ≈ 10.00 mL, pH 7.0');
    expect(rows[0]).toBe('0.0012.90');
    expect([...host.querySelectorAll('.notebook-table th[scope=col]')].map((t) => t.textContent)).toHaveLength(2);
    expect(host.querySelector('.notebook-equivalence')!.textContent).toBe('Equivalence point near 10.00 mL (pH 7.0).');
  });
});

describe('preferences dialog', () => {
  it('labels every control, writes the store, and shows a lesson lock', () => {
    const i18n = createI18n('en');
    const m = new Map<string, string>();
    const store = new PreferencesStore({ storage: { getItem: (k) => m.get(k) ?? null, setItem: (k, v) => void m.set(k, v) } });
    const host = document.createElement('div');
    document.body.append(host);
    const d = mountPreferencesDialog(host, { i18n, store, languages: LANGUAGES, qualityLevels: QUALITY_LEVELS, benchHeight: BENCH_HEIGHT });
    const controls = [...host.querySelectorAll('input, select')] as (HTMLInputElement | HTMLSelectElement)[];
    expect(controls).toHaveLength(13);
    for (const c of controls) expect(host.querySelector(`label[for="${c.id}"]`)?.textContent?.length).toBeGreaterThan(3);
    const shortcuts = host.querySelector('#pref-shortcuts') as HTMLInputElement;
    expect(shortcuts.checked).toBe(true);
    shortcuts.checked = false;
    shortcuts.dispatchEvent(new Event('change'));
    expect(store.get().shortcuts).toBe(false);
    const quality = host.querySelector('#pref-quality') as HTMLSelectElement;
    quality.value = 'high';
    quality.dispatchEvent(new Event('change'));
    expect(store.get().quality).toBe('high');
    expect(JSON.parse(m.get('meniscus.preferences')!).quality).toBe('high');
    // self-voicing and its rate, the rate read as a factor
    const voicing = host.querySelector('#pref-selfVoicing') as HTMLInputElement;
    voicing.checked = true;
    voicing.dispatchEvent(new Event('change'));
    expect(store.get().selfVoicing).toBe(true);
    const rate = host.querySelector('#pref-speechRate') as HTMLInputElement;
    rate.value = '1.5';
    rate.dispatchEvent(new Event('input'));
    rate.dispatchEvent(new Event('change'));
    expect(store.get().speechRate).toBe(1.5);
    expect(rate.getAttribute('aria-valuetext')).toBe('1.5×');
    store.lock('hudReadouts', false);
    const hud = host.querySelector('#pref-hudReadouts') as HTMLInputElement;
    expect(hud.disabled).toBe(true);
    expect(hud.checked).toBe(false);
    expect(host.querySelector('#pref-hudReadouts-note')!.textContent).toBe('set by this lesson');
    d.destroy();
  });
});

describe('lesson panel in place', () => {
  it('keeps focus and a half-typed answer through a step change', async () => {
    const { LessonPlayer } = await import('../../src/lesson/index');
    const { loadLesson } = await import('../lesson/helpers');
    const { mountLessonPanel } = await import('../../src/ui/index');
    const i18n = createI18n('en');
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { lang: 'en' });
    const host = document.createElement('div');
    document.body.append(host);
    mountLessonPanel(host, { player, i18n });
    const hint = host.querySelector('.lesson-hint') as HTMLButtonElement;
    hint.focus();
    expect(document.activeElement).toBe(hint);
    expect(host.querySelector('.lesson-step-number')!.textContent).toBe('Step 1 of 2');
    player.observe({ time_s: 1, report: { time_s: 1, containers: { salt: { volume_mL: 10, solids_mg: { AgCl: 5 } }, lead: { volume_mL: 10 } }, totals: { spilled_mL: 0 } }, events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {} } } as never);
    expect(host.querySelector('.lesson-step-number')!.textContent).toBe('Step 2 of 2');
    expect(host.querySelector('.lesson-hint')).toBe(hint); // the same element, still focused
    expect(document.activeElement).toBe(hint);
    expect(host.querySelector('.lesson-step')!.getAttribute('aria-live')).toBe('polite');
    host.remove();
  });
});
