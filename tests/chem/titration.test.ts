// Titration by drops: 25 mL 0.1 M HCl + phenolphthalein, 0.1 M NaOH added 0.05 mL at a time.
import { describe, expect, it } from 'vitest';
import { Speciation, Speciator, makeStock, speciationColour } from '../../src/chem';
import { isColourless, isPink } from './hue';

const DROP_ML = 0.05;
const PATH_M = 0.05;

function titrate(maxDrops: number) {
  const beaker = makeStock('HCl', { volume_mL: 25, conc_M: 0.1 }).add(makeStock('phenolphthalein', { volume_mL: 2 * DROP_ML }));
  const drop = makeStock('NaOH', { volume_mL: DROP_ML, conc_M: 0.1 });
  const solver = new Speciator();
  const spec = new Speciation();
  const steps: { mL: number; pH: number; hex: string }[] = [];
  for (let n = 1; n <= maxDrops; n++) {
    beaker.add(drop);
    solver.solve(beaker, spec, { warm: spec });
    expect(spec.converged).toBe(true);
    steps.push({ mL: n * DROP_ML, pH: spec.pH, hex: speciationColour(spec, PATH_M).hex });
  }
  return steps;
}

describe('acid–base titration with phenolphthalein', () => {
  const steps = titrate(540);
  const first = steps.find((s) => isPink(s.hex));

  it('turns pink within 0.2 mL of the 25.00 mL equivalence point', () => {
    expect(first).toBeDefined();
    expect(Math.abs(first!.mL - 25)).toBeLessThan(0.2);
  });

  it('stays colourless before the endpoint and pink after it (it persists)', () => {
    for (const s of steps) {
      if (s.mL < first!.mL) expect(isColourless(s.hex), `${s.mL} mL pH ${s.pH}`).toBe(true);
      else expect(isPink(s.hex), `${s.mL} mL pH ${s.pH}`).toBe(true);
    }
  });

  it('shows the steep jump of a strong acid–strong base curve', () => {
    const at = (mL: number) => steps.find((s) => Math.abs(s.mL - mL) < 1e-9)!.pH;
    expect(at(12.5)).toBeGreaterThan(1.3);
    expect(at(12.5)).toBeLessThan(1.6);
    expect(at(24.9)).toBeLessThan(4.2);
    expect(at(25.1)).toBeGreaterThan(9.8);
    expect(at(27)).toBeGreaterThan(11.3);
  });
});
