/**
 * Turbidity of suspended precipitate and the colour the eye sees through it.
 *   optical depth   τ = Σ_s b_s · (m_s / V) · ℓ       b_s in L g⁻¹ cm⁻¹ (data/solids.ts),
 *                                                    m_s suspended mass in g, V in L, ℓ in cm
 *   turbidity       t = 1 − exp(−τ)                  (0 clear … 1 opaque)
 *   displayed       rgb = (1 − t) · transmitted + t · solid colour   (linear sRGB)
 * The solid colour is the τ-weighted mean of the suspended solids' colours. This is a
 * single-scattering, view-independent approximation, good enough to tell a milky AgCl
 * from a yellow PbI2 or a rust Fe(OH)3. Units: mol, L, m (path) as named.
 */
import { hexToLinear } from './colorimetry';
import { SYSTEM } from './database';

const SOLID_LINEAR = SYSTEM.solidColour.map((hex) => hexToLinear(hex));

/** Turbidity (0..1) and τ-weighted solid colour (linear) into out[0..3] = [t, r, g, b]. */
export function turbidity(suspended_mol: ArrayLike<number>, volume_L: number, pathLength_m: number, out: Float64Array | number[]): void {
  let tau = 0;
  let r = 0;
  let g = 0;
  let b = 0;
  const l_cm = pathLength_m * 100;
  if (volume_L > 0) {
    for (let s = 0; s < SYSTEM.nSolids; s++) {
      const n = suspended_mol[s];
      if (!(n > 0)) continue;
      const ts = (SYSTEM.solidScatter[s] * n * SYSTEM.solidMolarMass[s] * l_cm) / volume_L;
      tau += ts;
      r += ts * SOLID_LINEAR[s][0];
      g += ts * SOLID_LINEAR[s][1];
      b += ts * SOLID_LINEAR[s][2];
    }
  }
  out[0] = 1 - Math.exp(-tau);
  out[1] = tau > 0 ? r / tau : 1;
  out[2] = tau > 0 ? g / tau : 1;
  out[3] = tau > 0 ? b / tau : 1;
}

/** Blend transmitted linear RGB with the turbidity's solid colour, in place on rgb. */
export function blendTurbidity(rgb: Float64Array | number[], turb: ArrayLike<number>): void {
  const t = turb[0];
  rgb[0] = (1 - t) * rgb[0] + t * turb[1];
  rgb[1] = (1 - t) * rgb[1] + t * turb[2];
  rgb[2] = (1 - t) * rgb[2] + t * turb[3];
}
