// Faster mixing while stirring, MODEL.md §4 ("while stirring, the colour diffusion runs
// faster"): the stirred liquid's eddies act as an extra diffusivity, modelled as a factor on
// the visual colour diffusivity D of §3, D_eff = D·diffusionBoost(ω), applied to the surface
// lattice and the interior plane alike. Units: ω in 1/s (vorticity, 2Ω); the factor is
// dimensionless.

/** boost per unit |ω|, s: a gentle stir (ω ≈ 5/s) gives ×1.75, a brisk one (ω ≈ 10/s) ×2.5.
 * Kept modest: the swirl advection mixes too, and every unit of boost costs explicit sub-steps. */
export const BOOST_PER_OMEGA = 0.15;
/** the largest boost */
export const MAX_BOOST = 4;

/** 1 + BOOST_PER_OMEGA·|ω|, capped at MAX_BOOST; 1 for no (or a non-finite) vortex */
export function diffusionBoost(omega: number): number {
  if (!Number.isFinite(omega)) return 1;
  return Math.min(MAX_BOOST, 1 + BOOST_PER_OMEGA * Math.abs(omega));
}
