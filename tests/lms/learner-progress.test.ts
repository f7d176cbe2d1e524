// The learner's seed and saved progress in the app: launch parameters refused whole
// with a warning; the per-browser id made once and kept; progress saved and restored under the
// learner's scope only, with what the LMS kept taking precedence for the player.
import { describe, expect, it } from 'vitest';
import { browserLearnerId, LEARNER_KEY } from '../../src/app/learner';
import { parseLearnerParams } from '../../src/app/learner-params';
import { keepProgress, loadProgress, ScopedKV } from '../../src/app/progress';
import { LessonPlayer } from '../../src/lesson/index';
import { MemoryKV } from '../../src/storage/kv';
import { loadLesson } from '../lesson/helpers';

describe('parseLearnerParams', () => {
  it('reads ?seed= and ?lms=scorm12, and recognises a cmi5 launch', () => {
    expect(parseLearnerParams('?seed=class-3b.07&lms=scorm12')).toEqual({ seed: 'class-3b.07', lms: 'scorm12', warnings: [] });
    expect(parseLearnerParams('?seed=山田').seed).toBe('山田');
    expect(parseLearnerParams('?endpoint=x&fetch=y&registration=z').lms).toBe('cmi5');
    expect(parseLearnerParams('').lms).toBeNull();
  });
  it.each([
    ['?seed=<b>', 'seed'],
    [`?seed=${'a'.repeat(65)}`, 'seed'],
    ['?seed=', 'seed'],
    ['?lms=scorm2004', 'lms'],
  ])('%s is refused whole and named', (q, key) => {
    const p = parseLearnerParams(q);
    expect(p.warnings).toHaveLength(1);
    expect(p.warnings[0].startsWith(`?${key}:`)).toBe(true);
    expect(p.warnings[0]).not.toMatch(/[<>]/);
    expect(key === 'seed' ? p.seed : p.lms).toBeNull();
  });
});

describe('the per-browser learner id', () => {
  it('is made once and kept; two browsers get two', async () => {
    const kv = new MemoryKV();
    const a = await browserLearnerId(kv);
    expect(a).toMatch(/^[0-9a-f-]{36}$/);
    expect(await browserLearnerId(kv)).toBe(a);
    expect(await browserLearnerId(new MemoryKV())).not.toBe(a);
  });
  it('replaces a damaged saved id, and still gives one when storage fails', async () => {
    const kv = new MemoryKV();
    await kv.put(LEARNER_KEY, '<script>');
    expect(await browserLearnerId(kv)).toMatch(/^[0-9a-f-]{36}$/);
    const broken = { get: async () => Promise.reject(new Error('no IDB')), put: async () => undefined, delete: async () => undefined };
    expect(await browserLearnerId(broken)).toMatch(/^[0-9a-f-]{36}$/);
  });
});

describe('progress under the learner scope', () => {
  const lesson = loadLesson('04-precipitation.json');
  const obs = { time_s: 1, report: { time_s: 1, containers: { salt: { volume_mL: 10, solids_mg: { AgCl: 5 } }, lead: { volume_mL: 5 } }, totals: { spilled_mL: 0 } }, events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {} } };
  it('comes back for the same learner and not for another', async () => {
    const kv = new MemoryKV();
    const mine = new ScopedKV(kv, 'learner:a');
    const p = await loadProgress(mine, lesson, { seed: 'a', lang: 'en', restore: true });
    const stop = keepProgress(mine, p, () => {});
    p.player.observe(obs);
    p.player.answer('agcl-colour', 'white');
    stop();
    await new Promise((r) => setTimeout(r, 10));
    const back = await loadProgress(new ScopedKV(kv, 'learner:a'), lesson, { seed: 'a', lang: 'ja', restore: true });
    expect(back.restored).toBe(true);
    expect(back.player.state.steps[0].done).toBe(true);
    expect(back.player.state.answers['agcl-colour'].correct).toBe(true);
    expect(back.player.language).toBe('ja');
    expect(back.notebook.entries.some((e) => e.kind === 'answer')).toBe(true);
    const other = await loadProgress(new ScopedKV(kv, 'learner:b'), lesson, { seed: 'b', lang: 'en', restore: true });
    expect(other.restored).toBe(false);
    expect(other.player.state.steps[0].done).toBe(false);
    const replay = await loadProgress(mine, lesson, { seed: 'a', lang: 'en', restore: false });
    expect(replay.restored).toBe(false);
  });
  it("takes the LMS's snapshot for the player and the LMS's pass mark", async () => {
    const fromLms = new LessonPlayer(lesson, { seed: 'stu-1' });
    fromLms.observe(obs);
    const p = await loadProgress(new ScopedKV(new MemoryKV(), 'scorm:stu-1'), lesson, { seed: 'stu-1', lang: 'en', passAt: 0.9, lmsSaved: fromLms.snapshot(), restore: true });
    expect(p.restored).toBe(true);
    expect(p.player.state.steps[0].done).toBe(true);
    expect(p.player.passAt).toBe(0.9);
    // a snapshot of another learner is not taken
    const q = await loadProgress(new ScopedKV(new MemoryKV(), 'scorm:stu-2'), lesson, { seed: 'stu-2', lang: 'en', lmsSaved: fromLms.snapshot(), restore: true });
    expect(q.player.state.steps[0].done).toBe(false);
  });
});
