// A container's inflow colour: clear liquid arriving in it is drawn in that colour (the
// paper's c_in), counted as a colour source so colour mass stays accounted for.
import { describe, expect, it } from 'vitest';
import { parseExperiment } from '../../src/experiment/index';
import { ExperimentRun } from '../../src/lab/experiment-run';

const doc = (inflow: string | null) => ({
  title: 'inflow',
  until_s: 8,
  containers: [
    { id: 'W', preset: 'beaker-100', position_mm: [-130, 0, 0], contents: { volume_mL: 50 } },
    { id: 'B', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { volume_mL: 80, ...(inflow ? { inflow_color: inflow } : {}) } },
  ],
  actions: [{ at_s: 0.2, pour: { from: 'W', into: 'B', tilt_deg: 110, for_s: 2 } }],
});

describe('inflow colour', () => {
  it('clear water poured into a container with an inflow colour arrives in that colour', () => {
    const plain = new ExperimentRun(parseExperiment(JSON.stringify(doc(null)), 'a.json'));
    plain.runUntil(8);
    const tinted = new ExperimentRun(parseExperiment(JSON.stringify(doc('#d02020')), 'b.json'));
    tinted.runUntil(8);
    const hexToRgb = (h: string) => [1, 3, 5].map((i) => Number.parseInt(h.slice(i, i + 2), 16));
    const [r, g, b] = hexToRgb(tinted.report().containers.B.color as string);
    expect(r).toBeGreaterThan(g + 40);
    expect(r).toBeGreaterThan(b + 40);
    const [pr, pg, pb] = hexToRgb(plain.report().containers.B.color as string);
    expect(Math.abs(pr - pg) + Math.abs(pg - pb)).toBeLessThan(20);
    // colour mass is still accounted for (the inflow colour is a counted source)
    for (const v of tinted.world.tracerDrift(new Float64Array(tinted.world.tracers))) expect(Math.abs(v)).toBeLessThan(1e-12);
  });
});
