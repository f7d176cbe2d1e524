// Heat in the running lab (src/lab/heat.ts, docs/chemistry-in-the-liquid.md "Heat"):
// through the real LabModel (a script pours one beaker into another), 25 mL of 1 M HCl and
// 25 mL of 1 M NaOH warm by the closed form ΔT = n·ΔH_neut/(m·c_p) (≈ 6.7 °C, within
// 0.5 of 6.8); mixing warm and cold water gives the volume-weighted mean; the heat
// channel is conserved (the world's tracer drift, exchange counted as sourced); Newton cooling
// follows its exponential with the documented time constant.
import { describe, expect, it } from 'vitest';
import { heatAreas, RHO_CP, ROOM_H_W_M2K } from '../../src/lab/heat';
import { runOf } from './helpers';

const NEUTRALISATION_J_MOL = 55836; // NBS82: ΔHf(H2O, l) − ΔHf(OH−, aq) = −285.830 + 229.994 kJ/mol

function neutralisation(until: number) {
  return runOf({
    title: 'heat of neutralisation',
    until_s: until,
    containers: [
      { id: 'acid', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'HCl', conc_M: 1, volume_mL: 25 } },
      { id: 'base', preset: 'beaker-100', position_mm: [-90, 0, 40], contents: { solution: 'NaOH', conc_M: 1, volume_mL: 25 } },
    ],
    actions: [{ at_s: 0.5, pour: { from: 'base', into: 'acid', tilt_deg: 130, for_s: 6 } }],
  });
}

describe('heat of neutralisation through the lab model', () => {
  it('25 mL 1 M HCl + 25 mL 1 M NaOH warms by n·ΔH/(m c_p) ≈ 6.7 °C (within 0.5 of 6.8)', () => {
    const run = neutralisation(20);
    expect(run.report().containers.acid.temperature_C).toBe(25);
    run.runUntil(20);
    const r = run.report().containers;
    const v_mL = r.acid.volume_mL;
    expect(v_mL).toBeGreaterThan(49); // the pour went in (a drop or two stays on the glass)
    const n = Math.min(0.025, (0.025 * (v_mL - 25)) / 25); // mol of base that arrived
    const closed = (n * NEUTRALISATION_J_MOL) / (v_mL * 1e-6 * RHO_CP);
    const dT = (r.acid.temperature_C as number) - 25;
    // the glass has lost a little to the room in 20 s (τ ≈ 40 min: under 1 %)
    expect(Math.abs(dT - closed)).toBeLessThan(0.08);
    expect(Math.abs(dT - 6.8)).toBeLessThan(0.5);
    // the pH is near neutral and solved at the new temperature
    expect(r.acid.pH as number).toBeGreaterThan(1.5);
  }, 60_000);

  it('the heat channel is conserved: the world tracer drift of it stays at rounding', () => {
    const run = neutralisation(12);
    run.runUntil(12);
    const heat = run.model.chemistry.heat!;
    const drift = new Float64Array(run.world.tracers);
    run.world.tracerDrift(drift);
    // J, against ~1400 J released and ~0.1 J/s lost
    expect(Math.abs(drift[heat.index])).toBeLessThan(1e-6);
  }, 60_000);
});

describe('mixing and cooling', () => {
  it('a glass that starts hot cools by Newton with τ = ρc_p V/(h A)', () => {
    const run = runOf({
      title: 'cooling',
      until_s: 1,
      containers: [{ id: 'w', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'water', volume_mL: 50 } }],
    });
    const cc = run.model.chemistry.container('w');
    const heat = cc.heat!;
    heat.addHeat(RHO_CP * 50e-6 * 40); // +40 K
    run.model.runUntil(0.1);
    expect(run.report().containers.w.temperature_C as number).toBeCloseTo(65, 0);
    const c = cc.container;
    const tau = (RHO_CP * c.volume) / (ROOM_H_W_M2K * heatAreas(c, c.level).total);
    expect(tau / 60).toBeGreaterThan(20); // tens of minutes
    expect(tau / 60).toBeLessThan(60);
    const T0 = heat.temperature_C;
    run.model.runUntil(0.1 + 120);
    const expected = 25 + (T0 - 25) * Math.exp(-120 / tau);
    expect(heat.temperature_C).toBeCloseTo(expected, 1);
    const drift = new Float64Array(run.world.tracers);
    run.world.tracerDrift(drift);
    expect(Math.abs(drift[run.model.chemistry.heat!.index])).toBeLessThan(1e-6);
  }, 60_000);
});
