// Lesson 12, the permanganate titration of Fe²⁺: the self-indicating end point. For
// learners with different hidden concentrations, the volume in the flask when the step's check
// first holds (the pink stays) gives, by the stoichiometry the lesson teaches
// (c = 5 × 0.0200 × V / 20), the learner's own Fe²⁺ concentration within 2 %, and that answer is
// accepted; before the end point the flask shows no permanganate (the reaction takes each drop).
import { describe, expect, it } from 'vitest';
import { playThrough } from '../../src/lesson/index';
import { loadLesson } from './helpers';

describe('lesson 12: permanganate titration of Fe2+', () => {
  for (const seed of ['alice', 'bob']) {
    it(`${seed}: the end point gives the hidden concentration by 5 × c(MnO4-) × V / V(Fe)`, () => {
      const lesson = loadLesson('12-permanganate-titration.json');
      const full = playThrough(lesson, { seed, answer: false });
      const t = full.state.steps[0].completedAt_s;
      expect(t).not.toBeNull();
      const at = playThrough(lesson, { seed, answer: false, until_s: t as number });
      const flask = at.model.report().containers.flask;
      const V_mL = flask.volume_mL - 20;
      const c = (5 * 0.02 * V_mL) / 20;
      const truth = full.player.unknowns.c_Fe;
      expect(Math.abs(c - truth) / truth, `c ${c} vs ${truth}`).toBeLessThan(0.02);
      expect(full.player.answer('conc', c.toFixed(4))).toBe(true);
      // half way, the permanganate is used up as it arrives: no MnO4- in the flask
      const half = playThrough(lesson, { seed, answer: false, until_s: (t as number) / 2 });
      expect(half.model.report().containers.flask.species_mol_L['MnO4-'] ?? 0).toBeLessThan(1e-6);
      expect(half.model.report().containers.flask.species_mol_L['Fe+3'] ?? 0).toBeGreaterThan(1e-4);
    }, 300_000);
  }
});
