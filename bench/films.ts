// Benchmark cases of the films, dribbling and puddles (docs/model.md "Beyond the paper:
// films, dribbling and puddles"), per 90 Hz frame: `dribble-pour` is a 250 mL beaker tipped just
// past its spill angle into a 600 mL one, its slow outflow dribbling down the outside (a live wall
// film, hanging drops falling, a puddle under it); `puddle-spread` is 60 mL tipped out onto the
// bench spreading to its capillary thickness, with a towel wiping part of it. Target: ≤ 0.3 ms each.
import { preset } from '../src/liquid/geometry/shape';
import { Quat, tiltQuat } from '../src/liquid/math/quat';
import { Vec3 } from '../src/liquid/math/vec3';
import { LiquidWorld } from '../src/liquid/world';
import type { BenchCase } from './case';

const FRAME = 1 / 90;
const BENCH = { minX: -0.75, maxX: 0.55, minZ: -0.3, maxZ: 0.3 };

function stepper(w: LiquidWorld, each: (t: number) => void): () => void {
  let acc = 0;
  return () => {
    acc += FRAME;
    while (acc >= w.dt) {
      each(w.time);
      w.step();
      acc -= w.dt;
    }
  };
}

const _q = new Quat();
const _p = new Vec3();
const _l = new Vec3();

/** Holds container id's lip at `lip` tipped by `tilt` rad toward +x. */
function holdLip(w: LiquidWorld, id: string, lip: Vec3, tilt: number): void {
  const c = w.container(id);
  tiltQuat(tilt, 0, 0, _q);
  _l.set(c.shape.profile.radiusAt(c.shape.profile.height), c.shape.profile.height + c.shape.wall, 0);
  _q.rotate(_l, _p);
  _p.scale(-1).add(lip);
  w.setPose(id, _p, _q);
}

function dribblePour(): () => void {
  const w = new LiquidWorld({ tracers: 8, particleCapacity: 12000, bench: BENCH });
  w.addContainer({ id: 'A', shape: preset('beaker-250'), position: new Vec3(), orientation: new Quat(), volume_m3: 200e-6, tracer: [0.2, 0.1, 0.05, 1, 0, 0, 0, 0] });
  w.addContainer({ id: 'B', shape: preset('beaker-600'), position: new Vec3(0.16, 0, 0), orientation: new Quat(), volume_m3: 50e-6, tracer: [0, 0, 0, 0, 1, 0, 0, 0] });
  const lip = new Vec3(0.115, 0.16, 0);
  // tipped to 46°, just past the spill angle of 200 mL: a slow, dribbling pour
  const tilt = (t: number) => (Math.min(1, t / 3) * 46 * Math.PI) / 180;
  const step = stepper(w, (t) => holdLip(w, 'A', lip, tilt(t)));
  for (let i = 0; i < 90 * 5; i++) step();
  return step;
}

function puddleSpread(): () => void {
  const w = new LiquidWorld({ tracers: 8, particleCapacity: 12000, bench: BENCH });
  w.addContainer({ id: 'A', shape: preset('beaker-100'), position: new Vec3(0, 0.15, 0), orientation: new Quat(), volume_m3: 60e-6, tracer: [0.3, 0.1, 0, 1, 0, 0, 0, 0] });
  w.addSink({ id: 'sink', min: new Vec3(0.56, -0.2, -0.26), max: new Vec3(0.94, -0.005, 0.24) });
  w.addTowel({ id: 'towel', position: new Vec3(0.3, 0.2, 0.1), orientation: new Quat() });
  const step = stepper(w, (t) => {
    // tipped out over the bench in 1.5 s, then held; the towel pressed on the edge of the puddle at 4 s
    w.setPose('A', new Vec3(0, 0.15, 0), tiltQuat((Math.min(1, t / 1.5) * 150 * Math.PI) / 180, 0, 0, _q));
    if (Math.abs(t - 4) < w.dt / 2) w.setPose('towel', new Vec3(0.12, 0.003, 0.02), new Quat());
  });
  for (let i = 0; i < 90 * 2.5; i++) step();
  return step;
}

export const filmCases: BenchCase[] = [
  { name: 'dribble-pour', frames: 900, setup: dribblePour },
  { name: 'puddle-spread', frames: 900, setup: puddleSpread },
];
