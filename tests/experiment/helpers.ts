import { readFileSync } from 'node:fs';
import { compileExperiment, type ContainerSpec, type Experiment, lipLocal, parseExperiment, pourLipAzimuth, rimCentre } from '../../src/experiment';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

export function load(file: string): Experiment {
  return parseExperiment(readFileSync(file, 'utf8'), file);
}

export function fromObject(o: unknown, name = 'test.json'): Experiment {
  return parseExperiment(JSON.stringify(o), name);
}

export function compiled(file: string) {
  const exp = load(file);
  return { exp, c: compileExperiment(exp) };
}

export function poseOf(c: ReturnType<typeof compileExperiment>, id: string, t: number) {
  const p = new Vec3();
  const q = new Quat();
  c.tracks.get(id)!.sample(t, p, q);
  return { p, q };
}

export function container(exp: Experiment, id: string): ContainerSpec {
  return exp.containers.find((c) => c.id === id)!;
}

/** The world position of a container's pouring lip at a pose. */
export function lipWorld(spec: ContainerSpec, p: Vec3, q: Quat): Vec3 {
  return q.rotate(lipLocal(spec.shape, pourLipAzimuth(spec.shape)), new Vec3()).add(p);
}

export { rimCentre };
