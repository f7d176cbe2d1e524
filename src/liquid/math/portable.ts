// Portable elementary functions, so the physics is the same bit for bit everywhere: exp, log, pow,
// sin, cos, tan, atan, atan2, acos, tanh, cbrt and hypot built only from +, −, ×, ÷, sqrt, floor and
// exact power-of-two scaling, which IEEE 754 makes the same on every engine. Math.sin & co.
// are not: Node 20's V8 and Chromium's differ in the last bit for about one input in ten
// (measured: sin, cos, exp, log, pow, atan2, acos, tanh all differ), so a model that used them
// would replay a browser session headless only approximately. Everything on the model's path
// (src/liquid, the pose tracks of src/experiment) uses these instead. Accuracy: within a few
// units in the last place of the correctly rounded result (tests/liquid/portable-math.test.ts
// checks them against Math.*). Range reduction (Cody–Waite, the constants of fdlibm) keeps
// sin and cos that accurate for |x| < 1e6 rad, far beyond anything the lab turns through.

const f64 = new Float64Array(1);
const u32 = new Uint32Array(f64.buffer);
// little-endian on every platform the lab runs on: u32[1] is the high word
const HI = 1;

/** 2^k for integer k in [−1022, 1023], exactly. */
function pow2(k: number): number {
  u32[HI] = (k + 1023) << 20;
  u32[1 - HI] = 0;
  return f64[0];
}

/** x · 2^k, exactly (also into and out of the subnormal range). */
function scale(x: number, k: number): number {
  if (k > 1023) return x * pow2(1023) * pow2(k - 1023);
  if (k < -1022) return x * pow2(-1022) * pow2(Math.max(-1022, k + 1022));
  return x * pow2(k);
}

const LN2_HI = 0.6931471803691238;
const LN2_LO = 1.9082149292705877e-10;
const INV_LN2 = Math.LOG2E;

export function exp(x: number): number {
  if (Number.isNaN(x)) return x;
  if (x > 709.782712893384) return Infinity;
  if (x < -745.1332191019412) return 0;
  const k = Math.floor(x * INV_LN2 + 0.5);
  const hi = x - k * LN2_HI;
  const r = hi - k * LN2_LO;
  // e^r for |r| ≤ 0.35: Taylor to r^14 (remainder < 1e-19)
  let p = 1 / 87178291200;
  p = p * r + 1 / 6227020800;
  p = p * r + 1 / 479001600;
  p = p * r + 1 / 39916800;
  p = p * r + 1 / 3628800;
  p = p * r + 1 / 362880;
  p = p * r + 1 / 40320;
  p = p * r + 1 / 5040;
  p = p * r + 1 / 720;
  p = p * r + 1 / 120;
  p = p * r + 1 / 24;
  p = p * r + 1 / 6;
  p = p * r + 0.5;
  const e = 1 + (r + r * r * p);
  return scale(e, k);
}

const SQRT_HALF = Math.SQRT1_2;

export function log(x: number): number {
  if (Number.isNaN(x) || x < 0) return Number.NaN;
  if (x === 0) return -Infinity;
  if (x === Infinity) return x;
  let e = 0;
  if (x < 2.2250738585072014e-308) {
    x *= 18014398509481984; // 2^54
    e = -54;
  }
  f64[0] = x;
  const hx = u32[HI];
  e += (hx >>> 20) - 1023;
  u32[HI] = (hx & 0x000fffff) | 0x3ff00000; // mantissa in [1, 2)
  let m = f64[0];
  if (m > 2 * SQRT_HALF) {
    m *= 0.5;
    e += 1;
  }
  // log m = 2 atanh s, s = (m − 1)/(m + 1), |s| ≤ 0.172
  const f = m - 1;
  const s = f / (2 + f);
  const z = s * s;
  let q = 1 / 25;
  q = q * z + 1 / 23;
  q = q * z + 1 / 21;
  q = q * z + 1 / 19;
  q = q * z + 1 / 17;
  q = q * z + 1 / 15;
  q = q * z + 1 / 13;
  q = q * z + 1 / 11;
  q = q * z + 1 / 9;
  q = q * z + 1 / 7;
  q = q * z + 1 / 5;
  q = q * z + 1 / 3;
  const hfsq = 0.5 * f * f;
  // log(1 + f) = f − f²/2 + s (f²/2 + R), R = 2 s² q (fdlibm's arrangement, for accuracy)
  const R = 2 * z * q;
  const lm = f - (hfsq - s * (hfsq + R));
  return e * LN2_HI + (lm + e * LN2_LO);
}

/** x^n for a whole n, |n| ≤ 64, by repeated squaring. */
function powInt(x: number, n: number): number {
  let r = 1;
  let b = x;
  let k = Math.abs(n);
  while (k > 0) {
    if (k & 1) r *= b;
    b *= b;
    k >>= 1;
  }
  return n < 0 ? 1 / r : r;
}

/**
 * x^y. Whole y (|y| ≤ 64) by squaring and half-whole y as x^n·√x, both within a few ulp;
 * other y as e^(y ln x), within about |y ln x| + 4 ulp (the lab's other exponents are small).
 */
export function pow(x: number, y: number): number {
  if (y === 0) return 1;
  if (Number.isNaN(x) || Number.isNaN(y)) return Number.NaN;
  if (Number.isInteger(y) && Math.abs(y) <= 64) return powInt(x, y);
  if (x < 0) {
    if (!Number.isInteger(y)) return Number.NaN;
    const r = pow(-x, y);
    return y % 2 === 0 ? r : -r;
  }
  if (x === 0) return y > 0 ? 0 : Infinity;
  if (x === Infinity) return y > 0 ? Infinity : 0;
  const twice = 2 * y;
  if (Number.isInteger(twice) && Math.abs(y) <= 64) {
    const r = powInt(x, Math.floor(y)) * Math.sqrt(x);
    return r;
  }
  return exp(y * log(x));
}

// π/2 in three parts (fdlibm's pio2_1, pio2_2, pio2_3 and their tails)
const PIO2_1 = 1.5707963267341256;
const PIO2_2 = 6.077100506303966e-11;
const PIO2_3 = 2.0222662487111665e-21;
const INV_PIO2 = 2 / Math.PI;

let quadrant = 0;

const TWO_PI = 2 * Math.PI;

/** x − n·π/2 with n the nearest integer (into `quadrant`); beyond 1e6 rad first x mod 2π (exact), at a phase error of x·1e−16. */
function reduce(x: number): number {
  if (Math.abs(x) > 1e6) x %= TWO_PI;
  const n = Math.floor(x * INV_PIO2 + 0.5);
  quadrant = ((n % 4) + 4) % 4;
  return x - n * PIO2_1 - n * PIO2_2 - n * PIO2_3;
}

/** sin on [−π/4, π/4]: Taylor to r^19 */
function kSin(r: number): number {
  const z = r * r;
  let p = -1 / 121645100408832000;
  p = p * z + 1 / 355687428096000;
  p = p * z - 1 / 1307674368000;
  p = p * z + 1 / 6227020800;
  p = p * z - 1 / 39916800;
  p = p * z + 1 / 362880;
  p = p * z - 1 / 5040;
  p = p * z + 1 / 120;
  p = p * z - 1 / 6;
  return r + r * z * p;
}

/** cos on [−π/4, π/4]: Taylor to r^20 */
function kCos(r: number): number {
  const z = r * r;
  let p = 1 / 2432902008176640000;
  p = p * z - 1 / 6402373705728000;
  p = p * z + 1 / 20922789888000;
  p = p * z - 1 / 87178291200;
  p = p * z + 1 / 479001600;
  p = p * z - 1 / 3628800;
  p = p * z + 1 / 40320;
  p = p * z - 1 / 720;
  p = p * z + 1 / 24;
  const hz = 0.5 * z;
  const w = 1 - hz;
  return w + (1 - w - hz + z * z * p);
}

export function sin(x: number): number {
  if (!Number.isFinite(x)) return Number.NaN;
  if (Math.abs(x) <= 0.7853981633974483) return kSin(x);
  const r = reduce(x);
  switch (quadrant) {
    case 0:
      return kSin(r);
    case 1:
      return kCos(r);
    case 2:
      return -kSin(r);
    default:
      return -kCos(r);
  }
}

export function cos(x: number): number {
  if (!Number.isFinite(x)) return Number.NaN;
  if (Math.abs(x) <= 0.7853981633974483) return kCos(x);
  const r = reduce(x);
  switch (quadrant) {
    case 0:
      return kCos(r);
    case 1:
      return -kSin(r);
    case 2:
      return -kCos(r);
    default:
      return kSin(r);
  }
}

const PI = Math.PI;
const PI_2 = Math.PI / 2;
const PI_6 = Math.PI / 6;
const SQRT3 = 1.7320508075688772;
const TAN_PI_12 = 0.2679491924311227;

/** atan on [−tan(π/12), tan(π/12)]: Taylor to t^29 */
function kAtan(t: number): number {
  const z = t * t;
  let p = -1 / 29;
  p = p * z + 1 / 27;
  p = p * z - 1 / 25;
  p = p * z + 1 / 23;
  p = p * z - 1 / 21;
  p = p * z + 1 / 19;
  p = p * z - 1 / 17;
  p = p * z + 1 / 15;
  p = p * z - 1 / 13;
  p = p * z + 1 / 11;
  p = p * z - 1 / 9;
  p = p * z + 1 / 7;
  p = p * z - 1 / 5;
  p = p * z + 1 / 3;
  return t - t * z * p;
}

export function atan(x: number): number {
  if (Number.isNaN(x)) return x;
  const neg = x < 0;
  let a = Math.abs(x);
  let base = 0;
  let flip = false;
  if (a > 1) {
    a = 1 / a;
    flip = true;
  }
  if (a > TAN_PI_12) {
    a = (a * SQRT3 - 1) / (a + SQRT3);
    base = PI_6;
  }
  let r = base + kAtan(a);
  if (flip) r = PI_2 - r;
  return neg ? -r : r;
}

export function atan2(y: number, x: number): number {
  if (Number.isNaN(x) || Number.isNaN(y)) return Number.NaN;
  if (y === 0) {
    if (x > 0 || Object.is(x, 0)) return y;
    return Object.is(y, -0) ? -PI : PI;
  }
  if (x === 0) return y > 0 ? PI_2 : -PI_2;
  if (!Number.isFinite(x) || !Number.isFinite(y)) {
    if (!Number.isFinite(x) && !Number.isFinite(y)) {
      const q = x > 0 ? PI / 4 : (3 * PI) / 4;
      return y > 0 ? q : -q;
    }
    if (!Number.isFinite(y)) return y > 0 ? PI_2 : -PI_2;
    return x > 0 ? (y > 0 ? 0 : -0) : y > 0 ? PI : -PI;
  }
  const t = atan(Math.abs(y / x));
  if (x > 0) return y > 0 ? t : -t;
  return y > 0 ? PI - t : t - PI;
}

/** acos on [−1, 1] (NaN outside). */
export function acos(x: number): number {
  if (Number.isNaN(x) || x > 1 || x < -1) return Number.NaN;
  if (x === -1) return PI;
  return 2 * atan(Math.sqrt((1 - x) / (1 + x)));
}

/** e^x − 1 for |x| ≤ 1.1 without the cancellation of exp(x) − 1: Taylor to x^20. */
function expm1Small(x: number): number {
  let p = 1 / 2432902008176640000;
  for (let k = 19; k >= 2; k--) p = p * x + FACT_INV[k];
  return x + x * x * p;
}

/** 1/k! for k = 0..19 */
const FACT_INV = (() => {
  const a = [1];
  for (let k = 1; k < 20; k++) a.push(a[k - 1] / k);
  return a;
})();

export function tanh(x: number): number {
  if (Number.isNaN(x)) return x;
  const a = Math.abs(x);
  if (a > 22) return x > 0 ? 1 : -1;
  let r: number;
  if (a < 0.55) {
    const m = expm1Small(2 * a);
    r = m / (m + 2);
  } else r = 1 - 2 / (exp(2 * a) + 1);
  return x < 0 ? -r : r;
}

/** √(x² + y² [+ z² + w²]) (no overflow guard: lab lengths are far from 1e154). */
export function hypot(x: number, y: number, z = 0, w = 0): number {
  return Math.sqrt(x * x + y * y + z * z + w * w);
}

export function tan(x: number): number {
  return sin(x) / cos(x);
}

/** ∛x: e^(ln|x|/3) polished by one Newton step. */
export function cbrt(x: number): number {
  if (x === 0 || !Number.isFinite(x)) return x;
  const a = Math.abs(x);
  let y = exp(log(a) / 3);
  y -= (y * y * y - a) / (3 * y * y);
  return x < 0 ? -y : y;
}
