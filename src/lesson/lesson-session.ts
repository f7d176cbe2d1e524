// One learner doing one lesson (or exploring freely) on a running LabModel:
// the one session class, the same headless (playThrough, `meniscus lesson`) and in the
// browser (the app's panels and VR board subscribe to it). It owns the player, the notebook
// and the tracker; it hears the model's drops, and every SAMPLE_EVERY_S of lab time — counted
// in the model's fixed steps, so headless and browser sample at the same steps — it reads the
// model's typed report, updates the event log and notebook, and checks the current step.

import type { LabModel } from '../lab/lab-model';
import { LabTracker } from './lab-tracker';
import { LessonPlayer, type PlayerOptions } from './lesson-player';
import type { Lesson } from './load';
import { Notebook } from './notebook';
import type { LabReportLike } from './observation';

/** how often the checks run, s of lab time */
export const SAMPLE_EVERY_S = 0.25;

export class LessonSession {
  readonly notebook: Notebook;
  readonly tracker: LabTracker;
  /** null: free exploration (the notebook still logs) */
  readonly player: LessonPlayer | null;
  private readonly every: number;
  private k = 0;
  private readonly off: (() => void)[] = [];

  constructor(
    readonly model: LabModel,
    readonly lesson: Lesson | null,
    opts: PlayerOptions & { player?: LessonPlayer } = {},
  ) {
    this.notebook = opts.notebook ?? new Notebook();
    this.player = opts.player ?? (lesson ? new LessonPlayer(lesson, { ...opts, notebook: this.notebook }) : null);
    this.tracker = new LabTracker({ notebook: this.notebook });
    this.every = Math.max(1, Math.round(SAMPLE_EVERY_S / model.dt));
    this.off.push(
      model.onDrop((t, id, v) => this.tracker.drop(t, id, v)),
      model.onStep(() => {
        if (++this.k % this.every === 0) this.sample();
      }),
    );
    this.sample();
  }

  /** Reads the model's report now: the event log and notebook, then the current step's checks. */
  sample(report: LabReportLike = this.model.report()): void {
    this.tracker.sample(report);
    this.player?.observe(this.tracker.observe(report));
  }

  /**
   * "Start again", after the model itself was reset: the event log, the notebook and
   * the player's progress are cleared, then the reset bench is sampled as a fresh start.
   */
  restart(): void {
    this.tracker.reset();
    this.notebook.clear();
    this.player?.reset();
    this.k = 0;
    this.sample();
  }

  /** Stops listening to the model. */
  detach(): void {
    for (const f of this.off.splice(0)) f();
  }
}
