// @vitest-environment happy-dom
// Descriptions from the lab's report: a glass's label and state, the responses the
// ReportWatcher makes from changes (one per pour, when it ends; a colour once it has held; a
// precipitate; pH steps), and the live region's rate limit (a newer message with the same key
// replaces an unsaid one; at most one update per gap).

import { describe, expect, it, vi } from 'vitest';
import { createI18n } from '../../src/i18n/index';
import type { LabReport } from '../../src/lab/report';
import type { SolidReport } from '../../src/lab/solids-lab';
import { containerState, ReportWatcher, solidState } from '../../src/ui/describe';
import { mountLiveRegion } from '../../src/ui/live-region';

type C = { volume_mL: number; color: string; pH: number | null; solids_mg?: Record<string, number>; tilt_deg?: number; reading_mL?: number | null };
function rep(time_s: number, containers: Record<string, C>, spilled_mL = 0): LabReport {
  const cs = Object.fromEntries(Object.entries(containers).map(([id, c]) => [id, { tilt_deg: 0, reading_mL: null, solids_mg: {}, ...c }]));
  return { time_s, containers: cs, totals: { spilled_mL } } as unknown as LabReport;
}

const i18n = createI18n('en');
const names: Record<string, string> = { a: 'Beaker 250 mL', b: 'Beaker 100 mL' };

describe('descriptions', () => {
  it('says where a solid is, what of an ice cube has melted and that a metal is coated with copper', () => {
    const body = (b: Partial<SolidReport>) => ({ in: null, submerged_fraction: 0, melted_mL: 0, deposit_mg: 0, ...b }) as SolidReport;
    const nameOf = (id: string) => names[id] ?? id;
    expect(solidState(body({}), i18n.t, nameOf)).toBe('');
    expect(solidState(body({ in: 'a', submerged_fraction: 0.92, melted_mL: 1.23 }), i18n.t, nameOf)).toBe('floating in Beaker 250 mL, 1.2 mL melted');
    expect(solidState(body({ in: 'b', submerged_fraction: 1, deposit_mg: 2.8 }), i18n.t, nameOf)).toBe('in Beaker 100 mL, coated with copper');
    // a trace of copper is not yet a coat
    expect(solidState(body({ in: 'b', submerged_fraction: 1, deposit_mg: 0.1 }), i18n.t, nameOf)).toBe('in Beaker 100 mL');
  });

  it('labels a glass with its volume, colour, pH and precipitate', () => {
    const r = rep(0, { a: { volume_mL: 150, color: '#0046d4', pH: 4.43 } }).containers.a;
    expect(containerState('Beaker 250 mL', r, i18n.t)).toBe('Beaker 250 mL, 150 mL, blue, pH 4.4');
    const p = rep(0, { a: { volume_mL: 8, color: '#f4f2e0', pH: 6.1, solids_mg: { PbI2: 3 } } }).containers.a;
    expect(containerState('Test tube 1', p, i18n.t)).toBe('Test tube 1, 8.0 mL, pale yellow, pH 6.1, with a yellow precipitate');
    const e = rep(0, { a: { volume_mL: 0, color: '#ffffff', pH: null } }).containers.a;
    expect(containerState('Waste', e, i18n.t)).toBe('Waste, empty');
  });

  it('says a pour as it starts and when it ends, then the colour it turned, a precipitate and pH steps', () => {
    const w = new ReportWatcher(i18n.t, (id) => names[id]);
    const say = (r: LabReport) => w.update(r).map((m) => m.text);
    expect(say(rep(0, { b: { volume_mL: 30, color: '#ffffff', pH: 4 } }))).toEqual([]);
    // 40 mL arrive over 4 s: said once it has passed a millilitre, then nothing more while it flows
    const during: string[] = [];
    for (let i = 1; i <= 16; i++) during.push(...say(rep(i * 0.25, { b: { volume_mL: 30 + i * 2.5, color: i > 4 ? '#3c6fd8' : '#ffffff', pH: 4 } })));
    expect(during).toEqual(['pouring into Beaker 100 mL', 'Beaker 100 mL: the solution turned blue']);
    const after: string[] = [];
    for (let i = 17; i <= 22; i++) after.push(...say(rep(i * 0.25, { b: { volume_mL: 70, color: '#3c6fd8', pH: 4 } })));
    expect(after).toEqual(['poured 40 mL into Beaker 100 mL']);
    // drops (0.05 mL each) are no pour: nothing said of them here
    expect(say(rep(6, { b: { volume_mL: 70.05, color: '#3c6fd8', pH: 4.3 } }))).toEqual([]);
    expect(say(rep(6.25, { b: { volume_mL: 70.1, color: '#3c6fd8', pH: 8.3, solids_mg: { PbI2: 2 } } }))).toEqual(['Beaker 100 mL: a yellow precipitate forms', 'Beaker 100 mL: pH 8.3']);
    // a reset (the clock goes back) starts again silently
    expect(say(rep(0, { b: { volume_mL: 30, color: '#ffffff', pH: 4 } }))).toEqual([]);
  });

  it('says spills of a millilitre or more', () => {
    const w = new ReportWatcher(i18n.t, (id) => names[id]);
    w.update(rep(0, {}, 0));
    expect(w.update(rep(1, {}, 0.4))).toEqual([]);
    expect(w.update(rep(2, {}, 2.5)).map((m) => m.text)).toEqual(['2.5 mL spilled']);
  });
});

describe('the live region', () => {
  it('is polite, rate-limited, and a newer message replaces an unsaid one with the same key', () => {
    vi.useFakeTimers();
    let now = 0;
    const host = document.createElement('div');
    const live = mountLiveRegion(host, { minGapMs: 1000, now: () => now });
    expect(live.root.getAttribute('aria-live')).toBe('polite');
    live.say('over Beaker 100 mL', 'move');
    vi.advanceTimersByTime(0);
    expect(live.root.textContent).toBe('over Beaker 100 mL');
    for (let d = 10; d <= 60; d += 10) live.say(`tilted ${d}°`, 'tilt');
    live.say('poured 12 mL into Beaker 100 mL');
    now = 300;
    vi.advanceTimersByTime(300);
    expect(live.root.textContent).toBe('over Beaker 100 mL'); // within the gap: nothing new yet
    now = 1000;
    vi.advanceTimersByTime(700);
    expect(live.root.textContent).toBe('tilted 60°. poured 12 mL into Beaker 100 mL');
    live.destroy();
    vi.useRealTimers();
  });

  it("joins messages with the language's full stop, and none after a sentence that has one", () => {
    vi.useFakeTimers();
    const said: string[] = [];
    const host = document.createElement('div');
    const ja = mountLiveRegion(host, { minGapMs: 0, onSaid: (t) => said.push(t), fullStop: () => '。' });
    ja.say('ビーカー 100 mLに 28 mL 注ぎました');
    ja.say('ビーカー 100 mL:溶液が青緑色になりました');
    vi.advanceTimersByTime(0);
    expect(ja.root.textContent).toBe('ビーカー 100 mLに 28 mL 注ぎました。ビーカー 100 mL:溶液が青緑色になりました');
    const en = mountLiveRegion(host, { minGapMs: 0 });
    en.say('The tap is running.');
    en.say('2.2 mL spilled');
    en.say('pH 8.3');
    vi.advanceTimersByTime(0);
    expect(en.root.textContent).toBe('The tap is running. 2.2 mL spilled. pH 8.3');
    // what the region said, the voice says
    expect(said).toEqual([ja.root.textContent]);
    vi.useRealTimers();
  });
});
