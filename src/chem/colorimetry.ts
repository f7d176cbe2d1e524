/**
 * Transmitted colour: a transmittance spectrum T(λ) viewed under D65 →
 *   X = k Σ S(λ) x̄(λ) T(λ) Δλ  (same for Y, Z),  k = 1 / Σ S ȳ Δλ  (so T = 1 gives Y = 1)
 * → linear sRGB (IEC 61966-2-1 matrix) → gamma-encoded sRGB and hex.
 * The analytic CMF fit puts the white point of D65 within ~1 % of the tabulated
 * (0.95047, 1, 1.08883); X and Z are rescaled by that tiny factor so that clear water
 * is exactly sRGB white (a von Kries correction of the fit's error, documented).
 * Units: T dimensionless on the 380–780 nm / 5 nm grid; XYZ relative (Y of white 1).
 */
import { N_LAMBDA as N_LAMBDA_CMF, lambdaAt, xBar, yBar, zBar } from './cmf';
import { D65_SPD, D65_START_NM, D65_STEP_NM } from './data/d65';

const N_LAMBDA = N_LAMBDA_CMF; // module-local: read in hot loops

export const WHITE_D65: readonly [number, number, number] = [0.95047, 1, 1.08883];

function weights(): [Float64Array, Float64Array, Float64Array] {
  const wx = new Float64Array(N_LAMBDA);
  const wy = new Float64Array(N_LAMBDA);
  const wz = new Float64Array(N_LAMBDA);
  let sx = 0;
  let sy = 0;
  let sz = 0;
  for (let k = 0; k < N_LAMBDA; k++) {
    const l = lambdaAt(k);
    const S = D65_SPD[(l - D65_START_NM) / D65_STEP_NM];
    wx[k] = S * xBar(l);
    wy[k] = S * yBar(l);
    wz[k] = S * zBar(l);
    sx += wx[k];
    sy += wy[k];
    sz += wz[k];
  }
  const fx = WHITE_D65[0] / sx;
  const fz = WHITE_D65[2] / sz;
  for (let k = 0; k < N_LAMBDA; k++) {
    wx[k] *= fx;
    wy[k] /= sy;
    wz[k] *= fz;
  }
  return [wx, wy, wz];
}

const [WX, WY, WZ] = weights();

/** XYZ of a transmittance spectrum (length N_LAMBDA) into out[0..2]. */
export function transmittanceToXYZ(T: ArrayLike<number>, out: Float64Array | number[]): void {
  let X = 0;
  let Y = 0;
  let Z = 0;
  for (let k = 0; k < N_LAMBDA; k++) {
    const t = T[k];
    X += WX[k] * t;
    Y += WY[k] * t;
    Z += WZ[k] * t;
  }
  out[0] = X;
  out[1] = Y;
  out[2] = Z;
}

/** XYZ (D65, Y white = 1) → linear sRGB, in place on out[0..2], clamped to [0, 1]. */
export function xyzToLinearSrgb(xyz: ArrayLike<number>, out: Float64Array | number[]): void {
  const X = xyz[0];
  const Y = xyz[1];
  const Z = xyz[2];
  out[0] = clamp01(3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z);
  out[1] = clamp01(-0.969266 * X + 1.8760108 * Y + 0.041556 * Z);
  out[2] = clamp01(0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z);
}

// The sRGB transfer function and hex conversions are the model's one implementation.
export { linearToSrgb as encodeSrgb, srgbToLinear as decodeSrgb, hexToLinear, linearToHex } from '../liquid/math/srgb';

function clamp01(v: number): number {
  return v > 0 ? (Math.min(v , 1)) : 0;
}
