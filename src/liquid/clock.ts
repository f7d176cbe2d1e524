// The one clock: a frame's wall time turned into whole fixed steps through an
// accumulator, with the one frame clamp, so a hidden tab or a stall never takes a giant step
// and the physics never depends on the frame rate. The lab model (src/lab/lab-model.ts) runs
// every step of the app, the CLI and the replays through it. Units: s.

/** The most one frame may advance the model, s (before a replay's speed-up). */
export const MAX_FRAME_DT = 0.1;

export class FixedStepClock {
  private accumulator = 0;

  constructor(
    /** the fixed step, s */
    readonly dt: number,
  ) {}

  /** Calls `step` once per whole fixed step in min(frameDt, MAX_FRAME_DT) × speed; returns how many. */
  advance(frameDt: number, step: () => void, speed = 1): number {
    if (!(frameDt > 0) || !(speed > 0)) return 0;
    this.accumulator += Math.min(frameDt, MAX_FRAME_DT) * Math.min(speed, 64);
    let n = 0;
    while (this.accumulator >= this.dt) {
      step();
      this.accumulator -= this.dt;
      n++;
    }
    return n;
  }

  /** Drops the fraction of a step carried over (after a restore). */
  reset(): void {
    this.accumulator = 0;
  }
}
