// Runtime assertions of the model's invariants (after PhET's `assert &&
// assert(…)` under `?ea`). Pure: reads a LiquidWorld and returns the first broken invariant, so
// the browser (every frame under ?ea) and the headless replay (`meniscus replay`) check the
// same things:
//   - liquid volume conserved: |drift| ≤ 1e-9 × (initial + sourced);
//   - tracers conserved (dye colour mass; with chemistry, the primaries' volumes, hence moles
//     and charge, which are linear in them): |drift_k| ≤ 1e-9 × (initial_k + sourced_k) + ε;
//   - no NaN or Infinity anywhere in the model (world.nanCount());
//   - every container's volume within [0, its glass's total volume + CAPACITY_SLACK]: a glass
//     filled past its lip holds the weir head for a few steps while it overflows;
//   - a glass standing steady and upright holds no more than its capacity plus the meniscus
//     bulge (and the head its inflow needs) for longer than 0.5 s
//     (src/liquid/overfill.ts); this one check keeps state per world across calls.

import { OverfillWatch } from '../liquid/overfill';
import type { LiquidWorld } from '../liquid/world';

export const REL_TOLERANCE = 1e-9;
/** allowance above a glass's total volume while it overflows, relative */
export const CAPACITY_SLACK = 0.05;

export interface Violation {
  invariant: 'volume' | 'tracer' | 'nan' | 'capacity' | 'gpu';
  message: string;
}

const scratch = new Map<LiquidWorld, Float64Array>();
const watches = new WeakMap<LiquidWorld, { watch: OverfillWatch; time: number }>();

export function checkWorld(world: LiquidWorld): Violation | null {
  const t = world.totals();
  const scale = Math.max(1e-12, t.initial + t.sourced);
  if (!(Math.abs(t.drift) <= REL_TOLERANCE * scale)) {
    return { invariant: 'volume', message: `liquid volume drift ${t.drift.toExponential(3)} m³ (relative ${(t.drift / scale).toExponential(3)}) > ${REL_TOLERANCE}` };
  }
  let d = scratch.get(world);
  if (!d) scratch.set(world, (d = new Float64Array(world.tracers)));
  world.tracerDrift(d);
  for (let k = 0; k < world.tracers; k++) {
    const s = Math.abs(world.initialTracer[k]) + Math.abs(world.sourcedTracer[k]);
    if (!(Math.abs(d[k]) <= REL_TOLERANCE * s + 1e-15)) {
      return { invariant: 'tracer', message: `tracer ${k} drift ${d[k].toExponential(3)} (of ${s.toExponential(3)})` };
    }
  }
  const nan = world.nanCount();
  if (nan !== 0) return { invariant: 'nan', message: `${nan} non-finite number(s) in the model` };
  for (const c of world.containers) {
    const max = c.shape.profile.totalVolume * (1 + CAPACITY_SLACK);
    if (!(c.volume >= -1e-15 && c.volume <= max)) {
      return { invariant: 'capacity', message: `${c.id} holds ${(c.volume * 1e6).toFixed(3)} mL, outside [0, ${(max * 1e6).toFixed(3)}] mL` };
    }
  }
  let ow = watches.get(world);
  if (!ow || world.time < ow.time) watches.set(world, (ow = { watch: new OverfillWatch(), time: world.time }));
  const over = ow.watch.update(world.containers, world.time - ow.time);
  ow.time = world.time;
  if (over) return { invariant: 'capacity', message: `${over.id} holds ${(over.excess * 1e6).toFixed(3)} mL more than its capacity plus the bulge for over 0.5 s` };
  return null;
}
