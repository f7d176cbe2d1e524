// Films, puddles and the towel replay bit for bit (docs/model.md "Beyond the paper:
// films, dribbling and puddles"): a recorded session on the free bench — the 250 mL beaker tipped
// slowly out over the bench (dribbling down its outside), then steeply (a puddle), the towel
// pressed on the puddle and dropped into the sink — replays headless to the same bits: the
// totals with the spill split, every film and puddle cell, the towel; the lab's invariants hold.
import { describe, expect, it } from 'vitest';
import { ActionRecorder } from '../../src/lab/action-log';
import { checkWorld } from '../../src/lab/assertions';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import { parseActionLog, replay } from '../../src/lab/replay';
import { Quat, tiltQuat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

describe('films and puddles in the action log', () => {
  it('a dribbling pour, a puddle and a wipe replay bit for bit', () => {
    const model = benchModel(freeBench());
    const rec = new ActionRecorder(model, 5, 'desktop');
    const p = new Vec3(-0.2, 0.12, -0.1);
    const q = new Quat();
    for (let f = 0; f < 190; f++) {
      // 0–80: tipped slowly to 50°; 80–110 steeply to 120°; then upright and set down at home
      const tilt = f < 80 ? (f / 80) * 0.87 : f < 110 ? 0.87 + ((f - 80) / 30) * 1.23 : 0;
      tiltQuat(tilt, 0, 0, q);
      if (f < 120) model.setPose('beaker-250', p, q);
      else if (f === 120) model.setPose('beaker-250', new Vec3(-0.16, 0, 0.06), new Quat());
      if (f === 140) model.setPose('towel', new Vec3(-0.12, 0.003, -0.1), new Quat());
      if (f === 170) model.setPose('towel', new Vec3(0.75, 0.02, 0), new Quat());
      model.advance(1 / 12);
    }
    const w = model.world;
    expect(checkWorld(w)).toBeNull();
    const t = w.totals();
    expect(w.wet.towels[0].soaked).toBeGreaterThan(1e-6);
    expect(t.inSink).toBeGreaterThan(0);
    expect(Math.abs(t.onBench + t.onFloor + t.inSink - t.spilled)).toBeLessThan(1e-15);
    const r = replay(parseActionLog(JSON.stringify(rec.data())));
    expect(r.violation).toBeNull();
    expect(r.mismatches).toEqual([]);
    expect(r.bitIdentical).toBe(true);
    const w2 = r.model.world;
    expect(Array.from(w2.wet.puddle.vol)).toEqual(Array.from(w.wet.puddle.vol));
    expect(Array.from(w2.wet.puddle.tracer)).toEqual(Array.from(w.wet.puddle.tracer));
    w.wet.films.forEach((f, i) => {
      expect(Array.from(w2.wet.films[i].vol)).toEqual(Array.from(f.vol));
    });
    expect(w2.wet.towels[0].wrung).toBe(w.wet.towels[0].wrung);
  });
});
