// Shared test scaffolding: build worlds from presets and drive poses.
import { preset, type PresetName } from '../../src/liquid/geometry/shape';
import { Quat, tiltQuat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { LiquidWorld, type WorldOptions } from '../../src/liquid/world';

export function twoBeakers(opts: WorldOptions = {}, fill_mL = 150): LiquidWorld {
  const w = new LiquidWorld(opts);
  w.addContainer({ id: 'A', shape: preset('beaker-250'), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: fill_mL * 1e-6, tracer: [0.05, 0.2, 0.7] });
  w.addContainer({ id: 'B', shape: preset('beaker-250'), position: new Vec3(0.14, 0, 0), orientation: new Quat(), volume_m3: 0 });
  return w;
}

const _q = new Quat();
const _lip = new Vec3();
const _pos = new Vec3();

/** Holds A's lip at `lipTarget` while tilting it by `tiltRad` toward +x (toward B). */
export function poseLipAt(w: LiquidWorld, id: string, lipTarget: Vec3, tiltRad: number): void {
  const c = w.container(id);
  tiltQuat(tiltRad, 0, 0, _q);
  _lip.set(c.shape.profile.radiusAt(c.shape.profile.height), c.shape.profile.height + c.shape.wall, 0);
  _q.rotate(_lip, _pos);
  _pos.scale(-1).add(lipTarget);
  w.setPose(id, _pos, _q);
}

/** A scripted pour of A into B: tilt ramps to maxTilt over rampS, holds, returns upright. */
export function scriptedPour(w: LiquidWorld, maxTiltDeg: number, rampS: number, holdS: number): void {
  const target = new Vec3(0.108, 0.112, 0);
  const total = rampS * 2 + holdS + 1;
  const steps = Math.round(total / w.dt);
  for (let s = 0; s < steps; s++) {
    const t = s * w.dt;
    let f = Math.min(1, t / rampS);
    if (t > rampS + holdS) f = Math.max(0, 1 - (t - rampS - holdS) / rampS);
    poseLipAt(w, 'A', target, (f * maxTiltDeg * Math.PI) / 180);
    w.step();
  }
}

export function makeWorld(name: PresetName, fill: number, opts: WorldOptions = {}): LiquidWorld {
  const w = new LiquidWorld(opts);
  const shape = preset(name);
  w.addContainer({ id: 'C', shape, position: new Vec3(), orientation: new Quat(), volume_m3: fill * shape.profile.totalVolume, tracer: [0.5, 0.5, 0.5] });
  return w;
}
