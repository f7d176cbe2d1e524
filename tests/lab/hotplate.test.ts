// The hot plate and golden rain (src/lab/hotplate.ts, src/lab/heat.ts) through the
// LabModel and the experiment file: a glass standing on a plate heats, one beside it does not;
// PbI2 dissolves on heating and comes back on cooling, with the lead left dissolved at 60 °C on
// the way down as PHREEQC computes it (tests/fixtures/chem/phreeqc-temperature.json); the
// thermometer follows the liquid with its lag; the heat channel stays conserved with the plate's
// and the room's exchange counted; the setting is an input (logged as op 14, replayed bit for bit, snapshotted).
import { describe, expect, it } from 'vitest';
import fixture from '../fixtures/chem/phreeqc-temperature.json';
import { SYSTEM } from '../../src/chem/index';
import { BOILING_C } from '../../src/lab/heat';
import { THERMOMETER_TAU_LIQUID_S } from '../../src/lab/instruments/thermometer';
import { ActionRecorder } from '../../src/lab/action-log';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import { HOTPLATE } from '../../src/lab/layout';
import { parseActionLog, replay } from '../../src/lab/replay';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { runOf } from './helpers';

const [pb, ki] = fixture.pbi2.mix;

function goldenRain(until: number, extra: unknown[] = []) {
  return runOf({
    title: 'golden rain',
    until_s: until,
    hotplates: [{ id: 'plate', position_mm: [0, 0, 0] }],
    containers: [
      { id: 'hot', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { mix: [pb, ki].map((m) => ({ solution: m.solution, conc_M: m.conc_M, volume_mL: m.volume_mL })) } },
      { id: 'cold', preset: 'beaker-100', position_mm: [200, 0, 0], contents: { solution: 'water', volume_mL: 20 } },
    ],
    instruments: [{ id: 'thermo', kind: 'thermometer' }],
    actions: [{ at_s: 0, hotplate: { plate: 'plate', set_C: 250, for_s: 240 } }, { at_s: 0.5, probe: { meter: 'thermo', in: 'hot', for_s: until - 1 } }, ...extra],
  });
}

describe('hot plate', () => {
  it('golden rain: PbI2 dissolves on the plate and comes back as it cools, as PHREEQC says at 60 °C', () => {
    const run = goldenRain(700);
    const solid = () => run.report().containers.hot.solids_mg.PbI2 ?? 0;
    const cold0 = solid();
    expect(cold0).toBeGreaterThan(30); // 0.2 mmol PbI2 = 92 mg, most of it solid at 25 °C
    run.runUntil(200);
    let r = run.report();
    expect(r.containers.hot.temperature_C as number).toBeGreaterThan(85);
    expect(r.containers.hot.temperature_C as number).toBeLessThanOrEqual(BOILING_C);
    expect(solid()).toBe(0);
    expect(r.containers.cold.temperature_C).toBeCloseTo(25, 1); // beside the plate: nothing
    expect(r.hotplates.plate.under).toEqual(['hot']);
    // the plate goes off at 240 s; cool until the liquid passes 60 °C
    let t = 240;
    while ((run.report().containers.hot.temperature_C as number) > 60 && t < 700) run.runUntil((t += 1));
    r = run.report();
    expect(t).toBeLessThan(700);
    const T = r.containers.hot.temperature_C as number;
    const want = fixture.pbi2.cases.find((c) => c.temperature_C === 60)!;
    const pbTotal = (pb.conc_M * pb.volume_mL) / (pb.volume_mL + ki.volume_mL);
    const dissolved = pbTotal - ((r.containers.hot.solids_mg.PbI2 ?? 0) / 1e3 / SYSTEM.solidMolarMass[SYSTEM.solidIndex.get('PbI2')!]) / (r.containers.hot.volume_mL * 1e-3);
    expect(T).toBeGreaterThan(59.5);
    expect(Math.abs(dissolved / want.Pb_dissolved_M - 1)).toBeLessThan(0.15);
    // the thermometer lags the cooling liquid by about its time constant × the cooling rate
    expect(Math.abs(r.instruments.thermometers.thermo.temperature_C - T)).toBeLessThan(2);
    expect(r.instruments.thermometers.thermo.temperature_C).toBeGreaterThanOrEqual(T - 0.1);
    // heat: every joule the plate gave or the room took is counted
    const heat = run.model.chemistry.heat!;
    const drift = new Float64Array(run.world.tracers);
    run.world.tracerDrift(drift);
    expect(Math.abs(drift[heat.index])).toBeLessThan(1e-5);
  }, 120_000);

  it('a probe thermometer follows a step with its first-order lag', () => {
    const run = runOf({
      title: 'lag',
      until_s: 30,
      containers: [{ id: 'w', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'water', volume_mL: 50 } }],
      instruments: [{ id: 'thermo', kind: 'thermometer' }],
      actions: [{ at_s: 0, probe: { meter: 'thermo', in: 'w', for_s: 20 } }],
    });
    run.model.chemistry.container('w').heat!.addHeat(4.18e6 * 50e-6 * 20); // +20 K at once
    run.runUntil(THERMOMETER_TAU_LIQUID_S);
    const read = run.report().instruments.thermometers.thermo.temperature_C;
    const T = run.report().containers.w.temperature_C as number;
    expect(Math.abs(read - (25 + (T - 25) * (1 - Math.exp(-1))))).toBeLessThan(0.15);
  }, 60_000);

  it('the setting is a logged input: setHotplate refuses unknown plates and non-finite settings, clamps the range', () => {
    const run = goldenRain(5);
    const m = run.model;
    expect(m.setHotplate('stove', 100)).toBe(false);
    expect(m.setHotplate('plate', Number.NaN)).toBe(false);
    expect(m.setHotplate('plate', 1e6)).toBe(true);
    expect(run.report().hotplates.plate.set_C).toBe(350);
    expect(m.setHotplate('plate', null)).toBe(true);
    expect(run.report().hotplates.plate.set_C).toBe('off');
    const snap = m.snapshot();
    m.setHotplate('plate', 120);
    m.restore(snap);
    expect(run.report().hotplates.plate.set_C).toBe('off');
  });
});

describe('hot plate in an action log', () => {
  it('the setting is recorded (op 14) and a replay heats the glass on the plate to the same bits', () => {
    const model = benchModel(freeBench());
    const rec = new ActionRecorder(model, 3, 'desktop');
    // the 100 mL beaker set down on the free bench's plate, the plate switched on
    model.setPose('beaker-100', new Vec3(...HOTPLATE.position), new Quat());
    model.setHotplate(HOTPLATE.id, 300);
    for (let f = 0; f < 90; f++) model.advance(1 / 12);
    const T = model.report().containers['beaker-100'].temperature_C as number;
    expect(model.report().hotplates[HOTPLATE.id].under).toEqual(['beaker-100']);
    expect(T).toBeGreaterThan(25.2);
    const log = rec.data();
    expect(log.frames.some((fr) => fr.slice(1).some((op) => Array.isArray(op) && op[0] === 14 && op[2] === 300))).toBe(true);
    const r = replay(parseActionLog(JSON.stringify(log)));
    expect(r.violation).toBeNull();
    expect(r.bitIdentical).toBe(true);
    expect(r.model.report().containers['beaker-100'].temperature_C).toBe(T);
  }, 120_000);
});
