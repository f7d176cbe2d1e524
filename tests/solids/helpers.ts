// Shared scaffolding for the solids tests: a world with one upright glass of water
// and solid bodies in it, stepped headless.
import { cylinder } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import type { SolidKind } from '../../src/liquid/solids/kinds';
import { LiquidWorld } from '../../src/liquid/world';

export interface GlassOpts {
  radius?: number;
  height?: number;
  volume?: number;
  /** the liquid's temperature, °C (melting); 0: no melt */
  temperature?: number;
}

/** A cylinder of water (tracer 3 is the water primary's volume) and no bodies yet. */
export function glassWorld(o: GlassOpts = {}): LiquidWorld {
  const w = new LiquidWorld({ tracers: 4 });
  const R = o.radius ?? 0.03;
  w.addContainer({ id: 'g', shape: cylinder({ radius: R, height: o.height ?? 0.12 }), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: o.volume ?? 150e-6, tracer: [0, 0, 0, 1] });
  w.solids.meltConc[3] = 1;
  const T = o.temperature ?? 0;
  w.solids.heat = { temperature: () => T };
  return w;
}

/** Adds a body with its centre at cavity height y (m) on the glass's axis. */
export function addBody(w: LiquidWorld, id: string, kind: SolidKind, size: number, y: number, x = 0, z = 0, q?: Quat) {
  const c = w.container('g');
  return w.addSolid({ id, kind, size, position: new Vec3(x, y + c.shape.wall, z), orientation: q });
}

export function run(w: LiquidWorld, seconds: number, each?: (t: number) => void): void {
  const n = Math.round(seconds / w.dt);
  for (let i = 0; i < n; i++) {
    w.step();
    each?.(w.time);
  }
}
