// The funnel that fills a burette: a file that puts it over the burette's top seats it
// in the mouth (the height computed here from the burette's stated bore and the funnel's stated
// stem); it runs out by the orifice law on its 5 mm stem (Q = C_d·(π d²/4)·√(2gh), the head from
// the cone's closed-form volume); a beaker poured into it fills the burette, with volume and
// moles conserved; the lab seats a funnel let go over a burette and not over a beaker.
import { describe, expect, it } from 'vitest';
import { SYSTEM } from '../../src/chem';
import { Vec3 } from '../../src/liquid/math/vec3';
import { runOf } from '../lab/helpers';

const G = 9.80665;
const CD = 0.61;
/** the funnel-55's stated geometry (docs/model.md "The funnel"): stem bore, stem length, cone top radius, 60° cone */
const STEM_R = 0.0025;
const STEM_L = 0.05;
const TOP_R = 0.0275;
const TAN30 = Math.tan(Math.PI / 6);
/** the burette-50's cavity height: 30 mm below the 50 mark, 50 mL of 11.5 mm bore, 45 mm above the 0 mark */
const BURETTE_H = 0.03 + 50e-6 / (Math.PI * 0.00575 ** 2) + 0.045;
const INSERT = 0.03;

/** The funnel's liquid level above the stem's end for volume v (m³): the stem, then the cone's frustum. */
function funnelLevel(v: number): number {
  const stem = Math.PI * STEM_R * STEM_R * STEM_L;
  if (v <= stem) return v / (Math.PI * STEM_R * STEM_R);
  // frustum from r0 = STEM_R growing at tan 30° per metre up: V(y) = π/3 · y · (r0² + r0 r + r²)
  let lo = 0;
  let hi = (TOP_R - STEM_R) / TAN30;
  for (let i = 0; i < 80; i++) {
    const y = 0.5 * (lo + hi);
    const r = STEM_R + y * TAN30;
    const vy = (Math.PI / 3) * y * (STEM_R ** 2 + STEM_R * r + r * r);
    if (stem + vy > v) hi = y;
    else lo = y;
  }
  return STEM_L + lo;
}

function bench(funnel_mL: number, stock_mL = 0) {
  return runOf({
    containers: [
      { id: 'bur', preset: 'burette-50', position_mm: [0, 240, 0] },
      { id: 'fun', preset: 'funnel-55', position_mm: [3, 0, -2], ...(funnel_mL ? { contents: { solution: 'HCl', conc_M: 0.1, volume_mL: funnel_mL } } : {}) },
      { id: 'stock', preset: 'beaker-100', position_mm: [150, 0, 0], contents: { solution: 'HCl', conc_M: 0.1, volume_mL: Math.max(stock_mL, 1) } },
      { id: 'wide', preset: 'beaker-250', position_mm: [-150, 0, 0] },
    ],
  });
}

describe('funnel-55 in a burette', () => {
  it('a file that puts it over the burette seats it in the mouth, its stem 30 mm inside the rim', () => {
    const run = bench(0);
    const p = run.world.container('fun').position;
    expect(p.x).toBeCloseTo(0, 9);
    expect(p.z).toBeCloseTo(0, 9);
    expect(p.y).toBeCloseTo(0.24 + BURETTE_H - INSERT, 6);
  });

  it('runs out through its stem by the orifice law within 10 %, the head from its cone', () => {
    for (const fill of [40, 15]) {
      const run = bench(fill);
      const f = run.world.container('fun');
      const v0 = f.volume;
      const T = 0.25;
      run.runUntil(T);
      const v1 = f.volume;
      const measured = (v0 - v1) / T;
      const q = CD * ((Math.PI * (2 * STEM_R) ** 2) / 4) * Math.sqrt(2 * G * funnelLevel((v0 + v1) / 2));
      expect(Math.abs(measured - q) / q, `${fill} mL`).toBeLessThan(0.1);
    }
  });

  it('a beaker poured into it fills the burette, nothing spilled, volume and chloride conserved', () => {
    const run = runOf({
      containers: [
        { id: 'bur', preset: 'burette-50', position_mm: [0, 240, 0] },
        { id: 'fun', preset: 'funnel-55', position_mm: [0, 0, 0] },
        { id: 'stock', preset: 'beaker-100', position_mm: [150, 0, 0], contents: { solution: 'HCl', conc_M: 0.1, volume_mL: 50 } },
      ],
      actions: [{ at_s: 0.5, pour: { from: 'stock', into: 'fun', tilt_deg: 90, for_s: 10 } }],
    });
    run.runUntil(30);
    const r = run.report();
    expect(r.totals.spilled_mL).toBeLessThan(0.5);
    expect(r.containers.stock.volume_mL).toBeLessThan(12);
    // what left the beaker, less the film its wall keeps (docs/model.md "The inner film")
    const poured = 50 - r.containers.stock.volume_mL - r.containers.stock.inner_film_mL;
    // what left the beaker is in the burette, but for the column left standing in the stem
    expect(r.containers.bur.volume_mL + r.containers.fun.volume_mL).toBeCloseTo(poured - r.totals.spilled_mL - r.totals.in_flight_mL, 1);
    expect(r.containers.fun.volume_mL).toBeLessThan(1.2);
    expect(Math.abs(r.totals.drift_mL)).toBeLessThan(1e-9);
    // the burette now reads near its top (it reads down from 0), and holds 0.1 M acid
    expect(r.containers.bur.reading_mL!).toBeLessThan(15);
    expect(r.containers.bur.pH!).toBeCloseTo(1.08, 1);
    // every glass holds the one 0.1 M acid: the chloride went with the liquid, mol for mL
    const icl = SYSTEM.componentIndex.get('Cl-')!;
    for (const id of ['bur', 'fun', 'stock']) {
      if (r.containers[id].volume_mL < 0.05) continue;
      const mol = run.model.chemistry.container(id).amounts()[icl];
      expect(mol / (0.1 * r.containers[id].volume_mL * 1e-3), id).toBeCloseTo(1, 6);
    }
  });

  it('the lab seats a funnel let go over the burette, not over a wide beaker or the bench', () => {
    const run = bench(0);
    const out = new Vec3();
    expect(run.model.seatOf('fun', 0.004, 0.003, out)).not.toBeNull();
    expect(out.y).toBeCloseTo(0.24 + BURETTE_H - INSERT, 6);
    expect(run.model.seatOf('fun', -0.15, 0, out)).toBeNull();
    expect(run.model.seatOf('fun', 0.4, 0.2, out)).toBeNull();
    // only a funnel has a seat
    expect(run.model.seatOf('stock', 0, 0, out)).toBeNull();
  });
});
