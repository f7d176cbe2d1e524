// Every shipped lesson, played through headless by its own script, reaches completion and
// passes. The titration's answer is also worked out from the notebook's curve.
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
      expect(r.model.report().diagnostics.nan_count).toBe(0);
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
      // The burette's readings, worked out independently: it was filled with 51.66 mL and
      // reads down from its 0 mark, which holds 50 mL above the 50 mark 30 mm up the cavity (a 20 mm
      // taper from r 2 mm to the 5.75 mm bore, then 10 mm of bore); what it gave is what the flask gained.
      const taper = (Math.PI * 0.02 * (0.002 ** 2 + 0.002 * 0.00575 + 0.00575 ** 2)) / 3;
      const zero_mL = (taper + Math.PI * 0.00575 ** 2 * 0.01) * 1e6 + 50;
      const initial = zero_mL - 51.66;
      const php_mL = 2 * 0.05;
      const final = initial + r.model.report().containers.flask.volume_mL - 10 - php_mL;
      expect(r.player.answer('initial', initial.toFixed(2))).toBe(true);
      expect(r.player.answer('final', final.toFixed(2))).toBe(true);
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
    // both steps (1 + 2 points) and the two burette readings the script answers
    expect(r.player.score().raw).toBe(5);
    for (const wrong of [2, 3]) r.player.answer('conc', wrong);
    // "why" allows unlimited attempts, so the learner hands in
    expect(r.player.state.finished).toBe(false);
    r.player.finish();
    expect(r.player.state.finished).toBe(true);
    expect(r.player.state.status).toBe('failed');
  });
});

describe('LessonSession (one class, headless and in the app)', () => {
  it('samples the model every 0.25 s of lab time and hears its drops', async () => {
    const { LessonSession, LessonPlayer, Notebook, lessonModel } = await import('../../src/lesson/index');
    const lesson = loadLesson('02-titration.json');
    const notebook = new Notebook();
    const player = new LessonPlayer(lesson, { seed: 'dana', notebook });
    const model = lessonModel(lesson, player.unknowns);
    // the learner's bench holds their unknown, without the script
    const flask = model.report().containers.flask;
    expect(flask.volume_mL).toBeGreaterThan(0);
    expect(model.driving).toBe(false);
    const s = new LessonSession(model, lesson, { player, notebook });
    const dropper = [...model.droppers.keys()][0];
    const tip = model.world.container('flask').position.clone();
    tip.y += 0.2;
    model.setPose(dropper, tip, model.droppers.get(dropper)!.orientation);
    model.drop(dropper);
    model.drop(dropper);
    expect(s.tracker.events.drops[dropper]).toBe(2);
    const drop_mL = model.droppers.get(dropper)!.dropVolume * 1e6;
    model.runUntil(1);
    // sampled from the model's steps: the two drops have fallen 0.2 m and arrived in the flask
    expect(notebook.entries.filter((e) => e.kind === 'drop').length).toBe(2);
    expect(s.tracker.events.added_mL.flask).toBeCloseTo(2 * drop_mL, 6);
    s.detach();
    model.drop(dropper);
    expect(s.tracker.events.drops[dropper]).toBe(2);
  });
});
