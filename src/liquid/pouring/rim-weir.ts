// Outflow over the rim of a container (MODEL.md §1, pouring): the sharp-crested weir
// law applied to each element of the rim (or spout edge) and integrated along its wetted part,
//   Q(s) = C_d · (2/3)·√(2g) · ∮ max(0, s − e(φ))^{3/2} dl_h(φ)
// where e(φ) = n·p(φ) is the world height of the rim point at local azimuth φ (plane offset,
// n = world up seen from the container), s the free surface's plane offset, and dl_h the
// horizontal length of the rim element (its tangent's part perpendicular to n). At a slight
// tilt only the lowest few degrees of the rim are wetted (a thin stream); tipped steeply, or
// filled past the brim upright, the whole rim is (a gush, or an overflow all round).
// The rim is sampled once per shape (RIM_SAMPLES points, denser across a spout's notch); the
// tilt-dependent heights and lengths once per tilt. Units: m, m³/s.

import type { ContainerShape } from '../geometry/shape';
import { lipHeight } from '../geometry/shape';
import { GRAVITY, WEIR_DISCHARGE_COEFF } from './weir';
import { cos, sin } from '../math/portable';

/** samples around a plain rim */
export const RIM_SAMPLES = 96;
/** extra samples across a spout's notch */
const SPOUT_SAMPLES = 24;

export class RimWeir {
  /** samples: local azimuth, cos, sin, lip height above the inside bottom (m), angular weight (rad) */
  readonly phi: Float64Array;
  readonly cos: Float64Array;
  readonly sin: Float64Array;
  readonly lipY: Float64Array;
  readonly dPhi: Float64Array;
  /** per tilt: each sample's plane offset e (m) and horizontal rim length (m) */
  readonly e: Float64Array;
  readonly len: Float64Array;
  /** per evaluation: each sample's share of the flow, cumulative (0..Q), for the stream's emitter */
  readonly cum: Float64Array;
  readonly count: number;
  readonly radius: number;
  private readonly coeff: number;
  private nx = Number.NaN;
  private ny = Number.NaN;
  private nz = Number.NaN;
  /** the lowest rim height (plane offset) at the current tilt, m */
  lowest = 0;
  /** the lowest and highest heights of the plain rim (outside a spout's notch), m */
  lowestPlain = 0;
  highestPlain = 0;
  private readonly plain: Uint8Array;

  constructor(shape: ContainerShape, g = GRAVITY) {
    const r = shape.profile.radiusAt(shape.profile.height);
    this.radius = r;
    this.coeff = WEIR_DISCHARGE_COEFF * (2 / 3) * Math.sqrt(2 * g);
    const phis: number[] = [];
    const sp = shape.spout;
    for (let i = 0; i < RIM_SAMPLES; i++) {
      const p = ((i + 0.5) / RIM_SAMPLES) * 2 * Math.PI;
      if (sp && angularDistance(p, sp.azimuth) < sp.halfWidth) continue;
      phis.push(p);
    }
    if (sp) for (let i = 0; i < SPOUT_SAMPLES; i++) phis.push(sp.azimuth - sp.halfWidth + ((i + 0.5) / SPOUT_SAMPLES) * 2 * sp.halfWidth);
    phis.sort((a, b) => wrap(a) - wrap(b));
    const n = phis.length;
    this.count = n;
    this.phi = new Float64Array(n);
    this.cos = new Float64Array(n);
    this.sin = new Float64Array(n);
    this.lipY = new Float64Array(n);
    this.dPhi = new Float64Array(n);
    this.e = new Float64Array(n);
    this.len = new Float64Array(n);
    this.cum = new Float64Array(n);
    this.plain = new Uint8Array(n);
    for (let i = 0; i < n; i++) {
      const p = wrap(phis[i]);
      this.phi[i] = p;
      this.cos[i] = cos(p);
      this.sin[i] = sin(p);
      this.lipY[i] = lipHeight(shape, p);
      this.plain[i] = this.lipY[i] >= shape.profile.height ? 1 : 0;
    }
    // Each sample stands for the arc half-way to its neighbours.
    for (let i = 0; i < n; i++) {
      const prev = this.phi[(i + n - 1) % n];
      const next = this.phi[(i + 1) % n];
      this.dPhi[i] = 0.5 * (wrap(next - this.phi[i]) + wrap(this.phi[i] - prev));
    }
  }

  /** Sets the tilt (world up in the container's frame, a unit vector). */
  setTilt(nx: number, ny: number, nz: number): void {
    if (nx === this.nx && ny === this.ny && nz === this.nz) return;
    this.nx = nx;
    this.ny = ny;
    this.nz = nz;
    const r = this.radius;
    let lo = Number.POSITIVE_INFINITY;
    let pLo = Number.POSITIVE_INFINITY;
    let pHi = Number.NEGATIVE_INFINITY;
    for (let i = 0; i < this.count; i++) {
      const c = this.cos[i];
      const s = this.sin[i];
      const e = nx * r * c + ny * this.lipY[i] + nz * r * s;
      this.e[i] = e;
      if (e < lo) lo = e;
      if (this.plain[i]) {
        if (e < pLo) pLo = e;
        if (e > pHi) pHi = e;
      }
      // tangent (−sin, 0, cos): its part along n is t·n; the horizontal length is r·dφ·√(1 − (t·n)²)
      const tn = -s * nx + c * nz;
      this.len[i] = r * this.dPhi[i] * Math.sqrt(Math.max(0, 1 - tn * tn));
    }
    this.lowest = lo;
    this.lowestPlain = pLo;
    this.highestPlain = pHi;
  }

  /** The head over the lowest rim point (m) at which the rim passes flow q (m³/s), by bisection. */
  headFor(q: number): number {
    if (!(q > 0)) return 0;
    let a = 0;
    let b = 0.01;
    while (this.flow(this.lowest + b) < q && b < 1) b *= 2;
    for (let i = 0; i < 50; i++) {
      const m = 0.5 * (a + b);
      if (this.flow(this.lowest + m) < q) a = m;
      else b = m;
    }
    return b;
  }

  /** Flow over the rim with the free surface at plane offset s, m³/s (needs setTilt). */
  flow(s: number): number {
    let q = 0;
    for (let i = 0; i < this.count; i++) {
      const h = s - this.e[i];
      if (h > 0) q += h * Math.sqrt(h) * this.len[i];
    }
    return this.coeff * q;
  }

  /** Like flow(s), also filling `cum` with the running sum of each sample's flow (for the emitter). */
  flowProfile(s: number): number {
    let q = 0;
    for (let i = 0; i < this.count; i++) {
      const h = s - this.e[i];
      if (h > 0) q += this.coeff * h * Math.sqrt(h) * this.len[i];
      this.cum[i] = q;
    }
    return q;
  }

  /** The sample whose share of the flow holds fraction u ∈ [0, 1) of it (after flowProfile). */
  pick(u: number): number {
    const n = this.count;
    const target = u * this.cum[n - 1];
    let lo = 0;
    let hi = n - 1;
    while (lo < hi) {
      const m = (lo + hi) >> 1;
      if (this.cum[m] > target) hi = m;
      else lo = m + 1;
    }
    return lo;
  }
}

function wrap(a: number): number {
  const t = 2 * Math.PI;
  return ((a % t) + t) % t;
}

function angularDistance(a: number, b: number): number {
  const d = wrap(a - b);
  return d > Math.PI ? 2 * Math.PI - d : d;
}
