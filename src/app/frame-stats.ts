// Rolling frame timings: the main thread's JS ms per frame (input, the model's steps while it
// runs in this thread, view sync, HUD, access), the model's share of it, and the frame
// interval. Fixed-size rings, no allocation per frame.

export class Ring {
  private readonly buf: Float64Array;
  private n = 0;
  private i = 0;
  constructor(size: number) {
    this.buf = new Float64Array(size);
  }
  push(v: number): void {
    this.buf[this.i] = v;
    this.i = (this.i + 1) % this.buf.length;
    this.n = Math.min(this.n + 1, this.buf.length);
  }
  values(): number[] {
    return Array.from(this.buf.subarray(0, this.n));
  }
  clear(): void {
    this.n = 0;
    this.i = 0;
  }
}

export function quantile(values: number[], q: number): number {
  if (!values.length) return 0;
  const s = [...values].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
}

export class FrameStats {
  readonly js = new Ring(600);
  readonly frame = new Ring(600);
  /** the part of js that is not world.advance: input, prop and view sync, HUD, ms */
  readonly view = new Ring(600);
  /** the model's own time per frame on its worker, ms (empty while the model runs in this thread: then it is js − view) */
  readonly model = new Ring(600);
  /** world steps taken per frame */
  readonly steps = new Ring(600);
  frames = 0;
  /** the first frame, ms after the lab was built, and after the page's navigation began (performance.now()) */
  firstFrameAt = 0;
  firstFrameSinceNavigation = 0;

  summary(): {
    frames: number;
    js_ms_median: number;
    js_ms_p95: number;
    view_ms_median: number;
    view_ms_p95: number;
    model_ms_median: number;
    model_ms_p95: number;
    steps_per_frame_median: number;
    frame_ms_median: number;
    frame_ms_p95: number;
    first_frame_ms: number;
    first_frame_since_navigation_ms: number;
  } {
    const js = this.js.values();
    const fr = this.frame.values();
    const vw = this.view.values();
    // js and view are pushed together each frame, so the same index is the same frame: the
    // model's time in that frame is what js has beyond the rest
    const worker = this.model.values();
    const model = worker.length ? worker : js.map((v, i) => v - vw[i]);
    return {
      model_ms_median: quantile(model, 0.5),
      model_ms_p95: quantile(model, 0.95),
      view_ms_median: quantile(vw, 0.5),
      view_ms_p95: quantile(vw, 0.95),
      steps_per_frame_median: quantile(this.steps.values(), 0.5),
      frames: this.frames,
      js_ms_median: quantile(js, 0.5),
      js_ms_p95: quantile(js, 0.95),
      frame_ms_median: quantile(fr, 0.5),
      frame_ms_p95: quantile(fr, 0.95),
      first_frame_ms: this.firstFrameAt,
      first_frame_since_navigation_ms: this.firstFrameSinceNavigation,
    };
  }
}
