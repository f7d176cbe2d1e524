import { describe, expect, it } from 'vitest';
import { evaluateCheck, type LabObservation, LessonPlayer, LessonStateError, Notebook, type PlayerEvent, parseLessonValue, parseNumber } from '../../src/lesson/index';
import { loadLesson } from './helpers';

function obs(c: Record<string, Partial<{ volume_mL: number; pH: number; mixedness: number; species_mol_L: Record<string, number>; solids_mg: Record<string, number> }>>, extra: Partial<LabObservation['events']> = {}, spilled = 0): LabObservation {
  const containers = Object.fromEntries(Object.entries(c).map(([k, v]) => [k, { volume_mL: 0, ...v }]));
  return { time_s: 1, report: { time_s: 1, containers, totals: { spilled_mL: spilled } }, events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {}, ...extra } };
}

describe('checks', () => {
  it('volume, pH, species, solids, stirring, spills, drops, all/any', () => {
    const o = obs({ a: { volume_mL: 50, pH: 4, species_mol_L: { 'Cu+2': 0.01 }, solids_mg: { AgCl: 7 }, mixedness: 0.9 } }, { stirred_s: { a: 3 }, drops: { d: 2 }, added_mL: { a: 5 } }, 1);
    expect(evaluateCheck({ volume: { container: 'a', min_mL: 40, max_mL: 60 } }, o).ok).toBe(true);
    expect(evaluateCheck({ volume: { container: 'a', max_mL: 40 } }, o)).toEqual({ ok: false, reason: 'a volume is 50 mL, above 40 mL' });
    expect(evaluateCheck({ pH: { container: 'a', min: 3, max: 5 } }, o).ok).toBe(true);
    expect(evaluateCheck({ species: { container: 'a', id: 'Cu+2', min_mol_L: 0.005 } }, o).ok).toBe(true);
    expect(evaluateCheck({ species: { container: 'a', id: 'Fe+3', min_mol_L: 0.005 } }, o).ok).toBe(false);
    expect(evaluateCheck({ solid: { container: 'a', id: 'AgCl', min_mg: 5 } }, o).ok).toBe(true);
    expect(evaluateCheck({ stirred: { container: 'a', min_s: 3 } }, o).ok).toBe(true);
    expect(evaluateCheck({ stirred: { container: 'a', min_s: 4 } }, o).ok).toBe(false);
    expect(evaluateCheck({ mixed: { container: 'a', min_mixedness: 0.8 } }, o).ok).toBe(true);
    expect(evaluateCheck({ spilled: { max_mL: 0.5 } }, o).ok).toBe(false);
    expect(evaluateCheck({ drops: { dropper: 'd', min: 2 } }, o).ok).toBe(true);
    expect(evaluateCheck({ added: { container: 'a', min_mL: 5 } }, o).ok).toBe(true);
    expect(evaluateCheck({ all: [{ spilled: { max_mL: 2 } }, { pH: { container: 'a', max: 3 } }] }, o).ok).toBe(false);
    expect(evaluateCheck({ any: [{ spilled: { max_mL: 0 } }, { pH: { container: 'a', max: 5 } }] }, o).ok).toBe(true);
    expect(evaluateCheck({ pH: { container: 'missing', max: 5 } }, o).reason).toContain('not measured');
  });
});

describe('LessonPlayer', () => {
  const lesson = loadLesson('04-precipitation.json');

  it('advances through steps, counts hints, answers, score, passes, and notifies subscribers', () => {
    const nb = new Notebook();
    const p = new LessonPlayer(lesson, { notebook: nb, lang: 'ja' });
    const events: PlayerEvent[] = [];
    p.subscribe((_s, e) => e && events.push(e));
    expect(p.state.stepIndex).toBe(0);
    expect(p.showHint()).toContain('AgCl');
    p.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: { solids_mg: {} } }));
    expect(p.state.stepIndex).toBe(1);
    p.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: { solids_mg: { PbI2: 10 } } }));
    expect(p.state.steps.every((s) => s.done)).toBe(true);
    expect(p.state.finished).toBe(false);
    expect(p.answer('agcl-colour', 'yellow')).toBe(false);
    expect(p.answer('agcl-colour', 'white')).toBe(true);
    expect(p.answer('pbi2-colour', 'yellow')).toBe(true);
    expect(p.state.finished).toBe(true);
    expect(p.state.status).toBe('passed');
    expect(events.map((e) => e.type)).toEqual(['hint', 'step-completed', 'step-completed', 'answered', 'answered', 'answered', 'finished']);
    expect(nb.entries.some((e) => e.kind === 'step')).toBe(true);
    expect(p.text(lesson.data.title)).toBe(lesson.data.title.ja);
    p.setLanguage('en');
    expect(p.hintsShown('agcl')[0]).toContain('white precipitate');
  });

  it('snapshot and restore carry progress; corrupt or foreign state is refused with a message', () => {
    const p = new LessonPlayer(lesson, { seed: 's1' });
    p.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: {} }));
    p.answer('agcl-colour', 'white');
    const saved = JSON.parse(JSON.stringify(p.snapshot()));
    const q = LessonPlayer.restore(lesson, saved);
    expect(q.state).toEqual(p.state);
    expect(q.seed).toBe('s1');
    expect(() => LessonPlayer.restore(lesson, { v: 1, lessonId: 'x' })).toThrow(LessonStateError);
    expect(() => LessonPlayer.restore(lesson, 'garbage')).toThrow(/corrupt/);
    expect(() => LessonPlayer.restore(lesson, { ...saved, lessonId: 'other' })).toThrow(/not "precipitation"/);
  });

  it('explore mode has no steps and never finishes by itself', () => {
    const d = structuredClone(lesson.data) as Record<string, unknown>;
    d.mode = 'explore';
    delete d.steps;
    delete d.questions;
    delete (d.script as Record<string, unknown>).answers;
    const free = parseLessonValue(d, 'explore.json');
    const p = new LessonPlayer(free);
    p.observe(obs({ salt: {}, lead: {} }));
    expect(p.state.mode).toBe('explore');
    expect(p.currentStep).toBeNull();
    expect(p.state.finished).toBe(false);
  });

  it('parses numbers as learners type them', () => {
    expect(parseNumber('0.12')).toBe(0.12);
    expect(parseNumber('0,12')).toBe(0.12);
    expect(parseNumber('０．１２')).toBe(0.12);
    expect(parseNumber('1e-3')).toBe(0.001);
    expect(parseNumber('abc')).toBeNaN();
    expect(parseNumber('')).toBeNaN();
  });
});
