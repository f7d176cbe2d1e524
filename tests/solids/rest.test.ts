// Bodies at rest stay at rest (docs/model.md "Contact"): resolved corner by corner,
// a cube or a nail lying on a glass's bottom would creep; pressed onto it in still liquid (or
// none) and slow, a body is held, as on the bench. In a stirred glass it is not: the vortex still
// carries a floating cube round.
import { describe, expect, it } from 'vitest';
import { parseExperimentValue } from '../../src/experiment/index';
import { ExperimentRun } from '../../src/lab/experiment-run';

const at = (run: ExperimentRun, id: string) => run.report().solids[id].position_mm;
const moved = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

describe('bodies at rest', () => {
  it('an ice cube in an empty glass and a marble chip in water stay where they came to rest', () => {
    const run = new ExperimentRun(
      parseExperimentValue(
        {
          containers: [
            { id: 'dry', preset: 'beaker-250', position_mm: [0, 0, 0] },
            { id: 'wet', preset: 'beaker-250', position_mm: [150, 0, 0], contents: { solution: 'water', volume_mL: 150 } },
          ],
          solids: [{ id: 'ice', kind: 'ice', size_mm: 20 }, { id: 'chip', kind: 'marble', size_mm: 10 }],
          actions: [{ at_s: 0.2, drop_solid: { solid: 'ice', into: 'dry' } }, { at_s: 0.2, drop_solid: { solid: 'chip', into: 'wet' } }],
          until_s: 20,
        },
        'rest.json',
      ),
    );
    run.runUntil(5);
    const ice = at(run, 'ice');
    const chip = at(run, 'chip');
    run.runUntil(15);
    // 10 s later: under a tenth of a millimetre (the creep was about 2 mm/s)
    expect(moved(ice, at(run, 'ice'))).toBeLessThan(0.1);
    expect(moved(chip, at(run, 'chip'))).toBeLessThan(0.1);
    expect(run.report().solids.chip.in).toBe('wet');
  });

  it('a floating cube in a stirred glass still circles with the vortex', () => {
    const run = new ExperimentRun(
      parseExperimentValue(
        {
          containers: [{ id: 'g', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { solution: 'water', volume_mL: 180 } }],
          solids: [{ id: 'ice', kind: 'ice', size_mm: 14 }],
          actions: [
            { at_s: 0.2, drop_solid: { solid: 'ice', into: 'g' } },
            { at_s: 2, stir: { in: 'g', turns_per_s: 1.5, direction: 'ccw', radius_mm: 12, for_s: 12 } },
          ],
          until_s: 14,
        },
        'stir.json',
      ),
    );
    run.runUntil(3);
    const a = at(run, 'ice');
    run.runUntil(12);
    expect(moved(a, at(run, 'ice'))).toBeGreaterThan(3);
  });
});
