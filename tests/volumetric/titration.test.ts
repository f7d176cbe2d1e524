// A burette titration headless: the `stopcock` action turns the stopcock evenly
// through the model's input; and a script that watches the flask (a feedback driver writing only
// the model's inputs) finds the phenolphthalein end point within 0.05 mL of the equivalence
// volume c_b·V_b / c_a, read off the burette's scale (reading_mL) as a learner would.
import { describe, expect, it } from 'vitest';
import type { LabDriver, LabModel } from '../../src/lab/lab-model';
import { runOf } from '../lab/helpers';

const apparatus = (cBase: number, actions: unknown[] = []) => ({
  containers: [
    { id: 'bur', preset: 'burette-50', position_mm: [0, 220, 0], contents: { solution: 'HCl', conc_M: 0.1, volume_mL: 51.2 } },
    { id: 'flask', preset: 'erlenmeyer-250', position_mm: [0, 0, 0], contents: { mix: [{ solution: 'NaOH', conc_M: cBase, volume_mL: 10 }, { solution: 'phenolphthalein', volume_mL: 0.1 }] } },
  ],
  actions,
});

/** Open the stopcock wide while the flask is strongly basic, then drop by drop (closing after each drop lands), stopping at the first colourless reading (pH ≤ 8.2). */
class EndpointFinder implements LabDriver {
  finished = false;
  private phase: 'stream' | 'drops' | 'wait' = 'stream';
  private dropsSeen = 0;
  private waitSteps = 0;
  beforeStep(m: LabModel): void {
    const pH = m.chemistry.container('flask').report().pH ?? 14;
    const b = m.burettes.get('bur')!;
    if (this.phase === 'stream') {
      if (pH > 11.3) m.setStopcock('bur', 1);
      else {
        m.setStopcock('bur', 0);
        this.phase = 'wait';
        this.waitSteps = 120;
      }
      return;
    }
    if (this.phase === 'wait') {
      if (--this.waitSteps > 0) return;
      if (pH <= 8.2) {
        this.finished = true;
        return;
      }
      this.phase = 'drops';
      this.dropsSeen = b.drops;
      m.setStopcock('bur', 0.05);
      return;
    }
    if (b.drops > this.dropsSeen) {
      m.setStopcock('bur', 0);
      this.phase = 'wait';
      this.waitSteps = 60; // the drop falls and mixes (the chemistry reads the well-mixed flask)
    }
  }
}

describe('burette titration', () => {
  it('a stopcock action opens the burette evenly and closes it; the flow follows', () => {
    const run = runOf(apparatus(0.1, [{ at_s: 0.5, stopcock: { burette: 'bur', open: 1, over_s: 0.5 } }, { at_s: 4, stopcock: { burette: 'bur', open: 0, over_s: 0 } }]));
    const initial = run.report().containers.bur.reading_mL!;
    run.runUntil(0.76); // the setting for 0.75 s fires before the step that starts then
    expect(run.model.burettes.get('bur')!.open).toBeCloseTo(0.5, 9);
    run.runUntil(3);
    expect(run.model.burettes.get('bur')!.open).toBe(1);
    run.runUntil(6);
    expect(run.model.burettes.get('bur')!.open).toBe(0);
    const delivered = 51.2 - run.report().containers.bur.volume_mL;
    expect(delivered).toBeGreaterThan(1.5);
    // the scale reads down: the reading grew by what left
    expect(run.report().containers.bur.reading_mL! - initial).toBeCloseTo(delivered, 9);
    // everything that left the burette is in the flask (the hanging drop is still in the burette)
    expect(run.report().containers.flask.volume_mL - 10.1).toBeCloseTo(delivered, 9);
  });

  for (const cBase of [0.1, 0.137]) {
    it(`a script that watches the flask finds the end point within 0.05 mL of equivalence (NaOH ${cBase} M)`, () => {
      const run = runOf(apparatus(cBase));
      const initial = run.report().containers.bur.reading_mL!;
      const finder = new EndpointFinder();
      run.model.drive(finder);
      for (let i = 0; i < 120 * 120 && !finder.finished; i++) run.step();
      expect(finder.finished).toBe(true);
      const delivered = run.report().containers.bur.reading_mL! - initial;
      const equivalence = (cBase * 10) / 0.1;
      expect(Math.abs(delivered - equivalence)).toBeLessThan(0.05);
      expect(Math.abs(run.world.totals().drift)).toBeLessThan(1e-15);
    });
  }
});
