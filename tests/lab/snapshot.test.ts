// Saving and restoring a lab: after a reload the liquid, the colours' totals, the chemistry
// and the accounting are exactly what they were; a damaged save is refused with the field named.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseExperiment } from '../../src/experiment/index';
import { ExperimentRun } from '../../src/lab/experiment-run';
import { restoreLab, SnapshotError, snapshotLab } from '../../src/lab/lab-snapshot';

const file = 'examples/pour-coloured-water.json';
const fresh = () => new ExperimentRun(parseExperiment(readFileSync(file, 'utf8'), file));

describe('lab snapshot', () => {
  it('restores volumes, tracers, particles in flight and the accounting after a JSON round trip', () => {
    const a = fresh();
    a.runUntil(2.6); // mid-pour: particles in the air
    expect(a.world.particles.count).toBeGreaterThan(0);
    const saved = JSON.parse(JSON.stringify(snapshotLab(a.world, 'pour')));
    const b = fresh();
    restoreLab(b.world, b.chemistry, 'pour', saved);
    const ra = a.report();
    const rb = b.report();
    for (const id of ['A', 'B']) {
      expect(rb.containers[id].volume_mL).toBe(ra.containers[id].volume_mL);
      expect(rb.containers[id].color).toBe(ra.containers[id].color);
      expect(rb.containers[id].pH).toBe(ra.containers[id].pH);
      expect(Array.from(b.world.container(id).tracer)).toEqual(Array.from(a.world.container(id).tracer));
    }
    expect(b.world.particles.count).toBe(a.world.particles.count);
    expect(rb.totals).toEqual(ra.totals);
    // and it keeps running, conserving
    for (let i = 0; i < 240; i++) b.world.step();
    const t = b.world.totals();
    expect(Math.abs(t.drift)).toBeLessThan(1e-9 * t.initial);
    expect(b.world.nanCount()).toBe(0);
  });

  it('refuses a damaged or foreign save, naming the field, and leaves the lab untouched', () => {
    const a = fresh();
    a.runUntil(1);
    const good = JSON.parse(JSON.stringify(snapshotLab(a.world, 'pour')));
    const cases: [unknown, RegExp][] = [
      [null, /\(root\)/],
      [{ ...good, kind: 'other' }, /^kind/],
      [{ ...good, bench: 'titration' }, /^bench/],
      [{ ...good, world: { ...good.world, version: 99 } }, /world\.version/],
      [{ ...good, world: { ...good.world, containers: [{ ...good.world.containers[0], volume: -1 }] } }, /world\.containers\.0\.volume/],
      [{ ...good, world: { ...good.world, containers: [{ ...good.world.containers[0], id: 'Z' }] } }, /world\.containers\.0\.id/],
      [{ ...good, world: { ...good.world, containers: [{ ...good.world.containers[0], tracer: [1] }] } }, /world\.containers\.0\.tracer/],
      [{ ...good, world: { ...good.world, particles: { count: 3, state: [], tracer: [] } } }, /world\.particles/],
      [{ ...good, world: { ...good.world, time: 'soon' } }, /world\.time/],
    ];
    const b = fresh();
    const before = JSON.stringify(b.report().totals);
    for (const [raw, path] of cases) {
      let err: unknown = null;
      try {
        restoreLab(b.world, b.chemistry, 'pour', raw);
      } catch (e) {
        err = e;
      }
      expect(err).toBeInstanceOf(SnapshotError);
      expect((err as Error).message).toMatch(path);
    }
    expect(JSON.stringify(b.report().totals)).toBe(before);
  });
});
