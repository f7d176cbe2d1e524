// A new kind of apparatus comes from its own folder and a registry line, and nothing else: the
// stopwatches of tests/fixtures/apparatus/stopwatch, added to the default kinds at construction,
// take their op through the model's one door, count the steps they run in, are logged and
// replayed, saved and restored, reset with the bench, and have their section of the report —
// with lab-model.ts knowing nothing of them. The expected times are counted here, step by step.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ActionRecorder } from '../../src/lab/action-log';
import { DEFAULT_KINDS } from '../../src/lab/apparatus/registry';
import { LabModel, type LabModelSpec } from '../../src/lab/lab-model';
import { parseActionLog, replay } from '../../src/lab/replay';
import { PRESETS } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { type StopwatchReport, stopwatches } from '../fixtures/apparatus/stopwatch/index';

const spec = (): LabModelSpec => ({
  bench: 'timing',
  containers: [{ id: 'beaker', shape: PRESETS['beaker-250'](), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 50e-6, parts: [{ solution: 'water', concM: null, volume: 50e-6 }], color: null }],
  droppers: [{ id: 'dropper', solution: 'HCl', concM: 0.1, color: null, position: new Vec3(0, 0.15, 0) }],
  rods: [],
  faucet: { position: new Vec3(-0.3, 0.35, 0.2), flow: 0 },
  water: true,
  particleCapacity: 4000,
});

const build = () => new LabModel(spec(), { kinds: [...DEFAULT_KINDS, [stopwatches(['watch']), ['after-world']]] });
const watch = (m: LabModel) => (m.report() as unknown as { stopwatches: Record<string, StopwatchReport> }).stopwatches.watch;

describe('a kind of apparatus added from a folder and a registry line', () => {
  it('takes its op, steps, logs, replays, saves, restores, resets and reports', () => {
    const m = build();
    const rec = new ActionRecorder(m, null, 'manual');
    expect(watch(m)).toEqual({ running: false, elapsed_s: 0 });
    expect(m.apply({ op: 'stopwatch', watch: 'no-such-watch', action: 'start' })).toBe(false);
    expect(m.apply({ op: 'stopwatch', watch: 'watch', action: 'lap' })).toBe(false);

    expect(m.apply({ op: 'stopwatch', watch: 'watch', action: 'start' })).toBe(true);
    m.drop('dropper');
    let running = 0;
    for (let i = 0; i < 30; i++, running++) m.step();
    expect(watch(m)).toEqual({ running: true, elapsed_s: 30 * m.dt });
    const saved = structuredClone(m.snapshot());
    expect((saved as unknown as { stopwatches: unknown }).stopwatches).toEqual({ watch: { running: true, steps: 30 } });

    m.apply({ op: 'stopwatch', watch: 'watch', action: 'stop' });
    for (let i = 0; i < 12; i++) m.step();
    expect(watch(m).elapsed_s).toBe(running * m.dt);
    m.apply({ op: 'stopwatch', watch: 'watch', action: 'start' });
    for (let i = 0; i < 8; i++, running++) m.step();
    expect(watch(m).elapsed_s).toBe(running * m.dt);

    // the log holds the kind's op under its own record code, and a replay on a bench of the same kinds gives the same report
    const log = parseActionLog(JSON.stringify(rec.data()));
    expect(log.frames.flatMap(([, ...ops]) => ops).filter((o) => o[0] === 100)).toEqual([
      [100, 0, 0],
      [100, 0, 1],
      [100, 0, 0],
    ]);
    const r = replay(log, { model: build() });
    expect(r.bitIdentical).toBe(true);
    expect(watch(r.model)).toEqual(watch(m));
    expect(r.model.report().containers.beaker.volume_mL).toBe(m.report().containers.beaker.volume_mL);

    // restore puts the watch back where it was saved; it runs on from there
    m.restore(saved);
    expect(watch(m)).toEqual({ running: true, elapsed_s: 30 * m.dt });
    m.step();
    expect(watch(m).elapsed_s).toBe(31 * m.dt);

    // reset is restore(the bench as built): the watch stopped at zero
    m.reset();
    expect(watch(m)).toEqual({ running: false, elapsed_s: 0 });
    m.step();
    expect(watch(m).elapsed_s).toBe(0);

    // a log with the kind's op does not replay on a bench without the kind
    expect(() => replay(log, { model: new LabModel(spec()) })).toThrow(/frames\.0: unknown op 100/);
  });

  it('refuses a kind whose step its registry line does not place, an op or a log code that is taken, an op it cannot log', () => {
    expect(() => new LabModel(spec(), { kinds: [...DEFAULT_KINDS, [stopwatches(['watch'])]] })).toThrow(/after-world/);
    const clash = { ...stopwatches(['w']), name: 'clash', codecs: [{ ...stopwatches(['w']).codecs![0], code: 7 }] };
    expect(() => new LabModel(spec(), { kinds: [...DEFAULT_KINDS, [stopwatches(['watch']), ['after-world']], [clash, ['after-world']]] })).toThrow(/op stopwatch is taken/);
    expect(() => new LabModel(spec(), { kinds: [...DEFAULT_KINDS, [clash, ['after-world']]] })).toThrow(/log code 7 is taken/);
    expect(() => new LabModel(spec(), { kinds: [...DEFAULT_KINDS, [{ ...stopwatches(['w']), codecs: [] }, ['after-world']]] })).toThrow(/op stopwatch has no log record/);
  });

  it('needs no line in lab-model.ts', () => {
    const src = readFileSync(new URL('../../src/lab/lab-model.ts', import.meta.url), 'utf8');
    expect(src).not.toMatch(/stopwatch/i);
  });
});
