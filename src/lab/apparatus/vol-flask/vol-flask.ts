// The volumetric flask's stopper: a stoppered flask is mixed by inverting it. The
// liquid model does not turn the flask over (its particles would pour out through the neck: the
// stopper is not a wall of the world); one inversion is a model input that moves every cell of the
// flask's colour lattices half way to the mix of the whole (ContainerMixing.blend), keeping the
// totals — ten inversions leave 0.1 % of an initial unevenness, in line with the usual instruction
// to invert a volumetric flask 10–20 times. The chemistry (the bulk) is unchanged by it.

import type { ContainerShape } from '../../../liquid/geometry/shape';

/** the fraction of each cell's difference from the mean one inversion removes */
export const INVERSION_MIX = 0.5;

/** Volumetric flasks come with a stopper; no other glass has one. */
export function hasStopper(shape: ContainerShape): boolean {
  return shape.kind === 'volumetric-flask';
}
