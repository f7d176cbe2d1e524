// Benchmark cases of the liquid core: whole scenes stepped per 90 Hz frame.
import { preset } from '../src/liquid/geometry/shape';
import { Quat, tiltQuat } from '../src/liquid/math/quat';
import { Vec3 } from '../src/liquid/math/vec3';
import { Heightfield } from '../src/liquid/surface/heightfield';
import { FixedStepClock } from '../src/liquid/clock';
import { LiquidWorld } from '../src/liquid/world';
import type { BenchCase } from './case';

const FRAME = 1 / 90;

/** One 90 Hz frame of the world through the one clock (src/liquid/clock.ts). */
function framer(w: LiquidWorld): () => number {
  const clock = new FixedStepClock(w.dt);
  const step = () => w.step();
  return () => clock.advance(FRAME, step);
}

function pour200(): () => void {
  const w = new LiquidWorld();
  const frame = framer(w);
  w.addContainer({ id: 'A', shape: preset('beaker-250'), position: new Vec3(), orientation: new Quat(), volume_m3: 200e-6, tracer: [0.1, 0.3, 0.8] });
  w.addContainer({ id: 'B', shape: preset('beaker-250'), position: new Vec3(0.14, 0, 0), orientation: new Quat(), volume_m3: 0 });
  const A = w.container('A');
  const q = new Quat();
  const lip = new Vec3();
  const pos = new Vec3();
  const target = new Vec3(0.108, 0.115, 0);
  let t = 0;
  return () => {
    // tilt to 100° over 4 s and hold: a steady pour of the 200 mL
    t += FRAME;
    const tilt = (Math.min(1, t / 4) * 100 * Math.PI) / 180;
    tiltQuat(tilt, 0, 0, q);
    lip.set(A.shape.profile.radiusAt(A.shape.profile.height), A.shape.profile.height + A.shape.wall, 0);
    q.rotate(lip, pos);
    pos.scale(-1).add(target);
    w.setPose('A', pos, q);
    frame();
  };
}

function idle4(): () => void {
  const w = new LiquidWorld();
  const names = ['beaker-250', 'beaker-100', 'erlenmeyer-250', 'graduated-cylinder-100'] as const;
  names.forEach((n, i) => {
    const s = preset(n);
    w.addContainer({ id: n, shape: s, position: new Vec3(i * 0.15, 0, 0), orientation: new Quat(), volume_m3: s.profile.totalVolume * 0.5, tracer: [0.5, 0.5, 0.5] });
  });
  return framer(w);
}

function slosh(): () => void {
  const w = new LiquidWorld();
  const frame = framer(w);
  w.addContainer({ id: 'C', shape: preset('beaker-250'), position: new Vec3(), orientation: new Quat(), volume_m3: 150e-6, tracer: [0.5, 0.5, 0.5] });
  const p = new Vec3();
  const q = new Quat();
  let t = 0;
  return () => {
    t += FRAME;
    p.set(0.008 * Math.sin(2 * Math.PI * 3 * t), 0, 0);
    w.setPose('C', p, q);
    frame();
  };
}

function grid(n: number): () => void {
  const h = new Heightfield(n, 0.035);
  h.setRadius(0.035);
  h.speed = 0.4;
  let t = 0;
  return () => {
    t += FRAME;
    h.kick((n >> 1) + n * (n >> 1), 1e-5 * Math.sin(t * 20));
    h.step(FRAME);
  };
}

function particles(count: number): () => void {
  // A wide flat tank catches a steady rain of `count` particles in flight.
  const w = new LiquidWorld({ particleCapacity: count + 1000 });
  const frame = framer(w);
  w.addContainer({ id: 'T', shape: preset('beaker-600'), position: new Vec3(), orientation: new Quat(), volume_m3: 300e-6 });
  const p = new Vec3();
  const v = new Vec3();
  const conc = [0.2, 0.4, 0.9];
  let k = 0;
  // launch upward so each particle spends about 1 s in flight
  const refill = () => {
    while (w.particles.count < count) {
      k++;
      p.set(((k * 7919) % 1000) / 1e4 - 0.05, 0.2, ((k * 104729) % 1000) / 1e4 - 0.05);
      v.set(0, 4, 0);
      w.emit(p, v, w.particleVolume, conc);
    }
  };
  refill();
  return () => {
    refill();
    frame();
  };
}

/** An upright beaker-250 under a 40 mL/s tap, filled to its brim: it overflows all round. */
function overflowTap(): () => void {
  const w = new LiquidWorld();
  const frame = framer(w);
  w.addContainer({ id: 'C', shape: preset('beaker-250'), position: new Vec3(), orientation: new Quat(), volume_m3: 320e-6, tracer: [0.2, 0.4, 0.6] });
  w.addFaucet({ id: 'tap', position: new Vec3(0, 0.25, 0), flow: 40e-6, on: true });
  return () => {
    frame();
  };
}

export const liquidCases: BenchCase[] = [
  { name: 'pour-200mL', frames: 900, setup: pour200 },
  { name: 'overflow-tap', frames: 900, setup: overflowTap },
  { name: 'idle-4', frames: 900, setup: idle4 },
  { name: 'slosh', frames: 900, setup: slosh },
  { name: 'grid-32', frames: 900, setup: () => grid(32) },
  { name: 'grid-64', frames: 600, setup: () => grid(64) },
  { name: 'grid-128', frames: 300, setup: () => grid(128) },
  { name: 'grid-256', frames: 120, setup: () => grid(256) },
  { name: 'particles-1k', frames: 600, setup: () => particles(1000) },
  { name: 'particles-10k', frames: 200, setup: () => particles(10000) },
  { name: 'particles-100k', frames: 40, setup: () => particles(100000) },
];
