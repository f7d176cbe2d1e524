// The lesson check `dip` (strips must be checkable): the last strip from a pad, the
// glass it was dipped in, and the printed chart's pH it matches. On the real lab model: a strip
// dipped in 0.05 M sodium carbonate (pH 11.3 by the chemistry; the chart's steps are whole pH
// units) passes 10..12 and fails 6..8; before any dip, in another glass, or from an unknown pad it
// fails with its reason; lesson 08 plays through with its strip step.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseExperimentValue } from '../../src/experiment/index';
import { experimentModel } from '../../src/lab/experiment-run';
import { evaluateCheck } from '../../src/lesson/checks';
import { parseLesson } from '../../src/lesson/index';
import { playThrough } from '../../src/lesson/play-through';

function bench() {
  const file = {
    containers: [
      { id: 'soda', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'Na2CO3', conc_M: 0.05, volume_mL: 50 } },
      { id: 'salt', preset: 'beaker-100', position_mm: [90, 0, 0], contents: { solution: 'NaCl', conc_M: 0.1, volume_mL: 50 } },
    ],
    instruments: [{ id: 'strips', kind: 'ph-strips' }],
    actions: [{ at_s: 0, wait: { for_s: 1 } }],
  };
  const model = experimentModel(parseExperimentValue(file, 'dip.json'));
  model.runUntil(0.5);
  const obs = () => ({ time_s: model.time, report: model.report(), events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {} } });
  return { model, obs };
}

describe('the dip check', () => {
  it('passes on the strip the chart reads, fails otherwise with a reason', () => {
    const { model, obs } = bench();
    const basic = { dip: { strips: 'strips', container: 'soda', min_pH: 10, max_pH: 12 } };
    const before = evaluateCheck(basic, obs());
    expect(before.ok).toBe(false);
    expect(before.reason).toMatch(/no strip/);
    expect(model.dip('strips', 'soda')).toBe(true);
    const r = model.report();
    expect(r.containers.soda.pH).toBeGreaterThan(11);
    expect(r.instruments.ph_strips.strips.chart_pH).toBeGreaterThanOrEqual(10);
    expect(evaluateCheck(basic, obs()).ok).toBe(true);
    expect(evaluateCheck({ dip: { strips: 'strips', container: 'soda', min_pH: 6, max_pH: 8 } }, obs()).ok).toBe(false);
    expect(evaluateCheck({ dip: { strips: 'strips' } }, obs()).ok).toBe(true);
    const elsewhere = evaluateCheck({ dip: { strips: 'strips', container: 'salt' } }, obs());
    expect(elsewhere.ok).toBe(false);
    expect(elsewhere.reason).toMatch(/dipped in soda, not salt/);
    expect(evaluateCheck({ dip: { strips: 'pad' } }, obs()).reason).toMatch(/no such pad/);
    // a fresh strip in the salt water: neutral on the chart
    model.dip('strips', 'salt');
    expect(evaluateCheck({ dip: { strips: 'strips', container: 'salt', min_pH: 6, max_pH: 8 } }, obs()).ok).toBe(true);
  });

  it('lesson 08 completes its strip step from its script', () => {
    const lesson = parseLesson(readFileSync('lessons/08-ph-meter.json', 'utf8'), '08.json');
    expect(lesson.steps.map((s) => s.id)).toContain('strip-soda');
    const r = playThrough(lesson, { seed: 'guest' });
    expect(r.player.state.steps.every((s) => s.done)).toBe(true);
  });
});
