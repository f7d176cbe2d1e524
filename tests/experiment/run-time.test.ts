// Valid files that never finish: any file the loader accepts runs to its until_s
// within a wall time proportional to it — 0.5 s of start-up plus 0.5 s per container per
// simulated second here, twice the worst measured on the 2-core dev machine (0.21 s per
// container-second: capillaries at the 2 mm minimum taking drops; docs/hardening.md) — and
// stays finite and conserved. Short runs keep the test fast.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ExperimentError, parseExperimentValue } from '../../src/experiment';
import { ExperimentRun } from '../../src/lab/experiment-run';
import { experimentFile } from './arbitrary';

/** the wall-time bound, ms, for a file of n containers simulated for untilS seconds */
const wallBoundMs = (n: number, untilS: number) => 500 + 500 * n * untilS;

describe('run time', () => {
  it('any accepted file finishes within 0.5 s + 0.5 s × containers × until_s, finite and conserved', () => {
    let accepted = 0;
    fc.assert(
      fc.property(experimentFile(0.4), (file) => {
        let exp: ReturnType<typeof parseExperimentValue>;
        try {
          exp = parseExperimentValue(file, 'prop.json');
        } catch (e) {
          if (e instanceof ExperimentError) return; // refused: not this property's business
          throw e;
        }
        accepted++;
        const t0 = performance.now();
        const run = new ExperimentRun(exp);
        run.runUntil(exp.untilS);
        const ms = performance.now() - t0;
        const r = run.report();
        expect(r.time_s).toBeCloseTo(exp.untilS, 1);
        expect(ms, `${ms.toFixed(0)} ms for ${exp.untilS} s of ${JSON.stringify(file)}`).toBeLessThan(wallBoundMs(exp.containers.length, exp.untilS));
        expect(r.diagnostics.nan_count).toBe(0);
        expect(Math.abs(r.totals.drift_mL)).toBeLessThanOrEqual(1e-9 * (r.totals.initial_mL + r.totals.sourced_mL) + 1e-9);
      }),
      { numRuns: 24 },
    );
    expect(accepted).toBeGreaterThan(8);
  }, 60_000);

  it('the slowest accepted glass — a 2 mm capillary taking a drop every 0.05 s — keeps within the bound', () => {
    const exp = parseExperimentValue(
      {
        until_s: 1,
        containers: [{ id: 'cap', shape: { kind: 'test-tube', inner_radius_mm: 2, height_mm: 60 }, position_mm: [0, 0, 0], contents: { volume_mL: 0.3, solution: 'HCl', conc_M: 0.1 } }],
        droppers: [{ id: 'd', solution: 'NaOH', conc_M: 0.1 }],
        actions: [{ drip: { from: 'd', into: 'cap', drops: 20, interval_s: 0.05 } }],
      },
      'capillary.json',
    );
    const t0 = performance.now();
    const run = new ExperimentRun(exp);
    run.runUntil(exp.untilS);
    const ms = performance.now() - t0;
    const r = run.report();
    expect(ms).toBeLessThan(wallBoundMs(1, 1));
    expect(r.diagnostics.capped_steps).toBeGreaterThan(0);
    expect(r.diagnostics.nan_count).toBe(0);
  });
});
