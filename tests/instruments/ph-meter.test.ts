// The pH meter, strips, thermometer and balance as model objects: readings against
// the local chemistry, the electrode's first-order lag against its closed form, the seeded
// offset removed by a two-point calibration, a drop in an unstirred glass read near and far,
// the strip's colour against the chart, the balance against water's density. Headless runs of
// experiment files through the model's inputs.
import { describe, expect, it } from 'vitest';
import { paperColour, PAPER_PATH_M } from '../../src/chem';
import { PH_ELECTRODE_TAU_S } from '../../src/lab/instruments/ph-meter';
import { WATER_DENSITY_25C, glassMass } from '../../src/lab/instruments/balance';
import { PRESETS } from '../../src/liquid/geometry/shape';
import { runOf } from '../lab/helpers';

const beaker = (id: string, x: number, contents?: object) => ({ id, preset: 'beaker-100', position_mm: [x, 0, 0], ...(contents ? { contents } : {}) });
const METER = { id: 'meter', kind: 'ph-meter', seed: 7 };

function finish(file: object) {
  const run = runOf(file, { particleCapacity: 8000 });
  run.runUntil(run.untilS);
  return run;
}

describe('pH meter', () => {
  it('an uncalibrated meter is off by its seeded error; a 4.01/6.86 calibration removes it', () => {
    const glasses = [beaker('b4', -120, { solution: 'buffer-4.01', volume_mL: 40 }), beaker('b7', 0, { solution: 'buffer-6.86', volume_mL: 40 }), beaker('s', 120, { solution: 'CH3COOH', conc_M: 0.01, volume_mL: 40 })];
    const rawRun = finish({ containers: glasses, instruments: [METER], actions: [{ probe: { meter: 'meter', in: 's', for_s: 20 } }] });
    const raw = rawRun.report();
    const m0 = raw.instruments.ph_meters.meter;
    const e = rawRun.model.instruments.meters.get('meter')!;
    expect(m0.local_pH).not.toBeNull();
    // 0.01 M acetic acid: the closed form pH ≈ ½(pKa − log c) = ½(4.757 + 2) = 3.38 (activity aside)
    expect(Math.abs(m0.local_pH! - 3.38)).toBeLessThan(0.05);
    expect(Math.abs(m0.pH - m0.local_pH!)).toBeGreaterThan(0.1);
    // settled (20 s = 10 τ), the uncalibrated error is the seeded line's: δ + (s − 1)(pH − 7)
    expect(Math.abs(m0.pH - m0.local_pH! - (e.offset + (e.slope - 1) * (m0.local_pH! - 7)))).toBeLessThan(0.006);
    const cal = finish({
      containers: glasses,
      instruments: [METER],
      actions: [
        { probe: { meter: 'meter', in: 'b7', for_s: 20, calibrate_pH: 6.86 } },
        { probe: { meter: 'meter', in: 'b4', for_s: 20, calibrate_pH: 4.01 } },
        { probe: { meter: 'meter', in: 's', for_s: 20 } },
      ],
    }).report();
    const m = cal.instruments.ph_meters.meter;
    expect(m.calibrated).toBe(2);
    expect(m.buffers).toEqual([6.86, 4.01]);
    // a linear electrode error is removed exactly by a two-point line; what is left is the buffers'
    // own difference from their nominal values (the solver: 4.009, 6.877) and the lag's last 0.01 %
    expect(Math.abs(m.pH - m.local_pH!)).toBeLessThan(0.03);
    expect(m.in).toBeNull();
  });

  it('the electrode follows a step with a first-order lag, τ = 2 s: 63 % at τ', () => {
    const file = (for_s: number) => ({ containers: [beaker('b4', 0, { solution: 'buffer-4.01', volume_mL: 40 })], instruments: [METER], actions: [{ probe: { meter: 'meter', in: 'b4', for_s } }] });
    const run = finish(file(PH_ELECTRODE_TAU_S));
    const meter = run.model.instruments.meters.get('meter')!;
    const local = run.report().instruments.ph_meters.meter.local_pH!;
    // from 7 (its storage) toward the buffer: 1 − e^(−t/τ) of the way at t = τ (sampling every 0.05 s delays it a little)
    const frac = (7 - meter.electrode) / (7 - local);
    expect(Math.abs(frac - (1 - Math.exp(-1)))).toBeLessThan(0.03);
    // and the display is the electrode through the seeded line: raw = 7 + s(pH_e − 7) + δ
    expect(meter.raw).toBeCloseTo(7 + meter.slope * (meter.electrode - 7) + meter.offset, 12);
    expect(Math.abs(meter.offset)).toBeGreaterThanOrEqual(0.15);
  });

  it('an unstirred glass reads differently near an added drop than far from it', () => {
    const file = {
      containers: [beaker('w', 0, { solution: 'NaCl', conc_M: 0.01, volume_mL: 60 })],
      droppers: [{ id: 'acid', solution: 'HCl', conc_M: 1 }],
      instruments: [
        { id: 'near', kind: 'ph-meter' },
        { id: 'far', kind: 'ph-meter' },
      ],
      actions: [
        { at_s: 0, probe: { meter: 'near', in: 'w', for_s: 6, at_mm: [0, 30] } },
        { at_s: 0, probe: { meter: 'far', in: 'w', for_s: 6, at_mm: [-20, 3] } },
        { at_s: 0.5, drip: { from: 'acid', into: 'w', drops: 2, interval_s: 0.2 } },
      ],
      until_s: 4,
    };
    const run = runOf(file, { particleCapacity: 8000 });
    run.runUntil(4);
    const r = run.report();
    const near = r.instruments.ph_meters.near;
    const far = r.instruments.ph_meters.far;
    expect(near.local_pH!).toBeLessThan(far.local_pH! - 0.5);
    expect(r.containers.w.pH!).toBeLessThan(far.local_pH!);
    expect(r.containers.w.pH!).toBeGreaterThan(near.local_pH! - 1e-9);
  });
});


describe('pH strips, thermometer, balance', () => {
  it('a strip takes the universal indicator colour at the local pH and matches the chart within 1', () => {
    const r = finish({
      containers: [beaker('a', 0, { solution: 'HCl', conc_M: 0.001, volume_mL: 40 }), beaker('b', 120, { solution: 'NH3', conc_M: 0.01, volume_mL: 40 })],
      instruments: [{ id: 'strips', kind: 'ph-strips' }],
      actions: [{ dip: { strip: 'strips', in: 'a' } }, { dip: { strip: 'strips', in: 'b' } }],
    }).report();
    const s = r.instruments.ph_strips.strips;
    expect(s.used).toBe(2);
    expect(s.in).toBe('b');
    expect(Math.abs(s.pH! - r.containers.b.pH!)).toBeLessThan(0.01);
    expect(s.color).toBe(paperColour(s.pH!));
    expect(Math.abs(s.chart_pH! - s.pH!)).toBeLessThanOrEqual(1);
    expect(PAPER_PATH_M).toBeGreaterThan(0);
  });

  it('the thermometer reads 25 °C (no heat model yet)', () => {
    const r = finish({ containers: [beaker('a', 0, { volume_mL: 40 })], instruments: [{ id: 't', kind: 'thermometer' }], actions: [{ probe: { meter: 't', in: 'a', for_s: 2 } }] }).report();
    expect(r.instruments.thermometers.t).toEqual({ in: null, temperature_C: 25 });
  });

  it('the balance reads the glass plus water at 0.99705 g/mL, to 0.01 g', () => {
    const r = finish({ containers: [beaker('e', 0), beaker('w', 120, { volume_mL: 50 }), beaker('s', 240, { solution: 'NaCl', conc_M: 1, volume_mL: 50 })] }).report();
    const glass = glassMass(PRESETS['beaker-100']()) * 1e3;
    // a 100 mL Griffin beaker weighs about 40–60 g
    expect(glass).toBeGreaterThan(30);
    expect(glass).toBeLessThan(70);
    expect(Math.abs(r.containers.e.balance_g - glass)).toBeLessThanOrEqual(0.005 + 1e-9);
    expect(Math.abs(r.containers.w.balance_g - r.containers.e.balance_g - 50 * WATER_DENSITY_25C * 1e-3)).toBeLessThanOrEqual(0.011);
    // 1 M NaCl: 58.44 g/L of salt on top of the water (the model's additive-volume approximation)
    expect(Math.abs(r.containers.s.balance_g - r.containers.w.balance_g - 0.05 * 58.44)).toBeLessThanOrEqual(0.011);
    expect(Math.round(r.containers.w.balance_g * 100)).toBeCloseTo(r.containers.w.balance_g * 100, 6);
  });
});
