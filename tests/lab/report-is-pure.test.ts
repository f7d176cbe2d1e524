// Reading the lab changes nothing (MODEL.md's fixed step: inputs before the step, results read
// after it). The free bench — the one the fuzzers and `meniscus replay` run — with heat (a beaker
// on the hot plate), ice melting into copper sulfate with zinc in it, marble and acid giving off
// CO₂, and silver chloride precipitating, is run twice on the same inputs; the second run is read at random steps
// the way the browser reads it (reports for the HUD, access and lessons, autosave snapshots, the
// view's colour reads, the puddle's cells). The runs must end in the same bits: the same report
// and the same snapshot, so a report is a function of the inputs alone. And a session read while
// it is recorded (as the browser's is) replays headless, never read, to the same bits.
import { Rng } from '../../src/liquid/math/rng';
import { describe, expect, it } from 'vitest';
import { ActionRecorder } from '../../src/lab/action-log';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import type { LabModel } from '../../src/lab/lab-model';
import { HOTPLATE } from '../../src/lab/layout';
import { parseActionLog, replay } from '../../src/lab/replay';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

const STEPS = 3000;


const q = new Quat();

/** The inputs, by step: the same for both runs. */
function inputs(m: LabModel, step: number): void {
  if (step === 0) {
    m.setPose('beaker-100', new Vec3(...HOTPLATE.position), q);
    m.setHotplate(HOTPLATE.id, 300);
    m.dropSolid('ice-1', 'beaker-250');
    m.dropSolid('zinc-granule', 'beaker-250');
    m.dropSolid('marble-chip', 'beaker-100');
    m.setPose('dropper-hcl', new Vec3(HOTPLATE.position[0], 0.14, HOTPLATE.position[2]), q);
    m.setPose('dropper-agno3', new Vec3(0.12, 0.2, -0.16), q);
  }
  // acid onto the marble on the plate, silver nitrate into the salt in test tube 1
  if (step % 40 === 5 && step < 2000) m.drop('dropper-hcl');
  if (step % 60 === 7 && step < 1500) m.drop('dropper-agno3');
  if (step === 1200) m.dropSolid('ice-2', 'beaker-100');
}

/** Everything a view, the HUD, access, a lesson or the autosave reads, all at once. */
function readAll(m: LabModel, buf: Float32Array, rgb: number[]): void {
  m.report();
  m.snapshot(new Date(0));
  for (const cc of m.chemistry.containers) {
    cc.bulkColour(rgb);
    cc.revision();
    const mix = cc.container.mixing;
    mix.surfaceColours(buf);
    mix.planeColours(buf);
    mix.meanDisplayColour(rgb);
  }
  m.chemistry.puddle.refresh(1000);
  m.chemistry.puddle.pHAt(-0.2, -0.08);
}

/** Runs the inputs for `steps` steps on `m`, read at random moments when `read`; returns how many reads were made. */
function drive(m: LabModel, steps: number, read: boolean): number {
  // a seeded generator, so the reads fall at the same irregular steps every run
  const gen = new Rng(20261225);
  const next = () => gen.next();
  const buf = new Float32Array(1 << 16);
  const rgb = [0, 0, 0];
  let reads = 0;
  for (let s = 0; s < steps; s++) {
    // a read before the inputs and one between them and the step: both are moments a browser reads at
    if (read && next() < 0.02) {
      readAll(m, buf, rgb);
      reads++;
    }
    inputs(m, s);
    if (read && next() < 0.01) {
      readAll(m, buf, rgb);
      reads++;
    }
    m.step();
  }
  return reads;
}

/** The report as JSON, without the step's wall-clock timings (the one thing two runs may differ in). */
function reportJson(m: LabModel): string {
  const r = m.report();
  const { step_ms_median: _a, step_ms_p99: _b, ...diagnostics } = r.diagnostics;
  return JSON.stringify({ ...r, diagnostics });
}

function run(read: boolean): { report: string; snapshot: string; solved: number } {
  const m = benchModel(freeBench());
  const reads = drive(m, STEPS, read);
  if (read) expect(reads).toBeGreaterThan(40);
  return { report: reportJson(m), snapshot: JSON.stringify(m.snapshot(new Date(0))), solved: m.chemistry.containers.reduce((n, cc) => n + cc.solves, 0) };
}

describe('reading the lab is pure', () => {
  it('reports, snapshots and colour reads at random steps leave a run with heat, ice, gas and a precipitate bit for bit as it was', () => {
    const quiet = run(false);
    const watched = run(true);
    const r = JSON.parse(quiet.report);
    // the bench did what the test is about: the plate heats, ice melts, CO₂ leaves, zinc and ice are in the copper
    expect(r.containers['beaker-100'].temperature_C).toBeGreaterThan(26);
    expect(r.solids['ice-1'].melted_mL).toBeGreaterThan(0.05);
    expect(r.solids['ice-1'].in).toBe('beaker-250');
    expect(r.containers['beaker-250'].temperature_C).toBeLessThan(24.9);
    expect(r.containers['beaker-100'].gas_released_mol.CO2).toBeGreaterThan(0);
    expect(r.containers['tube-1'].solids_mg.AgCl).toBeGreaterThan(0);
    // the reads asked for no solve of their own, and changed no bit
    expect(watched.solved).toBe(quiet.solved);
    expect(watched.report).toBe(quiet.report);
    expect(watched.snapshot).toBe(quiet.snapshot);
  }, 240_000);

  it('a session read at random moments while it is recorded replays headless (never read) to the same totals, steps and report', () => {
    const m = benchModel(freeBench());
    const rec = new ActionRecorder(m, 20261225, 'desktop');
    expect(drive(m, 2000, true)).toBeGreaterThan(30);
    const r = replay(parseActionLog(JSON.stringify(rec.data())));
    expect(r.violation).toBeNull();
    expect(r.compared).toBe(true);
    expect(r.mismatches).toEqual([]);
    expect(r.bitIdentical).toBe(true);
    expect(r.steps).toBe(2000);
    expect(reportJson(r.model)).toBe(reportJson(m));
  }, 240_000);
});
