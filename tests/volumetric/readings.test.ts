// The meniscus-reading lesson against readings worked out by hand from the glasses'
// stated dimensions: the cylinder reads what it holds, the burette and the graduated pipette
// read down from their 0 marks (the volume below the lowest mark is a taper and a straight run
// of bore, closed-form frusta and cylinders). The play-through's answers are the player's
// readings written to 0.01 mL; here they are compared with these closed forms.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseLesson, playThrough } from '../../src/lesson/index';

const frustum = (r0: number, r1: number, h: number) => (Math.PI * h * (r0 * r0 + r0 * r1 + r1 * r1)) / 3;

describe('reading the meniscus (lesson 07)', () => {
  it("the lesson's readings match the closed-form scales; the HUD's volumes are off", () => {
    const lesson = parseLesson(readFileSync('lessons/07-reading-the-meniscus.json', 'utf8'), '07.json');
    expect(lesson.showVolume).toBe(false);
    const r = playThrough(lesson, { seed: 'erin' });
    expect(r.state.status).toBe('passed');
    const ans = r.player.state.answers;
    expect(Number(ans.cyl.value)).toBeCloseTo(73.4, 2);
    // burette: 0 mark holds 50 mL above the 50 mark, which is a 20 mm taper (r 2 → 5.75 mm) and 10 mm of bore up
    const buretteZero = (frustum(0.002, 0.00575, 0.02) + Math.PI * 0.00575 ** 2 * 0.01) * 1e6 + 50;
    expect(Number(ans.bur0.value)).toBeCloseTo(buretteZero - 44.0, 2);
    // graduated pipette: 10 mark 40 mm up, a 30 mm taper (r 2 → 3.8 mm) and 10 mm of bore below it
    const pipZero = (frustum(0.002, 0.0038, 0.03) + Math.PI * 0.0038 ** 2 * 0.01) * 1e6 + 10;
    expect(Number(ans.gpip.value)).toBeCloseTo(pipZero - 6.55, 2);
    // after the burette ran about 5 mL into the beaker: the reading grew by what the beaker holds
    const beaker = r.model.report().containers.beaker.volume_mL;
    expect(beaker).toBeGreaterThan(4);
    expect(Number(ans.bur1.value)).toBeCloseTo(buretteZero - 44.0 + beaker, 1);
    expect(ans.bur1.correct && ans.bur0.correct && ans.gpip.correct && ans.cyl.correct).toBe(true);
  });

  it('a reading off by more than the tolerance is wrong', () => {
    const lesson = parseLesson(readFileSync('lessons/07-reading-the-meniscus.json', 'utf8'), '07.json');
    const r = playThrough(lesson, { seed: 'erin', answers: { cyl: 73.7, gpip: 0 } });
    expect(r.player.state.answers.cyl.correct).toBe(false);
    expect(r.player.state.answers.gpip.correct).toBe(false);
  });
});
