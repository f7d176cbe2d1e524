// When a glass may sleep (MODEL.md §2 and §3: a surface and colour lattices at rest). A sleeping
// glass is not stepped: no wave, diffusion, vortex, pouring or film work. It sleeps only where a
// step would change none of its state, bit for bit — its pose and velocities are exactly still,
// its waves and films have come to rest by their own rules (heightfield.ts, wall-film.ts), its
// colour is even, nothing runs over its rim, no rod is in it, its solids are still, and its
// volume, free surface and displaced volume did not change over the step — so skipping the step
// is the same as taking it, and a run with sleeping gives the same reports, to the bit, as one
// without. It is decided from the model's state alone (never wall time), so replays and
// restores stay deterministic. A glass wakes the step anything touches it (world.ts).

import type { Container } from './container';
import type { Kinematics } from './kinematics';
import type { WallFilm } from './films/wall-film';

/** consecutive steps a glass must end at rest before it sleeps: a change made late in a step
 * (the surface composed after the solids read it) has then been seen by every part */
export const SLEEP_AFTER_STEPS = 3;

/** A pose that did not change over the last update and carries no velocity. */
export function kinAtRest(k: Kinematics): boolean {
  const v = k.velocity;
  const a = k.acceleration;
  const w = k.angularVelocity;
  return !k.moved && !k.rotated && v.x === 0 && v.y === 0 && v.z === 0 && a.x === 0 && a.y === 0 && a.z === 0 && w.x === 0 && w.y === 0 && w.z === 0;
}

/** What a container held at the start of a step, to see whether the step changed it. */
export interface StepStart {
  volume: number;
  planeOffset: number;
  displaced: number;
}

/**
 * Whether container c ended this step at rest: `rodIn` is whether a rod dips in it, `solidsStill`
 * whether every solid in it is asleep, `surfaceSlept` whether its surface slept through the step.
 */
export function glassAtRest(c: Container, start: StepStart, surfaceSlept: boolean, rodIn: boolean, solidsStill: boolean, film: WallFilm, inner: WallFilm | null): boolean {
  return (
    surfaceSlept &&
    c.surface.sleeping &&
    !rodIn &&
    solidsStill &&
    kinAtRest(c.kin) &&
    c.stirring.still &&
    c.mixing.isUniform &&
    c.due === 0 &&
    c.pending === 0 &&
    c.outflowRate === 0 &&
    !(c.volume + c.displaced - c.capacity > 1e-12) &&
    c.volume === start.volume &&
    c.planeOffset === start.planeOffset &&
    c.displaced === start.displaced &&
    !film.awake &&
    !(inner?.awake ?? false)
  );
}
