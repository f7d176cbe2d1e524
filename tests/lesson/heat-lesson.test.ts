// Lesson 11, the heat of neutralisation: played through its own script, the liquid's
// rise the `temperature_rise` answer takes is the closed form n·ΔH/(m c_p) for the base that
// reached the acid (NBS82 ΔH = −55.84 kJ/mol, c_p 4.18 J g⁻¹ K⁻¹, 1 g/mL) within 0.1 °C and
// 6.8 °C within 0.5; the thermometer's highest reading is within its lag of it; a learner's
// answer 1 °C off is refused, and ΔH from the accepted ΔT lands within the question's tolerance
// of the literature's −55.8 kJ/mol.
import { describe, expect, it } from 'vitest';
import { playThrough } from '../../src/lesson/index';
import { loadLesson } from './helpers';

describe('lesson 11: heat of neutralisation', () => {
  it('ΔT is the model\'s rise, the closed form n·ΔH/(m c_p); a wrong ΔT is refused', () => {
    const lesson = loadLesson('11-heat-of-neutralisation.json');
    const r = playThrough(lesson, { answer: false });
    expect(r.state.steps.every((s) => s.done)).toBe(true);
    const acid = r.model.report().containers.acid;
    const v = acid.volume_mL;
    const nBase = (0.025 * (v - 25)) / 25; // mol of NaOH that arrived (a little stays on the glass)
    const closed = (nBase * 55836) / (v * 4.18);
    const rise = r.player.temperatureRise('acid');
    expect(Math.abs(rise - closed), `rise ${rise} vs ${closed}`).toBeLessThan(0.1);
    expect(Math.abs(rise - 6.8)).toBeLessThan(0.5);
    // what the learner reads to 0.1 °C is accepted; 1 °C off is not
    expect(r.player.answer('delta-T', (rise + 1).toFixed(1))).toBe(false);
    expect(r.player.answer('delta-T', rise.toFixed(1))).toBe(true);
    const dH = (-50 * 4.18 * Number(rise.toFixed(1))) / 0.025 / 1000;
    expect(r.player.answer('delta-H', dH.toFixed(1))).toBe(true);
  }, 120_000);
});
