// The instruments by keyboard (the pH meter, strips and thermometer;
// src/input/instrument-keys.ts) on the real lab model: P puts the probe into the focused glass,
// K calibrates it against that standard buffer (after the ~2 s response has settled), a second
// buffer gives the second point, M says the display the model's report shows, U dips a strip and
// says the chart pH the report gives, G puts the thermometer in; pressing P on the glass the
// probe is in puts it back. The words said are compared with the model's own report.

import { describe, expect, it } from 'vitest';
import { parseExperimentValue } from '../../src/experiment/index';
import { InstrumentKeys } from '../../src/input/instrument-keys';
import { experimentModel } from '../../src/lab/experiment-run';

function bench() {
  const file = {
    containers: [
      { id: 'b7', preset: 'beaker-100', position_mm: [-180, 0, 0], contents: { solution: 'buffer-6.86', volume_mL: 50 } },
      { id: 'b4', preset: 'beaker-100', position_mm: [-90, 0, 0], contents: { solution: 'buffer-4.01', volume_mL: 50 } },
      { id: 'vinegar', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'CH3COOH', conc_M: 0.1, volume_mL: 50 } },
      { id: 'empty', preset: 'beaker-100', position_mm: [90, 0, 0] },
    ],
    instruments: [
      { id: 'meter', kind: 'ph-meter', seed: 3 },
      { id: 'strips', kind: 'ph-strips' },
      { id: 'thermo', kind: 'thermometer' },
    ],
    actions: [{ at_s: 0, wait: { for_s: 1 } }],
  };
  const model = experimentModel(parseExperimentValue(file, 'keys.json'));
  const said: string[] = [];
  const inst = model.instruments;
  const buffers: Record<string, number> = { b7: 6.86, b4: 4.01 };
  const keys = new InstrumentKeys({
    meter: () => 'meter',
    thermometer: () => 'thermo',
    strips: () => 'strips',
    probeIn: (id) => (inst.meters.get(id) ?? inst.thermometers.get(id))?.in ?? null,
    setProbe: (id, g) => model.setProbe(id, g),
    bufferOf: (g) => (g && g in buffers ? buffers[g] : null),
    calibrate: (id, b) => model.calibrateMeter(id, b),
    dip: (id, g) => model.dip(id, g),
    meterReading: (id) => {
      const m = model.report().instruments.ph_meters[id];
      return { pH: m.pH, calibrated: m.calibrated };
    },
    temperature: (id) => model.report().instruments.thermometers[id].temperature_C,
    strip: (id) => ({ colour: model.report().instruments.ph_strips[id].color, chart_pH: model.report().instruments.ph_strips[id].chart_pH }),
    say: (text) => said.push(text),
    // the model is in this thread and has taken each input at once
    settled: () => Promise.resolve(),
    t: (key, v) => `${key}${v ? JSON.stringify(v) : ''}`,
    nameOf: (id) => id,
    isGlass: (id) => model.world.hasContainer(id),
  });
  const press = (focused: string, key: string) => keys.key(focused, { key, ctrlKey: false, altKey: false, metaKey: false, repeat: false });
  const wait = (s: number) => model.runUntil(model.time + s);
  return { model, said, press, wait };
}

describe('instrument keys', () => {
  it('calibrate at two buffers, read the vinegar, dip a strip, and the thermometer, by keys alone', async () => {
    // K and U speak once the model has taken the input (settled()): after a microtask here
    const spoken = () => new Promise((r) => setTimeout(r, 0));
    const { model, said, press, wait } = bench();
    expect(press('b7', 'p')).toBe(true);
    expect(model.report().instruments.ph_meters.meter.in).toBe('b7');
    wait(15);
    expect(press('b7', 'k')).toBe(true);
    expect(model.report().instruments.ph_meters.meter.calibrated).toBe(1);
    await spoken();
    expect(said.at(-1)).toContain('a11y.calibrated');
    press('b4', 'p');
    wait(15);
    press('b4', 'k');
    expect(model.report().instruments.ph_meters.meter.calibrated).toBe(2);
    press('vinegar', 'p');
    wait(15);
    press('vinegar', 'm');
    const m = model.report().instruments.ph_meters.meter;
    expect(said.at(-1)).toContain(`"pH":"${m.pH.toFixed(2)}"`);
    expect(said.at(-1)).toContain('"n":2');
    // the calibrated display reads the vinegar's own pH (0.1 M acetic acid: 2.88) within 0.05
    expect(Math.abs(m.pH - (m.local_pH ?? Number.NaN))).toBeLessThan(0.05);
    // K in a glass that is no standard buffer: refused, nothing changes
    press('vinegar', 'k');
    expect(said.at(-1)).toBe('a11y.notInBuffer');
    expect(model.report().instruments.ph_meters.meter.calibrated).toBe(2);
    // P again on the glass it is in: back to its holder
    press('vinegar', 'p');
    expect(model.report().instruments.ph_meters.meter.in).toBe(null);
    expect(said.at(-1)).toContain('a11y.probeBack');
    // a strip in the vinegar: the chart pH the report gives
    press('vinegar', 'u');
    await spoken();
    const s = model.report().instruments.ph_strips.strips;
    expect(s.in).toBe('vinegar');
    expect(said.at(-1)).toContain(`"pH":${s.chart_pH}`);
    expect(s.chart_pH).toBeGreaterThanOrEqual(2);
    expect(s.chart_pH).toBeLessThanOrEqual(4);
    // an empty glass takes no strip
    press('empty', 'u');
    expect(said.at(-1)).toContain('a11y.stripRefused');
    // the thermometer
    press('b7', 'g');
    wait(5);
    press('b7', 'm');
    expect(model.report().instruments.thermometers.thermo.in).toBe('b7');
    expect(said.at(-1)).toContain(`"c":"${model.report().instruments.thermometers.thermo.temperature_C.toFixed(1)}"`);
  });

  it('other keys and modified keys are left to the rest of the keyboard', () => {
    const { press, said } = bench();
    expect(press('b7', 'o')).toBe(false);
    expect(press('b7', 'Enter')).toBe(false);
    expect(said).toEqual([]);
  });
});
