/**
 * Davies activity coefficients:  log10 γ = −A z² ( √I / (1 + √I) − 0.3 I ),
 * with A = 0.5085 (mol/kg)^−½ at 25 °C (Truesdell & Jones 1974; the Debye–Hückel A
 * PHREEQC uses at 25 °C is 0.5114, the 0.6 % difference is far below 0.01 pH).
 * Neutral species get γ = 1. Davies is sound to I ≈ 0.5 M; above that it is
 * extrapolated (documented limit). I is in mol/L (molality ≈ molarity for dilute
 * solutions). Temperature is kept as a parameter; only 25 °C is implemented.
 */
export const DAVIES_A_25C = 0.5085;
/** Ionic strength above which Davies is clamped (its minimum lies near I ≈ 2.7). */
export const DAVIES_I_MAX = 2;

/** Fill lnGammaByZ2[z²] = ln γ for z² = 0..out.length−1 at ionic strength I (mol/L). */
export function daviesLnGamma(I: number, lnGammaByZ2: Float64Array): void {
  const Ic = I > DAVIES_I_MAX ? DAVIES_I_MAX : Math.max(I , 0);
  const s = Math.sqrt(Ic);
  const f = -DAVIES_A_25C * Math.LN10 * (s / (1 + s) - 0.3 * Ic);
  for (let z2 = 0; z2 < lnGammaByZ2.length; z2++) lnGammaByZ2[z2] = f * z2;
}
