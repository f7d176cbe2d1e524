// Wall-clock timings of world steps, for the report's diagnostics (median, p99). Timing never
// feeds back into the state, so runs stay deterministic. A fixed ring buffer: no allocation.

export class StepTimer {
  private readonly samples: Float64Array;
  private n = 0;
  private readonly clock: () => number;
  /** the samples sorted, as of sample count sortedAt */
  private readonly sorted: Float64Array;
  private sortedAt = -1;

  constructor(size: number) {
    this.samples = new Float64Array(size);
    this.sorted = new Float64Array(size);
    const perf = (globalThis as { performance?: { now(): number } }).performance;
    this.clock = perf ? () => perf.now() : () => Date.now();
  }

  now(): number {
    return this.clock();
  }

  record(ms: number): void {
    this.samples[this.n % this.samples.length] = ms;
    this.n++;
  }

  /** The q-quantile (0..1) of the recorded step times, ms. Sorts a copy once per new sample
   * (a report asks for two quantiles, four times a second); allocates nothing. */
  quantile(q: number): number {
    const m = Math.min(this.n, this.samples.length);
    if (m === 0) return 0;
    if (this.sortedAt !== this.n) {
      this.sorted.set(this.samples.subarray(0, m));
      this.sorted.subarray(0, m).sort();
      this.sortedAt = this.n;
    }
    return this.sorted[Math.min(m - 1, Math.floor(q * (m - 1) + 0.5))];
  }
}
