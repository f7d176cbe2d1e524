// The burette: flow against head follows the orifice law Q = C_d·A·√(2gh) within
// 10 %, computed here independently from the burette's bore (π r² of the straight tube) and the
// tip's stated geometry; drop by drop at a small opening with drops of 0.03–0.05 mL; the
// stopcock conserves volume and moles; reading_mL reads down from 0 at the top.
import { describe, expect, it } from 'vitest';
import { runOf } from '../lab/helpers';

const G = 9.80665;
/** The burette-50's stated geometry (docs/model.md): bore radius, tip bore, C_d, tip below the cavity, scale below the 50 mark. */
const BORE_R = 0.00575;
const TIP_D = 0.0007;
const CD = 0.61;
const TIP_BELOW = 0.075;

function bench(fill_mL: number) {
  return runOf({
    containers: [
      { id: 'bur', preset: 'burette-50', position_mm: [0, 220, 0], contents: { solution: 'HCl', conc_M: 0.1, volume_mL: fill_mL } },
      { id: 'flask', preset: 'erlenmeyer-250', position_mm: [0, 0, 0] },
    ],
  });
}

/** The head from the flat level to the tip, m, from the tube's volume closed form: the taper (a frustum 2 → 5.75 mm over 20 mm) then the straight bore. */
function headFor(volume_m3: number): number {
  const taper = (Math.PI * 0.02 * (0.002 ** 2 + 0.002 * BORE_R + BORE_R ** 2)) / 3;
  const level = 0.02 + (volume_m3 - taper) / (Math.PI * BORE_R ** 2);
  return level + TIP_BELOW;
}

describe('burette-50', () => {
  it('reads down from 0 at the top: 50 mL below the 0 mark reads 50, the 0 mark holds 50 mL more than the 50 mark', () => {
    const run = bench(52.3);
    const r = run.report().containers.bur.reading_mL!;
    // The 50 mark sits 30 mm up the cavity: volume below it is the taper plus 10 mm of bore.
    const below50 = (Math.PI * 0.02 * (0.002 ** 2 + 0.002 * BORE_R + BORE_R ** 2)) / 3 + Math.PI * BORE_R ** 2 * 0.01;
    const zero = below50 + 50e-6;
    expect(r).toBeCloseTo((zero - 52.3e-6) * 1e6, 9);
  });

  it('flow against head follows the orifice law within 10 % (full open, and at 0.5)', () => {
    for (const open of [1, 0.5]) {
      for (const fill of [52, 30, 12]) {
        const run = bench(fill);
        run.model.setStopcock('bur', open);
        const v0 = run.world.container('bur').volume;
        const T = 2;
        run.runUntil(T);
        const v1 = run.world.container('bur').volume;
        const measured = (v0 - v1) / T;
        // Q at the mean head over the interval (the head falls as the burette drains).
        const hMean = headFor((v0 + v1) / 2);
        const q = CD * open * ((Math.PI * TIP_D * TIP_D) / 4) * Math.sqrt(2 * G * hMean);
        expect(Math.abs(measured - q) / q).toBeLessThan(0.1);
      }
    }
  });

  it('drips at a small opening: drops of 0.03–0.05 mL, each a whole drop, volume and moles conserved', () => {
    const run = bench(50);
    const drops: number[] = [];
    let last = run.world.container('bur').volume;
    run.model.onStep(() => {
      const v = run.world.container('bur').volume;
      if (v < last - 1e-15) drops.push(last - v);
      last = v;
    });
    run.model.setStopcock('bur', 0.03);
    run.runUntil(20);
    expect(drops.length).toBeGreaterThan(3);
    for (const d of drops) {
      expect(d * 1e6).toBeGreaterThanOrEqual(0.03);
      expect(d * 1e6).toBeLessThanOrEqual(0.05);
    }
    expect(new Set(drops.map((d) => d.toPrecision(9))).size).toBe(1);
    run.model.setStopcock('bur', 0);
    run.runUntil(23);
    const t = run.world.totals();
    expect(Math.abs(t.drift)).toBeLessThan(1e-15);
    // every drop landed in the flask: what left the burette is what the flask holds
    const flask = run.world.container('flask').volume;
    expect(flask).toBeCloseTo(drops.reduce((a, b) => a + b, 0), 15);
    const hcl = (run.report().containers.flask.species_mol_L['Cl-'] ?? 0) * flask * 1e3;
    expect(hcl).toBeCloseTo(0.1 * flask * 1e3, 9);
  });

  it('a closed stopcock holds; a glass without a stopcock refuses setStopcock', () => {
    const run = bench(40);
    expect(run.model.setStopcock('flask', 1)).toBe(false);
    run.runUntil(1);
    expect(run.world.container('bur').volume).toBeCloseTo(40e-6, 15);
  });
});
