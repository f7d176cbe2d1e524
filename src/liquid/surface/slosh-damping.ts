// Damping of the first sloshing mode of a circular cylinder of water (MODEL.md §2),
// from the viscous boundary layers (Stokes layers) on its wall and bottom, plus the small
// bulk loss 2νk². The derivation is in docs/model.md ("How long a glass sloshes"):
//   mode: η = a·J₁(kr)·cos θ·cos ωt, k = j/R (j = 1.8412, J₁′(j) = 0), ω² = g·k·tanh(kh);
//   energy E = ½ρg·a²·π·I_s/k², I_s = ∫₀^j J₁(x)² x dx;
//   a Stokes layer under a slip velocity of amplitude U dissipates ½ρ·U²·√(νω/2) per unit area;
//   γ = D/(2E) is the amplitude's decay rate, 1/γ its e-folding time.
// Units: m, s.

import { GRAVITY } from '../pouring/weir';
import { exp, tanh } from '../math/portable';

/** kinematic viscosity of water at 20 °C, m²/s */
export const WATER_VISCOSITY = 1.0e-6;
/** the first zero of J₁′, and J₁ there */
export const J1P_ZERO = 1.8411837813406593;
const J1_AT_ZERO = 0.5818652242815966;
/** ∫₀^j J₁(x)² x dx and ∫₀^j (J₀(x)² + J₂(x)²) x dx (Simpson, 20 000 panels) */
const I_SURFACE = 0.40458057350506826;
const I_BOTTOM = 0.8091611470101384;
/** the heightfield's velocity damping time is kept within these, s */
const MIN_DAMPING_TIME = 0.05;
const MAX_DAMPING_TIME = 120;

/** The amplitude decay rate γ (1/s) of the first sloshing mode of radius R, depth h (m). */
export function sloshDecayRate(R: number, h: number, nu = WATER_VISCOSITY, g = GRAVITY): number {
  const r = Math.max(R, 1e-3);
  const d = Math.max(h, 5e-4);
  const k = J1P_ZERO / r;
  const kh = k * d;
  const t = tanh(kh);
  const omega = Math.sqrt(g * k * t);
  // Per unit of B² = (aω/(k·sinh kh))²: the squared slip velocities integrated over the wall
  // (r = R, θ and depth) and the bottom (z = −h, r and θ). With sinh(2kh)/sinh²(kh) = 2·coth(kh)
  // and h/sinh²(kh) (→ 0 in deep liquid) the factor 1/sinh² is folded in:
  const sh = kh > 40 ? 0 : 0.5 * (exp(kh) - exp(-kh));
  const inv2 = kh > 40 ? 0 : 1 / (sh * sh);
  const coth = 1 / t;
  const coshInt = d / 2 * inv2 + coth / (2 * k); // ∫cosh²(k(z+h))dz / sinh²(kh)
  const sinhInt = -d / 2 * inv2 + coth / (2 * k); // ∫sinh²(k(z+h))dz / sinh²(kh)
  const wall = Math.PI * r * J1_AT_ZERO * J1_AT_ZERO * (coshInt / (r * r) + k * k * sinhInt);
  const bottom = ((Math.PI * I_BOTTOM) / 2) * inv2;
  const amp2 = (omega * omega) / (k * k); // (aω/k)² per a²
  const dissipation = 0.5 * Math.sqrt((nu * omega) / 2) * amp2 * (wall + bottom); // per ρ·a²
  const energy = (0.5 * g * Math.PI * I_SURFACE) / (k * k); // per ρ·a²
  const gamma = dissipation / (2 * energy) + 2 * nu * k * k;
  return Number.isFinite(gamma) && gamma > 0 ? gamma : 1;
}

/**
 * The heightfield's velocity damping time (s) for a glass of surface radius R and depth h: the
 * leapfrog's damping of (z − z⁻) with e-folding T makes amplitudes decay as e^{−t/(2T)}, so
 * T = 1/(2γ).
 */
export function sloshDampingTime(R: number, h: number): number {
  const T = 1 / (2 * sloshDecayRate(R, h));
  return Math.min(MAX_DAMPING_TIME, Math.max(MIN_DAMPING_TIME, T));
}
