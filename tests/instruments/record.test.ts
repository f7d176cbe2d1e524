// The instruments' inputs are logged and replay bit for bit (action-log ops 9–11), and a
// snapshot keeps a probe's glass and tip, the electrode, its calibration and the last strip, so
// a restored lab goes on as the original — to round-off: the local pH solve is
// warm-started from the previous one, which a snapshot does not keep (a restore's replay, op 6,
// is still bit for bit, since it restores the same way).
import { describe, expect, it } from 'vitest';
import { ActionRecorder } from '../../src/lab/action-log';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import { replay } from '../../src/lab/replay';

function session() {
  const model = benchModel(freeBench());
  const rec = new ActionRecorder(model, 5, 'desktop');
  expect(model.setProbe('ph-meter', 'beaker-250', 0.01, 0.01)).toBe(true);
  expect(model.setProbe('thermometer', 'flask')).toBe(true);
  for (let f = 0; f < 60; f++) model.advance(1 / 12);
  expect(model.calibrateMeter('ph-meter', 4.01)).toBe(true);
  expect(model.dip('ph-strips', 'flask')).toBe(true);
  expect(model.setProbe('ph-meter', 'cylinder')).toBe(true);
  for (let f = 0; f < 40; f++) model.advance(1 / 12);
  expect(model.calibrateMeter('ph-meter', 7)).toBe(true);
  expect(model.setProbe('ph-meter', null)).toBe(true);
  for (let f = 0; f < 5; f++) model.advance(1 / 12);
  return { model, rec };
}

describe('instruments in the action log and snapshots', () => {
  it('refuses bad input: unknown instrument or glass, a non-finite tip, a pH outside 0..14, an empty glass for a strip', () => {
    const m = benchModel(freeBench());
    expect(m.setProbe('nope', 'flask')).toBe(false);
    expect(m.setProbe('ph-meter', 'nope')).toBe(false);
    expect(m.setProbe('ph-meter', 'flask', Number.NaN, 0)).toBe(false);
    expect(m.calibrateMeter('ph-meter', 15)).toBe(false);
    expect(m.calibrateMeter('thermometer', 7)).toBe(false);
    expect(m.dip('ph-strips', 'waste')).toBe(false);
    expect(m.dip('ph-meter', 'flask')).toBe(false);
  });

  it('replays a session of probes, calibrations and a dip bit for bit', async () => {
    const { model, rec } = session();
    await Promise.resolve();
    const log = rec.data();
    const ops = log.frames.flatMap((f) => f.slice(1) as number[][]).map((o) => o[0]);
    expect(ops).toEqual(expect.arrayContaining([9, 10, 11]));
    const r = replay(JSON.parse(JSON.stringify(log)));
    expect(r.mismatches).toEqual([]);
    expect(r.bitIdentical).toBe(true);
    expect(r.model.report().instruments).toEqual(model.report().instruments);
    const m = model.report().instruments.ph_meters['ph-meter'];
    expect(m.calibrated).toBe(2);
    expect(m.in).toBeNull();
  });

  it('a snapshot restores the instruments and the lab goes on the same', () => {
    const a = benchModel(freeBench());
    a.setProbe('ph-meter', 'flask', 0, 0.01);
    for (let i = 0; i < 200; i++) a.step();
    a.calibrateMeter('ph-meter', 2.5);
    a.dip('ph-strips', 'beaker-250');
    const snap = JSON.parse(JSON.stringify(a.snapshot()));
    const b = benchModel(freeBench());
    b.restore(snap);
    expect(b.report().instruments).toEqual(a.report().instruments);
    for (let i = 0; i < 120; i++) {
      a.step();
      b.step();
    }
    const ma = a.instruments.meters.get('ph-meter')!;
    const mb = b.instruments.meters.get('ph-meter')!;
    expect(Math.abs(mb.electrode - ma.electrode)).toBeLessThan(1e-9);
    expect(mb.points).toEqual(ma.points);
    expect(b.report().instruments).toEqual(a.report().instruments);
    a.reset();
    expect(a.report().instruments.ph_meters['ph-meter'].calibrated).toBe(0);
    expect(a.report().instruments.ph_strips['ph-strips'].pH).toBeNull();
  });
});
