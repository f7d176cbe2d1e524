/**
 * CIE 1931 2° colour-matching functions from the analytic multi-lobe fit of
 * Wyman, Sloan & Shirley, "Simple Analytic Approximations to the CIE XYZ Color
 * Matching Functions", JCGT 2(2), 2013 (their eq. 2, piecewise Gaussians), sampled
 * on the spectral grid used throughout: 380–780 nm every 5 nm (81 samples).
 * Units: λ in nm; the CMFs are dimensionless (peak ȳ ≈ 1).
 */
export const LAMBDA_START_NM = 380;
export const LAMBDA_STEP_NM = 5;
export const N_LAMBDA = 81;

/** Wavelength of sample k (nm). */
export const lambdaAt = (k: number): number => LAMBDA_START_NM + LAMBDA_STEP_NM * k;

function g(x: number, mu: number, s1: number, s2: number): number {
  const t = (x - mu) / (x < mu ? s1 : s2);
  return Math.exp(-0.5 * t * t);
}

export function xBar(l: number): number {
  return 1.056 * g(l, 599.8, 37.9, 31.0) + 0.362 * g(l, 442.0, 16.0, 26.7) - 0.065 * g(l, 501.1, 20.4, 26.2);
}
export function yBar(l: number): number {
  return 0.821 * g(l, 568.8, 46.9, 40.5) + 0.286 * g(l, 530.9, 16.3, 31.1);
}
export function zBar(l: number): number {
  return 1.217 * g(l, 437.0, 11.8, 36.0) + 0.681 * g(l, 459.0, 26.0, 13.8);
}
