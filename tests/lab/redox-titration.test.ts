// A permanganate titration through the lab: acidified FeSO₄ in a beaker,
// 0.02 M KMnO₄ dripped in while stirring, as particles through the world; the redox rate
// process mno4-fe2 (src/chem/kinetics/redox.ts) runs in the container's chemistry step. Compared
// with the stoichiometry (MnO₄⁻ + 5 Fe²⁺: the end point at n(Fe)/5c), not with the code's own
// numbers: the first drop after which the purple stays is within one drop of it; and Fe, Mn and
// the charge are conserved to 1e-9 through the reacting run.
import { describe, expect, it } from 'vitest';
import { SYSTEM, Solution } from '../../src/chem/index';
import { COLOUR_CHANNELS } from '../../src/liquid/mixing';
import { bulkRgb, runOf } from './helpers';

const DROP_ML = 0.05;
const FE_M = 0.05;
const FE_ML = 20;
const MNO4_M = 0.02;
// the stoichiometric volume: 20 mL × 0.05 M / 5 / 0.02 M = 10.00 mL = 200 drops
const V_EQ_ML = (FE_ML * FE_M) / 5 / MNO4_M;
const FIRST = 195; // a quick run to 9.75 mL, then drop by drop
const SINGLES = 10;
const WAIT_S = 2;

describe('permanganate titration of Fe2+ through the lab', () => {
  it('the purple persists from the drop that passes n(Fe)/5 (within a drop), Fe/Mn/charge conserved', () => {
    const single = Array.from({ length: SINGLES }, (_, i) => ({ at_s: 12 + i * WAIT_S, drip: { from: 'mn', into: 'B', drops: 1 } }));
    const run = runOf({
      title: 'permanganate titration',
      until_s: 12 + SINGLES * WAIT_S,
      containers: [{ id: 'B', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'FeSO4', conc_M: FE_M, volume_mL: FE_ML } }],
      droppers: [{ id: 'mn', solution: 'KMnO4', conc_M: MNO4_M, drop_mL: DROP_ML }],
      actions: [
        { at_s: 0.2, stir: { in: 'B', turns_per_s: 1.5, direction: 'cw', radius_mm: 10, for_s: 12 + SINGLES * WAIT_S } },
        { at_s: 0.5, drip: { from: 'mn', into: 'B', drops: FIRST, interval_s: 0.05 } },
        ...single,
      ],
    });
    const j = run.model.primaryOf.get('mn') ?? -1;
    expect(j).toBeGreaterThanOrEqual(0);
    const B = run.world.container('B');
    const cc = run.chemistry.container('B');
    const dt = run.world.dt;
    // the state just before each single drop lands: is the bulk purple, and how much is in?
    const seen: { mL: number; gr: number; mno4: number }[] = [];
    for (let i = 0; i < SINGLES; i++) {
      run.runUntil(12 + i * WAIT_S - dt);
      cc.sync();
      const [r, g] = bulkRgb(run, 'B');
      seen.push({ mL: B.tracer[COLOUR_CHANNELS + j] * 1e6, gr: g / r, mno4: cc.speciation.concentration('MnO4-') });
    }
    // the first sample from which it stays tinged pink: green down by a tenth against red, from
    // the pale yellow of the Fe³⁺ before (a just visible tinge; the flask is not white)
    const pink = (i: number) => seen[i].gr < 0.9 * seen[0].gr;
    let k = seen.length;
    while (k > 0 && pink(k - 1)) k--;
    expect(k, JSON.stringify(seen.map((s) => [s.mL.toFixed(3), s.gr.toFixed(3)]))).toBeGreaterThan(0);
    expect(k).toBeLessThan(seen.length);
    const endpoint_mL = seen[k].mL;
    expect(Math.abs(endpoint_mL - V_EQ_ML), `end point ${endpoint_mL} mL vs ${V_EQ_ML}`).toBeLessThanOrEqual(DROP_ML * 1.0001);
    // before it: colourless, the permanganate used up at once; after: it stays
    expect(seen[k - 1].mno4).toBeLessThan(2e-6);
    expect(seen[seen.length - 1].mno4).toBeGreaterThan(1e-5);
    // Fe(III) formed = 5 × permanganate reduced, to 1e-9; Fe, Mn and charge conserved
    run.runUntil(run.untilS);
    run.chemistry.sync();
    const a = new Solution(0, cc.amounts());
    const fe0 = FE_M * FE_ML * 1e-3;
    const mnIn = B.tracer[COLOUR_CHANNELS + j] * 1e3 * MNO4_M;
    expect(Math.abs(a.amountOf('Fe+2') + a.amountOf('Fe+3') - fe0) / fe0).toBeLessThan(1e-9);
    expect(Math.abs(a.amountOf('Mn+2') + a.amountOf('MnO4-') - mnIn) / mnIn).toBeLessThan(1e-9);
    expect(Math.abs(a.amountOf('Fe+3') - 5 * a.amountOf('Mn+2')) / fe0).toBeLessThan(1e-9);
    expect(Math.abs(a.amountOf('Fe+2'))).toBeLessThan(1e-12);
    const drift = new Solution(0, run.chemistry.amountDrift());
    const el = drift.elements_mol();
    for (const e of ['Fe', 'Mn', 'K', 'S']) expect(Math.abs(el[e] ?? 0), e).toBeLessThan(1e-9 * fe0);
    expect(Math.abs(drift.charge_mol())).toBeLessThan(1e-9 * fe0);
    expect(Math.abs(a.charge_mol())).toBeLessThan(1e-9 * fe0);
    expect(SYSTEM.componentIndex.has('Fe+2')).toBe(true);
  }, 300_000);
});
