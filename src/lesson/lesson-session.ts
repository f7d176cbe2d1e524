// One learner doing one lesson (or exploring freely) on a running LabModel:
// the one session class, the same headless (playThrough, `meniscus lesson`) and in the
// browser (the app's panels and VR board subscribe to it). It owns the player, the notebook
// and the tracker; it hears the model's drops, and every SAMPLE_EVERY_S of lab time — at the
// model's fixed steps that are multiples of sampleEvery(dt), so headless, in the browser and
// with the model on a worker it samples at the same steps — it reads the model's typed report,
// updates the event log and notebook, and checks the current step. In the browser the model may
// run in a worker: the session hears it through a SessionSource (src/app/model-host), whose
// reports were taken at those steps on the model's thread.

import type { DropListener } from '../lab/lab-model';
import { LabTracker } from './lab-tracker';
import { LessonPlayer, type PlayerOptions } from './lesson-player';
import type { Lesson } from './load';
import { Notebook } from './notebook';
import type { LabReportLike } from './observation';

/** how often the checks run, s of lab time */
export const SAMPLE_EVERY_S = 0.25;

/** What a session hears: the model's drops and its reports at the sampled steps (a LabModel, or the app's model host). */
export interface SessionSource {
  readonly dt: number;
  onDrop(l: DropListener): () => void;
  /** calls `l` with the report at every fixed step that is a multiple of `every` */
  onSample(every: number, l: (r: LabReportLike) => void): () => void;
  /** the report now (the latest, from another thread) */
  report(): LabReportLike;
}

/** The fixed steps between two samples of a model stepping `dt` s: the model's steps that are multiples of it are sampled. */
export function sampleEvery(dt: number): number {
  return Math.max(1, Math.round(SAMPLE_EVERY_S / dt));
}

export class LessonSession {
  readonly notebook: Notebook;
  readonly tracker: LabTracker;
  /** null: free exploration (the notebook still logs) */
  readonly player: LessonPlayer | null;
  private readonly off: (() => void)[] = [];

  constructor(
    readonly model: SessionSource,
    readonly lesson: Lesson | null,
    opts: PlayerOptions & { player?: LessonPlayer } = {},
  ) {
    this.notebook = opts.notebook ?? new Notebook();
    this.player = opts.player ?? (lesson ? new LessonPlayer(lesson, { ...opts, notebook: this.notebook }) : null);
    this.tracker = new LabTracker({ notebook: this.notebook });
    this.off.push(
      model.onDrop((t, id, v) => this.tracker.drop(t, id, v)),
      model.onSample(sampleEvery(model.dt), (r) => this.sample(r)),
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
    this.sample();
  }

  /** Stops listening to the model. */
  detach(): void {
    for (const f of this.off.splice(0)) f();
  }
}
