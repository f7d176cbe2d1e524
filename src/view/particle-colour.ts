// The optical density (per RGB channel, through 2 cm) a particle carries: its dye channels plus
// Σ_j f_j·od_j over the primary solutions it is a mix of (tracer base + j is the volume of
// primary j), from a table the lab solves once. No per-particle chemistry solve.

import type { ParticlesView } from './model-types';

/** writes particle i's optical density into out[o..o+2] */
export function particleOD(p: ParticlesView, i: number, od: Float32Array | null, base: number, out: Float32Array, o: number): void {
  const K = p.tracers;
  const v = p.vol[i];
  const inv = v > 0 ? 1 / v : 0;
  const t = i * K;
  let r = K > 0 ? p.tracer[t] * inv : 0;
  let g = K > 1 ? p.tracer[t + 1] * inv : 0;
  let b = K > 2 ? p.tracer[t + 2] * inv : 0;
  if (od) {
    const nP = Math.min(od.length / 3, K - base);
    for (let j = 0; j < nP; j++) {
      const f = p.tracer[t + base + j] * inv;
      if (f === 0) continue;
      r += f * od[3 * j];
      g += f * od[3 * j + 1];
      b += f * od[3 * j + 2];
    }
  }
  out[o] = r;
  out[o + 1] = g;
  out[o + 2] = b;
}
