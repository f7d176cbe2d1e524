// Titration by drips through the world: 25 mL of 0.1 M HCl with two drops of
// phenolphthalein, 0.1 M NaOH dripped in 0.05 mL drops (as particles) while stirring. The
// endpoint — the bulk turns pink and stays pink — lies within 0.2 mL of 25 mL.
import { describe, expect, it } from 'vitest';
import { COLOUR_CHANNELS } from '../../src/liquid/mixing';
import { bulkRgb, isPink, runOf } from './helpers';

describe('titration by drips', () => {
  it('25 mL 0.1 M HCl + phenolphthalein, 0.1 M NaOH in 0.05 mL drops: endpoint within 0.2 mL of 25 mL', () => {
    const run = runOf({
      title: 'titration',
      until_s: 34,
      containers: [{ id: 'B', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'HCl', conc_M: 0.1, volume_mL: 25 } }],
      droppers: [
        { id: 'php', solution: 'phenolphthalein' },
        { id: 'base', solution: 'NaOH', conc_M: 0.1, drop_mL: 0.05 },
      ],
      actions: [
        { at_s: 0.2, drip: { from: 'php', into: 'B', drops: 2, interval_s: 0.2 } },
        { at_s: 1, stir: { in: 'B', turns_per_s: 1.5, direction: 'cw', radius_mm: 10, for_s: 32 } },
        { at_s: 1.5, drip: { from: 'base', into: 'B', drops: 540, interval_s: 0.05 } },
      ],
    });
    const jBase = run.model.primaryOf.get('base') ?? -1;
    expect(jBase).toBeGreaterThanOrEqual(0);
    const B = run.world.container('B');
    let endpoint_mL = Number.NaN;
    const steps = Math.round(run.untilS / run.world.dt);
    for (let i = 0; i < steps; i++) {
      run.step();
      const [r, g, b] = bulkRgb(run, 'B');
      const pink = isPink(r, g, b);
      const base_mL = B.tracer[COLOUR_CHANNELS + jBase] * 1e6;
      if (pink && Number.isNaN(endpoint_mL)) endpoint_mL = base_mL;
      if (!pink) endpoint_mL = Number.NaN; // it must stay pink
    }
    const total_mL = B.tracer[COLOUR_CHANNELS + jBase] * 1e6;
    expect(total_mL).toBeGreaterThan(26.5); // all 27 mL dripped (minus what is still in flight)
    expect(Math.abs(endpoint_mL - 25), `endpoint at ${endpoint_mL} mL`).toBeLessThan(0.2);
    const rep = run.report().containers.B;
    expect(rep.pH as number).toBeGreaterThan(10);
  }, 60_000);
});
