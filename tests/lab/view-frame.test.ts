// A replica of a bench, never stepped, shows what the running bench shows once a view frame of
// it is applied (src/lab/mirror): the free bench with heat, ice, zinc, marble and acid, silver
// chloride, a squeezed wash bottle and a tilted beaker pouring, read at several steps. What the
// view, the input and the words read of the replica — every object's pose, each glass's volume,
// plane and surface heights, the particles, the films, the puddle, the solids, the kinds' state —
// is the running bench's own, bit for bit; the displays carry the chemistry's bulk colours and
// sediment, and the colour cells the lattices' own display colours.
import { describe, expect, it } from 'vitest';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import type { LabModel } from '../../src/lab/lab-model';
import { HOTPLATE } from '../../src/lab/layout';
import { frameBuffers, ViewFrameReader, ViewFrameWriter } from '../../src/lab/mirror/view-frame';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

const q = new Quat();

function inputs(m: LabModel, step: number): void {
  if (step === 0) {
    m.setPose('beaker-100', new Vec3(...HOTPLATE.position), q);
    m.setHotplate(HOTPLATE.id, 300);
    m.dropSolid('ice-1', 'beaker-250');
    m.dropSolid('zinc-granule', 'beaker-250');
    m.dropSolid('marble-chip', 'beaker-100');
    m.setPose('dropper-hcl', new Vec3(HOTPLATE.position[0], 0.14, HOTPLATE.position[2]), q);
  }
  if (step % 40 === 5 && step < 600) m.drop('dropper-hcl');
  if (step === 100) m.setSqueezing('wash-bottle', true);
  if (step === 300) m.setSqueezing('wash-bottle', false);
  if (step >= 200 && step < 500) {
    // beaker-250 tipped over the bench: a stream, a puddle, wet glass
    const c = m.world.container('beaker-250');
    m.setPose('beaker-250', new Vec3(c.position.x, 0.12, c.position.z), new Quat().setAxisAngle(new Vec3(0, 0, 1), Math.min(1.9, (step - 200) * 0.01)));
  }
}

function poses(m: LabModel, ids: string[]): number[] {
  const p = new Vec3();
  const o = new Quat();
  return ids.flatMap((id) => (m.poseOf(id, p, o) ? [p.x, p.y, p.z, o.x, o.y, o.z, o.w] : [Number.NaN]));
}

describe('a view frame applied to a replica', () => {
  it('shows the running bench bit for bit, at every frame read', () => {
    const live = benchModel(freeBench());
    const replica = benchModel(freeBench());
    const writer = new ViewFrameWriter(live);
    const reader = new ViewFrameReader(replica);
    const ids = [...live.world.containers.map((c) => c.id), ...live.droppers.keys(), ...live.washBottles.keys(), ...live.world.solids.bodies.map((b) => b.id), ...live.world.rods.map((r) => r.id)];
    let particlesSeen = 0;
    let puddleSeen = 0;
    let coloursSeen = 0;
    for (let s = 0; s < 900; s++) {
      inputs(live, s);
      live.step();
      if (s % 37 !== 36) continue;
      const frame = writer.write(1 / 90);
      expect(frameBuffers(frame).length).toBeGreaterThan(0);
      // what crosses the thread boundary is a structured clone
      reader.apply(structuredClone(frame));
      coloursSeen += frame.colours.length;
      expect(replica.time).toBe(live.time);
      expect(replica.steps).toBe(live.steps);
      expect(poses(replica, ids)).toEqual(poses(live, ids));
      live.world.containers.forEach((c, i) => {
        const r = replica.world.containers[i];
        expect([r.volume, r.planeOffset, r.up.x, r.up.y, r.up.z, r.level]).toEqual([c.volume, c.planeOffset, c.up.x, c.up.y, c.up.z, c.level]);
        expect(Array.from(r.surface.heights)).toEqual(Array.from(c.surface.heights));
        expect(Array.from(r.surface.mask)).toEqual(Array.from(c.surface.mask));
        expect(Array.from(r.tracer)).toEqual(Array.from(c.tracer));
        const f = live.world.wet.films[i];
        const g = replica.world.wet.films[i];
        expect([Array.from(g.vol), Array.from(g.rimDrop), g.awake]).toEqual([Array.from(f.vol), Array.from(f.rimDrop), f.awake]);
        // the displays: the chemistry's bulk colour and sediment
        const rgb = [0, 0, 0];
        const want = live.chemistry.containers[i].bulkColour(rgb);
        const shown = [0, 0, 0];
        expect(reader.displays.containers[i].bulkColour(shown)).toBe(want);
        expect(shown).toEqual(rgb);
        expect(Array.from(reader.displays.containers[i].sediment.settled_mol)).toEqual(Array.from(live.chemistry.containers[i].sediment.settled_mol));
      });
      const P = live.world.particles;
      const R = replica.world.particles;
      expect(R.count).toBe(P.count);
      particlesSeen = Math.max(particlesSeen, P.count);
      for (const k of ['px', 'py', 'pz', 'vx', 'vy', 'vz', 'vol', 'origin'] as const) expect(Array.from(R[k].subarray(0, R.count))).toEqual(Array.from(P[k].subarray(0, P.count)));
      expect(Array.from(R.tracer.subarray(0, R.count * R.tracers))).toEqual(Array.from(P.tracer.subarray(0, P.count * P.tracers)));
      expect(Array.from(replica.world.wet.puddle.vol)).toEqual(Array.from(live.world.wet.puddle.vol));
      puddleSeen = Math.max(puddleSeen, live.world.wet.puddle.vol.reduce((a, b) => a + b, 0));
      expect(replica.world.solids.bodies.map((b) => b.toArray())).toEqual(live.world.solids.bodies.map((b) => b.toArray()));
      expect(JSON.parse(JSON.stringify(replica.kindState()))).toEqual(JSON.parse(JSON.stringify(live.kindState())));
      expect(replica.washBottles.get('wash-bottle')!.squeezing).toBe(live.washBottles.get('wash-bottle')!.squeezing);
    }
    // the run showed what it was meant to: a stream, a puddle and colour cells
    expect(particlesSeen).toBeGreaterThan(20);
    expect(puddleSeen).toBeGreaterThan(0);
    expect(coloursSeen).toBeGreaterThan(0);
  });

  it('a colour pass carries the lattices own display colours', () => {
    const live = benchModel(freeBench());
    const replica = benchModel(freeBench());
    const writer = new ViewFrameWriter(live);
    const reader = new ViewFrameReader(replica);
    live.setPose('dropper-hcl', new Vec3(0.0, 0.2, 0.0), q);
    for (let s = 0; s < 120; s++) live.step();
    const frame = writer.write(1);
    reader.apply(frame);
    expect(frame.colours.length).toBeGreaterThan(0);
    for (const c of frame.colours) {
      const mx = live.world.containers[c.glass].mixing;
      const want = new Float32Array(3 * mx.surface.nx * mx.surface.nz).fill(1);
      mx.surfaceColours(want);
      const got = new Float32Array(want.length);
      reader.mixing[c.glass].surfaceColours(got);
      expect(Array.from(got)).toEqual(Array.from(want));
      expect(reader.mixing[c.glass].revision).toBe(1);
    }
  });

  it('a frame that is not shown still hands on its kinds and colour cells', () => {
    const live = benchModel(freeBench());
    const replica = benchModel(freeBench());
    const writer = new ViewFrameWriter(live);
    const reader = new ViewFrameReader(replica);
    reader.apply(writer.write(1 / 90));
    live.setSqueezing('wash-bottle', true);
    live.step();
    const a = writer.write(1 / 90); // the squeeze: the kinds changed
    live.step();
    const b = writer.write(1 / 90); // nothing more changed: no kinds
    expect(a.kinds).not.toBeNull();
    expect(b.kinds).toBeNull();
    reader.skip(a, b);
    reader.apply(b);
    expect(replica.washBottles.get('wash-bottle')!.squeezing).toBe(true);
  });

  it('refuses a frame of another bench, naming the mismatch', () => {
    const live = benchModel(freeBench());
    const frame = new ViewFrameWriter(live).write(1 / 90);
    const other = benchModel(freeBench());
    const reader = new ViewFrameReader(other);
    expect(() => reader.apply({ ...frame, fields: frame.fields.subarray(0, 10) })).toThrow(/view frame/);
  });
});
