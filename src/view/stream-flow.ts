// How much liquid is flowing in each stream, estimated from the particles in flight alone (the
// view never asks the model): particles of one origin (a container's lip, or the tap and the
// droppers) that left at a steady rate n have vertical speeds spread over g·T for a flight of
// T seconds, so n ≈ N·g / (vy_max − vy_min) and the flow Q = n·(mean volume). A burst (all its
// particles within one fixed step: a drop from a dropper) has no spread and counts as no
// stream. Smoothed over a few frames. Units: m³/s, m/s, s. No allocation per frame.

export const GRAVITY = 9.81;
/** the model's fixed step, s (src/liquid/clock.ts): particles leave in groups once per step */
export const STEP_S = 1 / 120;

export class StreamFlow {
  /** flow per origin slot (slot = origin + 1; slot 0 is the tap and the droppers), m³/s */
  readonly q: Float64Array;
  /** the newest particle's vertical speed per slot, m/s (its age is ≈ 0) */
  readonly vyNewest: Float64Array;
  private readonly n: Float64Array;
  private readonly vol: Float64Array;
  private readonly vyMin: Float64Array;

  constructor(readonly slots: number) {
    this.q = new Float64Array(slots);
    this.vyNewest = new Float64Array(slots);
    this.n = new Float64Array(slots);
    this.vol = new Float64Array(slots);
    this.vyMin = new Float64Array(slots);
  }

  /** the slot of a particle's origin, clamped into range */
  slot(origin: number): number {
    const s = origin + 1;
    return s < 0 || s >= this.slots ? 0 : s;
  }

  begin(): void {
    this.n.fill(0);
    this.vol.fill(0);
    this.vyNewest.fill(Number.NEGATIVE_INFINITY);
    this.vyMin.fill(Number.POSITIVE_INFINITY);
  }

  add(slot: number, vy: number, vol: number): void {
    this.n[slot]++;
    this.vol[slot] += vol;
    if (vy > this.vyNewest[slot]) this.vyNewest[slot] = vy;
    if (vy < this.vyMin[slot]) this.vyMin[slot] = vy;
  }

  /** Closes the frame: the new estimate is blended in with weight `blend` (0..1]. */
  end(blend = 0.35): void {
    for (let s = 0; s < this.slots; s++) {
      let now = 0;
      const span = (this.vyNewest[s] - this.vyMin[s]) / GRAVITY; // seconds of emission in flight
      if (this.n[s] >= 3 && span > 1.5 * STEP_S) now = this.vol[s] / span;
      this.q[s] += (now - this.q[s]) * (now === 0 ? 0.6 : blend);
      if (this.q[s] < 1e-9) this.q[s] = now === 0 ? 0 : this.q[s];
    }
  }
}

/** 0 at a drip, 1 at a continuous stream: between 1 and 2 mL/s a thin stream beads up into drops. */
export function streamWeight(q: number): number {
  const t = Math.min(1, Math.max(0, (q - 1e-6) / 1e-6));
  return t * t * (3 - 2 * t);
}
