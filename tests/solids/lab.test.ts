// Solids in the lab: a stir bar on a running hot plate spins at the plate's speed and
// drives the glass's vortex (ω → 2·c·Ω_bar, c = ½, a = half its length), a floating cube drifts
// round with that vortex; a steep pour carries the ice out while a gentle one keeps it behind the
// lip; the same file gives the same bits twice, and a recorded session replays bit for bit.
import { describe, expect, it } from 'vitest';
import { parseExperimentValue } from '../../src/experiment/index';
import { ActionRecorder } from '../../src/lab/action-log';
import { ExperimentRun } from '../../src/lab/experiment-run';
import { replay } from '../../src/lab/replay';
import * as pm from '../../src/liquid/math/portable';

const glass = (id: string, x: number, y = 0, mL = 150) => ({ id, preset: 'beaker-250', position_mm: [x, y, 0], contents: { volume_mL: mL, solution: 'water' } });

function runFile(file: object, until: number): ExperimentRun {
  const r = new ExperimentRun(parseExperimentValue({ ...file, until_s: until }, 'solids.json'));
  r.runUntil(until);
  return r;
}

describe('the stir bar and the stirrer', () => {
  it('spins at the plate speed and drives the vortex at half of it', () => {
    const rpm = 300;
    const r = runFile(
      {
        containers: [glass('g', 0, 20)],
        hotplates: [{ id: 'plate', position_mm: [0, 20, 0] }],
        solids: [{ id: 'bar', kind: 'stir-bar', size_mm: 25 }],
        actions: [
          { at_s: 0.2, drop_solid: { solid: 'bar', into: 'g' } },
          { at_s: 1.5, stirrer: { plate: 'plate', rpm, for_s: 30 } },
        ],
      },
      8,
    );
    const rep = r.report();
    expect(rep.solids.bar.in).toBe('g');
    expect(rep.solids.bar.spin_rpm).toBeGreaterThan(rpm * 0.97);
    expect(rep.solids.bar.spin_rpm).toBeLessThan(rpm * 1.03);
    const v = rep.containers.g.vortex;
    const target = 2 * 0.5 * ((2 * Math.PI * rpm) / 60);
    expect(v.direction).toBe('ccw');
    expect(v.omega).toBeGreaterThan(target * 0.9);
    expect(v.omega).toBeLessThan(target * 1.01);
    expect(v.a_mm).toBeCloseTo(12.5, 6);
    expect(v.dip_mm).toBeGreaterThan(0);
  });

  it('a glass off the plate is not stirred, and the vortex spins down when the stirrer stops', () => {
    const r = runFile(
      {
        containers: [glass('g', 0, 20), glass('off', 200)],
        hotplates: [{ id: 'plate', position_mm: [0, 20, 0] }],
        solids: [
          { id: 'bar', kind: 'stir-bar', size_mm: 25 },
          { id: 'bar2', kind: 'stir-bar', size_mm: 25 },
        ],
        actions: [
          { at_s: 0.2, drop_solid: { solid: 'bar', into: 'g' } },
          { at_s: 0.2, drop_solid: { solid: 'bar2', into: 'off' } },
          { at_s: 1, stirrer: { plate: 'plate', rpm: 400, for_s: 4 } },
        ],
      },
      5,
    );
    const on = r.report().containers.g.vortex.omega;
    expect(r.report().containers.off.vortex.omega).toBe(0);
    expect(r.report().solids.bar2.spin_rpm).toBe(0);
    r.runUntil(20);
    expect(r.report().containers.g.vortex.omega).toBeLessThan(0.5 * on);
  });

  it('a floating ice cube drifts round with the vortex', () => {
    const r = runFile(
      {
        containers: [glass('g', 0, 20)],
        hotplates: [{ id: 'plate', position_mm: [0, 20, 0] }],
        solids: [
          { id: 'bar', kind: 'stir-bar', size_mm: 30 },
          { id: 'ice', kind: 'ice', size_mm: 12, position_mm: [18, 62, 0] },
        ],
        actions: [
          { at_s: 0, drop_solid: { solid: 'bar', into: 'g' } },
          { at_s: 1, stirrer: { plate: 'plate', rpm: 600, for_s: 60 } },
        ],
      },
      4,
    );
    const angle = () => {
      const p = r.report().solids.ice.position_mm;
      return pm.atan2(-p[2], p[0]);
    };
    let turned = 0;
    let prev = angle();
    for (let t = 4.5; t <= 12; t += 0.5) {
      r.runUntil(t);
      let d = angle() - prev;
      if (d > Math.PI) d -= 2 * Math.PI;
      if (d < -Math.PI) d += 2 * Math.PI;
      turned += d;
      prev = angle();
    }
    expect(r.report().solids.ice.in).toBe('g');
    // counter-clockwise seen from above (the vortex's direction), by more than a quarter turn
    expect(turned).toBeGreaterThan(Math.PI / 2);
  });
});

describe('pouring with ice in the glass', () => {
  const file = (tilt: number) => ({
    containers: [glass('from', 0, 0, 180), { id: 'to', preset: 'beaker-600', position_mm: [150, 0, 0] }],
    solids: [{ id: 'ice', kind: 'ice', size_mm: 16 }],
    actions: [
      { at_s: 0, drop_solid: { solid: 'ice', into: 'from' } },
      { at_s: 3, pour: { from: 'from', into: 'to', tilt_deg: tilt, for_s: 6 } },
    ],
  });

  it('a steep pour carries it out with the stream', () => {
    const r = runFile(file(135), 16);
    expect(r.report().solids.ice.in).not.toBe('from');
  });

  it('a gentle pour leaves it behind against the lip', () => {
    const r = runFile(file(70), 16);
    expect(r.report().solids.ice.in).toBe('from');
    expect(r.report().containers.to.volume_mL).toBeGreaterThan(1);
  });
});

describe('determinism', () => {
  const ex = {
    containers: [glass('g', 0, 20)],
    hotplates: [{ id: 'plate', position_mm: [0, 20, 0] }],
    solids: [
      { id: 'ice1', kind: 'ice', size_mm: 18 },
      { id: 'ice2', kind: 'ice', size_mm: 14 },
      { id: 'chip', kind: 'marble', size_mm: 6 },
      { id: 'bar', kind: 'stir-bar', size_mm: 25 },
    ],
    actions: [
      { at_s: 0.1, drop_solid: { solid: 'bar', into: 'g' } },
      { at_s: 0.5, drop_solid: { solid: 'ice1', into: 'g' } },
      { at_s: 1.0, drop_solid: { solid: 'ice2', into: 'g' } },
      { at_s: 1.5, drop_solid: { solid: 'chip', into: 'g' } },
      { at_s: 2, stirrer: { plate: 'plate', rpm: 500, for_s: 3 } },
    ],
  };

  it('the same file gives the same bits twice', () => {
    const a = runFile(ex, 6).report();
    const b = runFile(ex, 6).report();
    expect(JSON.stringify({ ...b.solids, t: b.totals })).toBe(JSON.stringify({ ...a.solids, t: a.totals }));
  });

  it('a recorded run replays bit for bit, solids and stirrer included', () => {
    const r = new ExperimentRun(parseExperimentValue({ ...ex, until_s: 6 }, 'solids.json'));
    const rec = new ActionRecorder(r.model, 1, 'manual');
    r.runUntil(6);
    const log = rec.data();
    const kinds = new Set(log.frames.flatMap((f) => (f.slice(1) as number[][]).map((op) => op[0])));
    expect(kinds.has(20)).toBe(true);
    expect(kinds.has(22)).toBe(true);
    const fresh = new ExperimentRun(parseExperimentValue({ ...ex, until_s: 6 }, 'solids.json')).model;
    fresh.drive(null);
    const res = replay(log, { model: fresh });
    expect(res.mismatches).toEqual([]);
    expect(res.bitIdentical).toBe(true);
    expect(JSON.stringify(res.model.report().solids)).toBe(JSON.stringify(r.report().solids));
  });
});
