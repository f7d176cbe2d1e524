// @vitest-environment happy-dom
// The DOM panels follow their models and the language, and write text with textContent only.
import { describe, expect, it } from 'vitest';
import { createI18n } from '../../src/i18n/index';
import { type LabObservation, LessonPlayer, Notebook } from '../../src/lesson/index';
import { mountLanguageSwitcher, mountLessonPanel, mountNotebookPanel, plotGeometry } from '../../src/ui/index';
import { loadLesson } from './helpers';

const obs = (containers: Record<string, Record<string, unknown>>): LabObservation => ({
  time_s: 1,
  report: { time_s: 1, containers: Object.fromEntries(Object.entries(containers).map(([k, v]) => [k, { volume_mL: 10, ...v }])), totals: { spilled_mL: 0 } },
  events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {} },
});

describe('lesson panel', () => {
  it('shows the step, hints, questions and feedback, and follows the language', async () => {
    const i18n = createI18n('en');
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { lang: 'en' });
    const host = document.createElement('div');
    const panel = mountLessonPanel(host, { player, i18n });
    const q = (s: string) => host.querySelector(s) as HTMLElement;
    expect(q('.lesson-title').textContent).toBe('Precipitation: silver chloride and lead(II) iodide');
    expect(q('.lesson-step-number').textContent).toBe('Step 1 of 2');
    (q('.lesson-hint') as HTMLButtonElement).click();
    expect(q('.lesson-hints li').textContent).toContain('white precipitate');
    player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: {} }));
    expect(q('.lesson-step-number').textContent).toBe('Step 2 of 2');
    const radio = host.querySelector('[data-question="agcl-colour"] input[value="white"]') as HTMLInputElement;
    radio.checked = true;
    radio.dispatchEvent(new Event('change'));
    (host.querySelector('[data-question="agcl-colour"] .lesson-answer') as HTMLButtonElement).click();
    expect(q('[data-question="agcl-colour"] .lesson-feedback').textContent).toBe('Correct');
    await i18n.setLanguage('ja');
    player.setLanguage('ja');
    expect(q('.lesson-step-number').textContent).toBe('ステップ 2 / 2');
    expect(q('.lesson-title').textContent).toBe('沈殿の生成:塩化銀とヨウ化鉛(II)');
    expect(q('[data-question="agcl-colour"] .lesson-feedback').textContent).toBe('正解');
    panel.destroy();
    expect(host.children.length).toBe(0);
  });

  it('never parses lesson or answer text as HTML', () => {
    const lesson = loadLesson('02-titration.json');
    const evil = structuredClone(lesson);
    (evil.data.title as { en: string }).en = '<img src=x onerror=alert(1)>';
    const i18n = createI18n('en');
    const player = new LessonPlayer(evil, { lang: 'en' });
    const host = document.createElement('div');
    mountLessonPanel(host, { player, i18n });
    expect(host.querySelector('img')).toBeNull();
    expect(host.querySelector('.lesson-title')!.textContent).toBe('<img src=x onerror=alert(1)>');
    const input = host.querySelector('[data-question="conc"] input') as HTMLInputElement;
    input.value = '<b>0.1</b>';
    input.dispatchEvent(new Event('input'));
    (host.querySelector('[data-question="conc"] .lesson-answer') as HTMLButtonElement).click();
    expect(host.querySelector('b')).toBeNull();
    expect(host.querySelector('[data-question="conc"] .lesson-feedback')!.textContent).toContain('Not quite');
  });
});

describe('notebook panel and language switcher', () => {
  it('lists entries, plots the curve and switches language', async () => {
    const i18n = createI18n('en');
    const nb = new Notebook();
    const host = document.createElement('div');
    const panel = mountNotebookPanel(host, { notebook: nb, i18n });
    expect(host.querySelector('.notebook-empty')!.textContent).toBe('Nothing recorded yet.');
    nb.add({ t_s: 1, kind: 'drop', dropper: 'burette', volume_mL: 0.25 });
    nb.add({ t_s: 2, kind: 'pH', container: 'flask', pH: 12.5, added_mL: 0 });
    panel.update();
    expect(host.querySelector('.notebook-drop')!.textContent).toBe('1.0 s  Drop from burette (0.25 mL)');
    expect(host.querySelector('.notebook-pH')!.textContent).toBe('2.0 s  pH of flask: 12.50');
    const sw = mountLanguageSwitcher(host, { i18n });
    const select = sw.root.querySelector('select') as HTMLSelectElement;
    expect(Array.from(select.options).map((o) => o.textContent)).toEqual(['日本語', 'English']);
    select.value = 'ja';
    select.dispatchEvent(new Event('change'));
    await new Promise((r) => setTimeout(r, 10));
    expect(i18n.language).toBe('ja');
    expect(host.querySelector('.notebook-title')!.textContent).toBe('実験ノート');
    expect(sw.root.querySelector('.language-label')!.textContent).toBe('言語');
  });

  it('maps the curve into the plot area', () => {
    const g = plotGeometry([{ added_mL: 0, pH: 14 }, { added_mL: 10, pH: 0 }], 320, 200);
    expect(g.maxVolume_mL).toBe(10);
    expect(g.points[0]).toEqual([g.plot.left, g.plot.top]);
    expect(g.points[1]).toEqual([g.plot.left + g.plot.width, g.plot.top + g.plot.height]);
  });
});

describe('VR lesson board text', () => {
  it('wraps English by words and Japanese by characters', async () => {
    const { wrapLines: wrap } = await import('../../src/view/text-wrap');
    const ctx = { measureText: (s: string) => ({ width: s.length * 10 }) as TextMetrics };
    expect(wrap(ctx, 'Add ten drops of silver nitrate', 100)).toEqual(['Add ten', 'drops of', 'silver', 'nitrate']);
    expect(wrap(ctx, '硝酸銀水溶液を十滴加えましょう', 50)).toEqual(['硝酸銀水溶', '液を十滴加', 'えましょう']);
  });
});
