// Builds the LiquidWorld for the bench in layout.ts: one container per glassware spec, the
// sink (a drain) and its faucet (a source). The world is the model; the app only sets poses.

import { PRESETS } from '../liquid/geometry/shape';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import { LiquidWorld } from '../liquid/world';
import { CONTAINERS, type ContainerSpec, dyeOf, ROD, SINK, WASH_BOTTLE } from './layout';

export const PARTICLE_CAPACITY = 12000;
/** the rod lies on the bench along +x (its axis, local +y, turned −90° about z) */
export const ROD_REST = new Quat().setAxisAngle(new Vec3(0, 0, 1), -Math.PI / 2);

export function createLabWorld(): LiquidWorld {
  const world = new LiquidWorld({ particleCapacity: PARTICLE_CAPACITY, tracers: 3 });
  for (const spec of CONTAINERS) addSpec(world, spec);
  world.addRod({ id: ROD.id, position: new Vec3(...ROD.position), orientation: ROD_REST, radius: ROD.radius, length: ROD.length });
  world.addSink({ id: 'sink', min: new Vec3(...SINK.min), max: new Vec3(...SINK.max) });
  world.addFaucet({ id: 'faucet', position: new Vec3(...SINK.faucet), flow: SINK.flow_m3s, tracer: dyeOf(WASH_BOTTLE.colour), on: false });
  return world;
}

function addSpec(world: LiquidWorld, spec: ContainerSpec): void {
  world.addContainer({
    id: spec.id,
    shape: PRESETS[spec.preset](),
    position: new Vec3(...spec.position),
    orientation: new Quat(),
    volume_m3: spec.volume_mL * 1e-6,
    tracer: dyeOf(spec.colour),
    ...(spec.gridN ? { gridN: spec.gridN } : {}),
  });
}
