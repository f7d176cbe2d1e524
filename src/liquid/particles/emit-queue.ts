// Particles a source released while the particle pool was full (MODEL.md §1), so that drops
// do not vanish when the pool is full. Each waits here, in order, with its position, velocity,
// volume (m³) and tracer amounts, until the pool has room; meanwhile it counts as liquid in
// flight, so the world's conservation sees it and nothing is lost. Struct of arrays; it grows
// (doubling) only when more wait than ever before, never per step.

import type { ParticlePool } from './pool';

/** floats per entry: x y z vx vy vz vol */
const F = 7;

export class EmitQueue {
  readonly tracers: number;
  count = 0;
  private data: Float64Array;
  /** tracer concentrations per m³, K per entry */
  private conc: Float64Array;
  private readonly scratch: Float64Array;

  constructor(tracers: number, initial = 64) {
    this.tracers = tracers;
    this.scratch = new Float64Array(tracers);
    this.data = new Float64Array(initial * F);
    this.conc = new Float64Array(initial * tracers);
  }

  /** Queues one particle of `vol` m³ with tracer concentrations `conc` (per m³). */
  push(x: number, y: number, z: number, vx: number, vy: number, vz: number, vol: number, conc: ArrayLike<number>): void {
    if (this.count * F >= this.data.length) this.grow();
    const o = this.count * F;
    const d = this.data;
    d[o] = x;
    d[o + 1] = y;
    d[o + 2] = z;
    d[o + 3] = vx;
    d[o + 4] = vy;
    d[o + 5] = vz;
    d[o + 6] = vol;
    const K = this.tracers;
    for (let k = 0; k < K; k++) this.conc[this.count * K + k] = conc[k];
    this.count++;
  }

  /** Spawns waiting particles, oldest first, while the pool has room; returns how many. */
  release(pool: ParticlePool): number {
    if (this.count === 0 || pool.full) return 0;
    const K = this.tracers;
    const d = this.data;
    let n = 0;
    while (n < this.count && !pool.full) {
      const o = n * F;
      for (let k = 0; k < K; k++) this.scratch[k] = this.conc[n * K + k];
      pool.spawn(d[o], d[o + 1], d[o + 2], d[o + 3], d[o + 4], d[o + 5], d[o + 6], this.scratch);
      n++;
    }
    d.copyWithin(0, n * F, this.count * F);
    this.conc.copyWithin(0, n * K, this.count * K);
    this.count -= n;
    return n;
  }

  /** Volume waiting, m³. */
  totalVolume(): number {
    let s = 0;
    for (let i = 0; i < this.count; i++) s += this.data[i * F + 6];
    return s;
  }

  /** Adds the tracer amounts waiting (concentration × volume) to out[0..K). */
  addTracerTotals(out: Float64Array): void {
    const K = this.tracers;
    for (let i = 0; i < this.count; i++) {
      const v = this.data[i * F + 6];
      for (let k = 0; k < K; k++) out[k] += this.conc[i * K + k] * v;
    }
  }

  /** The waiting particles as plain numbers, for snapshots: 7 per entry (x y z vx vy vz vol) and K concentrations per m³. */
  toArrays(): { state: number[]; conc: number[] } {
    return { state: Array.from(this.data.subarray(0, this.count * F)), conc: Array.from(this.conc.subarray(0, this.count * this.tracers)) };
  }

  /** Forgets every waiting particle (a snapshot being restored). */
  clear(): void {
    this.count = 0;
  }

  /** Non-finite numbers held (for the world's nanCount). */
  nanCount(): number {
    let n = 0;
    for (let i = 0; i < this.count * F; i++) if (!Number.isFinite(this.data[i])) n++;
    return n;
  }

  private grow(): void {
    const data = new Float64Array(this.data.length * 2);
    data.set(this.data);
    this.data = data;
    const conc = new Float64Array(this.conc.length * 2);
    conc.set(this.conc);
    this.conc = conc;
  }
}
