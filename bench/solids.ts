// Benchmark cases of the solids in the liquid: `ice-4-cubes` — four ice cubes dropped
// one after another into 150 mL of water at 25 °C in a 250 mL beaker, bobbing, tipping and
// melting (the whole world: the glass's surface, colours and the bodies), per 90 Hz frame.
// Target ≤ 0.3 ms.
import { FixedStepClock } from '../src/liquid/clock';
import { preset } from '../src/liquid/geometry/shape';
import { Quat } from '../src/liquid/math/quat';
import { Vec3 } from '../src/liquid/math/vec3';
import { LiquidWorld } from '../src/liquid/world';
import type { BenchCase } from './case';

const FRAME = 1 / 90;

function ice4(): () => void {
  const w = new LiquidWorld({ tracers: 4 });
  w.addContainer({ id: 'g', shape: preset('beaker-250'), position: new Vec3(), orientation: new Quat(), volume_m3: 150e-6, tracer: [0, 0, 0, 1] });
  w.solids.meltConc[3] = 1;
  w.solids.heat = { temperature: () => 25 };
  const cubes = [0, 1, 2, 3].map((i) => w.addSolid({ id: `ice${i}`, kind: 'ice', size: 0.016 + 0.002 * i, position: new Vec3(0.2 + 0.03 * i, 0.02, 0.1) }));
  const clock = new FixedStepClock(w.dt);
  const step = () => w.step();
  let f = 0;
  return () => {
    // one cube in every 0.5 s, then they float and melt
    if (f % 45 === 0 && f / 45 < cubes.length) w.solids.dropInto(cubes[f / 45], 0);
    f++;
    clock.advance(FRAME, step);
  };
}

export const solidsCases: BenchCase[] = [{ name: 'ice-4-cubes', frames: 900, setup: ice4 }];
