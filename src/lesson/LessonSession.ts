// One learner doing one lesson, for the app to drive (issue 6 "in the app"): it owns the
// player, the notebook and the tracker. The app builds its bench from `experiment` (the
// apparatus with the learner's unknowns, without the script), then calls `drop()` whenever a
// dropper releases a drop and `sample(report)` a few times a second with the lab's report
// (ExperimentRun.report() or the browser test hook's worldReport); the panels subscribe to
// `player` and `notebook`.

import type { Experiment } from '../experiment/index';
import { LabTracker } from './LabTracker';
import { LessonPlayer, type PlayerOptions } from './LessonPlayer';
import { type Lesson, lessonExperiment } from './load';
import { Notebook } from './Notebook';
import type { LabReportLike } from './observation';

export class LessonSession {
  readonly player: LessonPlayer;
  readonly notebook: Notebook;
  readonly tracker: LabTracker;
  /** the bench for this learner: apparatus with their unknowns set, no script actions */
  readonly experiment: Experiment;

  constructor(lesson: Lesson, opts: PlayerOptions & { player?: LessonPlayer } = {}) {
    this.notebook = opts.notebook ?? new Notebook();
    this.player = opts.player ?? new LessonPlayer(lesson, { ...opts, notebook: this.notebook });
    this.tracker = new LabTracker({ notebook: this.notebook });
    this.experiment = lessonExperiment(lesson, this.player.unknowns, false);
  }

  /** A dropper released a drop of `volume_mL` at lab time `t_s`. */
  drop(t_s: number, dropper: string, volume_mL: number): void {
    this.tracker.drop(t_s, dropper, volume_mL);
  }

  /** The lab's current report: updates the event log and notebook, then checks the step. */
  sample(report: LabReportLike): void {
    this.tracker.sample(report);
    this.player.observe(this.tracker.observe(report));
  }
}
