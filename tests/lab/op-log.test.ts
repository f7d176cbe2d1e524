// Every input to the lab model is one plain-data op through one door. A session on a bench with
// every default kind of apparatus — dispensers, the tap, a burette, a funnel, a pipette, a
// volumetric flask, instruments, solids, a hot plate, a gas tube — is played three ways: through
// the named inputs, as the ops those produced after a structured clone (what a worker would be
// sent) applied to a second bench, and from the compact action log; all three end in the same
// bits. A reset lands on the bench as a fresh build of it has it, and a save from before the
// newer shares (dispenser poses, inversions, tubes) still restores.
import { describe, expect, it } from 'vitest';
import { ActionRecorder } from '../../src/lab/action-log';
import { type KindOp, type LabOp, LabModel, type LabModelSpec, type LabRecorder } from '../../src/lab/lab-model';
import { parseActionLog, replay } from '../../src/lab/replay';
import { PRESETS } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

const q0 = new Quat();
const spec = (): LabModelSpec => ({
  bench: 'every-kind',
  containers: [
    { id: 'beaker', shape: PRESETS['beaker-250'](), position: new Vec3(0, 0, 0), orientation: q0, volume_m3: 120e-6, parts: [{ solution: 'HCl', concM: 0.1, volume: 120e-6 }], color: null },
    { id: 'acid', shape: PRESETS['beaker-100'](), position: new Vec3(0.3, 0.008, 0.1), orientation: q0, volume_m3: 50e-6, parts: [{ solution: 'HCl', concM: 1, volume: 50e-6 }], color: null },
    { id: 'burette', shape: PRESETS['burette-50'](), position: new Vec3(0, 0.2, 0), orientation: q0, volume_m3: 40e-6, parts: [{ solution: 'NaOH', concM: 0.1, volume: 40e-6 }], color: null },
    { id: 'funnel', shape: PRESETS['funnel-55'](), position: new Vec3(-0.2, 0.1, 0), orientation: q0, volume_m3: 0, parts: [], color: null },
    { id: 'pipette', shape: PRESETS['pipette-10'](), position: new Vec3(0.01, 0.01, 0.01), orientation: q0, volume_m3: 0, parts: [], color: null },
    { id: 'flask', shape: PRESETS['vol-flask-100'](), position: new Vec3(-0.2, 0, 0.15), orientation: q0, volume_m3: 80e-6, parts: [{ solution: 'water', concM: null, volume: 80e-6 }], color: '#3050e0' },
  ],
  droppers: [{ id: 'dropper', solution: 'NaOH', concM: 0.1, color: null, position: new Vec3(0, 0.15, 0) }],
  washBottles: [{ id: 'bottle', position: new Vec3(-0.3, 0, -0.1) }],
  rods: [{ id: 'rod', position: new Vec3(0.1, 0.003, 0.2), orientation: q0, radius: 0.003, length: 0.25 }],
  faucet: { position: new Vec3(-0.3, 0.35, 0.2), flow: 0 },
  water: true,
  instruments: [
    { id: 'meter', kind: 'ph-meter' },
    { id: 'thermo', kind: 'thermometer' },
    { id: 'strips', kind: 'ph-strips' },
  ],
  solids: [
    { id: 'ice', kind: 'ice', size: 0.012, position: new Vec3(0.2, 0.006, -0.1) },
    { id: 'marble', kind: 'marble', size: 0.008, position: new Vec3(0.22, 0.004, -0.12) },
    { id: 'bar', kind: 'stir-bar', size: 0.02, position: new Vec3(0.25, 0.003, -0.1) },
  ],
  plates: [{ id: 'plate', position: new Vec3(0.3, 0.008, 0.1) }],
  particleCapacity: 6000,
});

const D = new Date(0);
const STEPS = 240;

/** The report without the step timings (wall-clock diagnostics, never the same twice). */
function bits(m: LabModel): string {
  return JSON.stringify(m.report(), (k, v) => (k.startsWith('step_ms') ? undefined : v));
}

/** The session through the named inputs, before step `i`. */
function inputs(m: LabModel, i: number, saved: { snap: unknown }): void {
  const p = new Vec3();
  const q = new Quat();
  if (i === 0) {
    m.setStopcock('burette', 0.4);
    m.setSuction('pipette', 'to-mark');
    m.setProbe('meter', 'beaker', 0.002, 0.01);
    m.setProbe('thermo', 'acid');
    m.setHotplate('plate', 150);
    m.setStirrer('plate', 800);
    m.dropSolid('bar', 'acid');
    m.dropSolid('marble', 'acid');
    m.setGasTube('acid', 'beaker');
    m.setTap(true, 2e-5);
  }
  if (i < 60) {
    m.poseOf('dropper', p, q);
    m.setPose('dropper', p.set(0.005, 0.16, 0.002 * (i % 3)), q);
    if (i % 15 === 0) m.drop('dropper');
  }
  if (i === 10) m.setSqueezing('bottle', true);
  if (i === 12) m.setSqueezing('bottle', true);
  if (i === 20) {
    m.setSqueezing('bottle', false);
    m.setTap(false);
    m.invert('flask');
    m.invert('flask');
    m.dip('strips', 'beaker');
  }
  if (i === 30) m.calibrateMeter('meter', 7);
  if (i === 40) {
    m.poseOf('ice', p, q);
    m.setPose('ice', p.set(0, 0.15, 0), q);
    m.releaseSolid('ice');
    m.release(new Vec3(0, 0.12, 0), new Vec3(0, -0.2, 0), 1e-7, m.tapWater);
  }
  if (i === 50) m.setSuction('pipette', 'release');
  if (i === 80) saved.snap = m.snapshot(D);
  if (i === 120) m.reset();
  if (i === 140) m.restore(saved.snap);
  if (i === 150) {
    m.setGasTube('acid', null);
    m.setProbe('meter', null);
    m.setStopcock('burette', 1);
  }
}

/** A recorder that keeps each op as a worker would get it (a structured clone), with the step it came before. */
class Capture implements LabRecorder {
  readonly ops: [step: number, op: LabOp | KindOp][] = [];
  steps = 0;
  constructor(private readonly also: LabRecorder) {}
  input(op: LabOp | KindOp): void {
    this.ops.push([this.steps, structuredClone(op)]);
    this.also.input(op);
  }
  step(): void {
    this.steps++;
    this.also.step();
  }
}

function session() {
  const m = new LabModel(spec());
  const log = new ActionRecorder(m, null, 'manual');
  const cap = new Capture(log);
  m.record(cap);
  const saved = { snap: null as unknown };
  for (let i = 0; i < STEPS; i++) {
    inputs(m, i, saved);
    m.step();
  }
  return { m, log, cap };
}

describe('one door for every input', () => {
  it('the named inputs, their ops sent on as plain data, and the action log give the same bits', () => {
    const { m, log, cap } = session();
    const kinds = new Set(cap.ops.map(([, o]) => o.op));
    expect([...kinds].sort()).toEqual(['calibrate', 'dip', 'drop', 'drop-solid', 'gas-tube', 'hotplate', 'invert', 'pose', 'probe', 'release', 'release-solid', 'reset', 'restore', 'squeeze', 'stirrer', 'stopcock', 'suction', 'tap'].sort());
    // a squeeze that changed nothing is not an input
    expect(cap.ops.filter(([, o]) => o.op === 'squeeze')).toHaveLength(2);
    expect(m.inversions.get('flask')).toBe(2); // the reset at step 120 undid them; the restore at 140 brought back the save from step 80
    expect(m.report().gas_mol.CO2).toBeGreaterThan(0);

    const b = new LabModel(spec());
    let k = 0;
    for (let i = 0; i < STEPS; i++) {
      while (k < cap.ops.length && cap.ops[k][0] === i) expect(b.apply(cap.ops[k++][1])).toBe(true);
      b.step();
    }
    expect(bits(b)).toBe(bits(m));
    expect(JSON.stringify(b.snapshot(D))).toBe(JSON.stringify(m.snapshot(D)));

    const r = replay(parseActionLog(JSON.stringify(log.data())), { model: new LabModel(spec()) });
    expect(r.bitIdentical).toBe(true);
    expect(bits(r.model)).toBe(bits(m));
    expect(JSON.stringify(r.model.snapshot(D))).toBe(JSON.stringify(m.snapshot(D)));
  });

  it('refuses a malformed op and logs nothing for it', () => {
    const m = new LabModel(spec());
    const seen: string[] = [];
    m.record({ input: (o) => seen.push(o.op), step: () => undefined });
    expect(m.apply({ op: 'pose', id: 'beaker', position: [Number.NaN, 0, 0], orientation: [0, 0, 0, 1] })).toBe(false);
    expect(m.apply({ op: 'pose', id: 'no-such-glass', position: [0, 0, 0], orientation: [0, 0, 0, 1] })).toBe(false);
    expect(m.apply({ op: 'pose', id: 'beaker', position: [0, 0], orientation: [0, 0, 0, 1] } as unknown as LabOp)).toBe(false);
    expect(m.apply({ op: 'stopcock', burette: 'burette', open: 'wide' } as unknown as LabOp)).toBe(false);
    expect(m.apply({ op: 'suction', pipette: 'pipette', mode: 'blow' } as unknown as LabOp)).toBe(false);
    expect(m.apply({ op: 'squeeze', id: 'bottle', on: 1 } as unknown as LabOp)).toBe(false);
    expect(m.apply({ op: 'tap', on: true, flow: -1 })).toBe(false);
    expect(m.apply({ op: 'melt-everything' })).toBe(false);
    expect(m.apply(null as unknown as LabOp)).toBe(false);
    expect(seen).toEqual([]);
    expect(m.apply({ op: 'stopcock', burette: 'burette', open: 2 })).toBe(true);
    expect(m.burettes.get('burette')!.open).toBe(1);
    expect(seen).toEqual(['stopcock']);
  });
});

describe('reset is restore(the bench as built)', () => {
  it('after a busy session a reset is the bench a fresh build gives, and runs on the same', () => {
    const { m } = session();
    m.reset();
    const fresh = new LabModel(spec());
    expect(JSON.stringify(m.snapshot(D))).toBe(JSON.stringify(fresh.snapshot(D)));
    expect(m.burettes.get('burette')!.open).toBe(0);
    expect(m.pipettes.get('pipette')!.mode).toBe('hold');
    expect(m.washBottles.get('bottle')!.squeezing).toBe(false);
    expect(m.tapOn).toBe(false);
    for (let i = 0; i < 60; i++) {
      m.step();
      fresh.step();
    }
    // what the kinds hold runs on the same; the liquid's waves and vortices are not part of any
    // snapshot (the world saves its conserved state), so the glasses' surfaces are not compared
    const a = m.report();
    const b = fresh.report();
    expect(a.instruments).toEqual(b.instruments);
    expect(a.hotplates).toEqual(b.hotplates);
    expect(a.solids).toEqual(b.solids);
    expect(a.gas_mol).toEqual(b.gas_mol);
    for (const id of Object.keys(b.containers)) {
      expect(a.containers[id].volume_mL).toBe(b.containers[id].volume_mL);
      expect(a.containers[id].temperature_C).toBe(b.containers[id].temperature_C);
    }
    expect(m.burettes.get('burette')).toEqual(fresh.burettes.get('burette'));
  });

  it('a save from before the dispensers, inversions and tubes were saved restores, leaving those as they are', () => {
    const m = new LabModel(spec());
    m.invert('flask');
    m.setGasTube('acid', 'beaker');
    const save = m.snapshot(D) as unknown as Record<string, unknown>;
    expect(Object.keys(save)).toEqual(expect.arrayContaining(['dispensers', 'inversions', 'tubes']));
    delete save.dispensers;
    delete save.inversions;
    delete save.tubes;
    const p = new Vec3(0.05, 0.3, 0.05);
    m.setPose('dropper', p, q0);
    m.restore(save);
    const at = new Vec3();
    m.poseOf('dropper', at, new Quat());
    expect([at.x, at.y, at.z]).toEqual([p.x, p.y, p.z]);
    expect(m.inversions.get('flask')).toBe(1);
    expect(m.chemistry.tubeOf('acid')).toBe('beaker');
  });
});
