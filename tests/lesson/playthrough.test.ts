// Every shipped lesson, played through headless by its own script, reaches completion and
// passes (issue 6, tests). The titration's answer is also worked out from the notebook's curve.
import { describe, expect, it } from 'vitest';
import { equivalencePoint, playThrough } from '../../src/lesson/index';
import { LESSON_FILES, loadLesson } from './helpers';

describe('lesson play-through', () => {
  it('ships at least six lessons', () => {
    expect(LESSON_FILES.length).toBeGreaterThanOrEqual(6);
  });

  for (const f of LESSON_FILES) {
    it(`${f}: its script completes every step and passes`, () => {
      const lesson = loadLesson(f);
      const r = playThrough(lesson, { seed: 'ci-learner' });
      expect(r.pending, `step not reached: ${r.pending}`).toBeNull();
      expect(r.state.steps.every((s) => s.done)).toBe(true);
      expect(r.state.completed).toBe(true);
      expect(r.state.finished).toBe(true);
      expect(r.state.status).toBe('passed');
      expect(r.state.progress).toBe(1);
      // steps complete in order
      const times = r.state.steps.map((s) => s.completedAt_s as number);
      expect([...times].sort((a, b) => a - b)).toEqual(times);
      expect(r.run.report().diagnostics.nan_count).toBe(0);
    });
  }

  it('titration: the notebook curve gives the learner their own unknown within tolerance', () => {
    const lesson = loadLesson('02-titration.json');
    for (const seed of ['alice', 'bob']) {
      const r = playThrough(lesson, { seed, answer: false });
      const curve = r.notebook.titrationCurve('flask');
      expect(curve.length).toBeGreaterThan(20);
      expect(curve[0].pH).toBeGreaterThan(12);
      expect(curve[curve.length - 1].pH).toBeLessThan(3);
      const eq = equivalencePoint(curve)!;
      const c = (0.1 * eq.added_mL) / 10;
      const truth = r.player.unknowns.c_NaOH;
      expect(Math.abs(c - truth) / truth).toBeLessThan(0.1);
      expect(r.player.answer('conc', c)).toBe(true);
      expect(r.player.answer('why', 'ph')).toBe(true);
      expect(r.player.state.status).toBe('passed');
      expect(r.notebook.toCSV()).toContain('pH');
    }
  });

  it('a wrong answer lowers the score and can fail the lesson', () => {
    const lesson = loadLesson('02-titration.json');
    const r = playThrough(lesson, { seed: 'carol', answers: { conc: 1, why: 'heat' } });
    expect(r.state.steps.every((s) => s.done)).toBe(true);
    expect(r.player.state.answers.why.correct).toBe(false);
    expect(r.player.state.answers.conc).toMatchObject({ correct: false, attempts: 1 });
    expect(r.player.score().raw).toBe(3);
    for (const wrong of [2, 3]) r.player.answer('conc', wrong);
    // "why" allows unlimited attempts, so the learner hands in
    expect(r.player.state.finished).toBe(false);
    r.player.finish();
    expect(r.player.state.finished).toBe(true);
    expect(r.player.state.status).toBe('failed');
  });
});

describe('LessonSession (the app side)', () => {
  it('builds the learner bench without the script and checks steps from samples', async () => {
    const { LessonSession } = await import('../../src/lesson/index');
    const s = new LessonSession(loadLesson('02-titration.json'), { seed: 'dana' });
    expect(s.experiment.actions).toEqual([]);
    expect(s.experiment.containers[0].contents.parts[0].concM).toBe(s.player.unknowns.c_NaOH);
    const rep = (t: number, v: number, pH: number) => ({ time_s: t, containers: { flask: { volume_mL: v, pH } }, totals: { spilled_mL: 0 } });
    s.sample(rep(0, 10, 12.9));
    s.drop(0.5, 'php', 0.05);
    s.drop(0.9, 'php', 0.05);
    s.sample(rep(1, 10.1, 12.9));
    expect(s.player.state.stepIndex).toBe(1);
    s.sample(rep(20, 22, 3));
    expect(s.player.state.steps.every((x) => x.done)).toBe(true);
    expect(s.notebook.titrationCurve('flask').length).toBe(3);
  });
});
