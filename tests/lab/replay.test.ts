// The action log replays headless bit for bit: a session recorded through the
// lab model's own recorder API (poses, drops, squeezes, the tap, a reset) gives the same totals
// and step count when replayed; a log that breaks an invariant is reported at the entry that
// broke it; a version-1 log (written before the model owned recording) still replays.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ActionRecorder } from '../../src/lab/action-log';
import { checkWorld } from '../../src/lab/assertions';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import { parseActionLog, replay } from '../../src/lab/replay';
import { Quat, tiltQuat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

function session(opts: { reset?: boolean } = {}) {
  const model = benchModel(freeBench());
  const rec = new ActionRecorder(model, 3, 'desktop');
  const b = model.world.container('beaker-250');
  const p = b.position.clone();
  const q = new Quat();
  const tip = new Vec3(0.02, 0.2, 0.08);
  for (let f = 0; f < 120; f++) {
    if (opts.reset && f === 100) model.reset();
    if (opts.reset && f >= 100) {
      model.advance(1 / 12);
      continue;
    }
    p.x += 0.001;
    p.y = Math.min(0.12, p.y + 0.004);
    tiltQuat(Math.min(1.6, f * 0.02), 0, 0, q);
    model.setPose('beaker-250', p, q);
    model.setPose('dropper-naoh', tip, new Quat());
    if (f % 20 === 0) model.drop('dropper-naoh');
    if (f === 30) model.setTap(true);
    if (f === 90) model.setTap(false);
    if (f === 40) model.setSqueezing('wash-bottle', true);
    if (f === 50) model.setSqueezing('wash-bottle', false);
    model.advance(1 / 12);
  }
  return { model, rec };
}

describe('action log replay', () => {
  it('reproduces a recorded session bit for bit, drops and squirts included', () => {
    const { model, rec } = session();
    expect(checkWorld(model.world)).toBeNull();
    expect(model.world.totals().sourced).toBeGreaterThan(1e-6); // drops, the wash bottle and the tap all ran
    const log = parseActionLog(JSON.stringify(rec.data()));
    expect(log.frames.length).toBeGreaterThan(100);
    const r = replay(log);
    expect(r.violation).toBeNull();
    expect(r.compared).toBe(true);
    expect(r.mismatches).toEqual([]);
    expect(r.bitIdentical).toBe(true);
    expect(r.steps).toBe(model.steps);
    for (const c of model.world.containers) expect(r.model.world.container(c.id).volume).toBe(c.volume);
  });

  it('replays a reset where it happened', () => {
    const { model, rec } = session({ reset: true });
    const r = replay(parseActionLog(JSON.stringify(rec.data())));
    expect(r.bitIdentical).toBe(true);
    // after the reset the beaker stands upright where it started, holding its 150 mL again
    expect(model.world.container('beaker-250').volume).toBeCloseTo(150e-6, 12);
    expect(r.model.world.container('beaker-250').volume).toBe(model.world.container('beaker-250').volume);
  });

  it('reports the entry where an invariant breaks', () => {
    const { model, rec } = session();
    const log = rec.data();
    // a litre released into the 100 mL beaker: it cannot hold it
    log.frames[10].push([1, 0.02, 0.2, 0.08, 0, -0.3, 0, 1e-3, ...new Array(model.world.tracers).fill(0)]);
    const r = replay(parseActionLog(JSON.stringify(log)));
    expect(r.violation?.invariant).toBe('capacity');
    expect(r.violation!.frame).toBeGreaterThanOrEqual(10);
    expect(r.mismatches.length).toBeGreaterThan(0);
  });

  it('still replays a version-1 log recorded before the model owned recording', () => {
    const text = readFileSync(new URL('../fixtures/action-logs/v1-desktop-pour.json', import.meta.url), 'utf8');
    const log = parseActionLog(text);
    expect(log.version).toBe(1);
    const r = replay(log);
    expect(r.violation).toBeNull();
    // 120 frames of 1/12 s at 1/120 s steps, as recorded
    expect(r.steps).toBe(log.frames.reduce((n, f) => n + f[0], 0));
    expect(r.steps).toBe(1200);
    // its pour left the 250 mL beaker and its drops arrived: the liquid moved as it did then
    const t = r.model.world.totals();
    expect(t.sourced).toBeGreaterThan(0);
    expect(Math.abs(t.drift)).toBeLessThan(1e-12);
    // recorded with liquid model 1: replayed and checked, its totals not compared with today's physics
    expect(r.compared).toBe(false);
  });

  it.each([
    ['{', 'not JSON'],
    ['{"format":"x"}', 'format'],
    ['{"format":"meniscus-action-log","version":2,"bench":"lab-default","seed":1,"mode":"desktop","objects":[],"frames":[[-1]]}', 'frames.0.0'],
    ['{"format":"meniscus-action-log","version":2,"bench":"lab-default","seed":1,"mode":"desktop","objects":[],"frames":[[1,[99]]]}', 'frames.0: unknown op 99'],
    ['{"format":"meniscus-action-log","version":2,"bench":"lab-default","seed":1,"mode":"desktop","objects":[],"frames":[[1,[3,4]]]}', 'object index 4'],
    ['{"format":"meniscus-action-log","version":3,"bench":"lab-default","seed":1,"mode":"desktop","objects":[],"frames":[]}', 'version'],
  ])('rejects a malformed log %s naming the field', (text, field) => {
    expect(() => replay(parseActionLog(text))).toThrow(field);
  });
});
