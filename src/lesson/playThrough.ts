// A lesson's headless play-through (issue 6, tests): the lesson's `script` actions run through
// ExperimentRun on the learner's bench; every `sampleEvery_s` the LabTracker samples the report
// and the LessonPlayer checks the current step, as the browser does with the live lab. Then
// the script's answers are given. The result says whether the lesson was completed.

import { ExperimentRun } from '../lab/experiment-run';
import { LabTracker } from './LabTracker';
import { LessonPlayer, type PlayerState } from './LessonPlayer';
import { type Lesson, lessonExperiment } from './load';
import { Notebook } from './Notebook';

export interface PlayThroughOptions {
  seed?: string;
  /** how often the checks run, s of lab time (default 0.25) */
  sampleEvery_s?: number;
  /** answer questions with the script's answers (default true) */
  answer?: boolean;
  /** answers to give instead of the script's, by question id */
  answers?: Readonly<Record<string, number | string>>;
}

export interface PlayThroughResult {
  player: LessonPlayer;
  notebook: Notebook;
  tracker: LabTracker;
  run: ExperimentRun;
  state: PlayerState;
  /** why the first unfinished step is not done, or null */
  pending: string | null;
}

export function playThrough(lesson: Lesson, opts: PlayThroughOptions = {}): PlayThroughResult {
  const notebook = new Notebook();
  const player = new LessonPlayer(lesson, { seed: opts.seed, notebook });
  const tracker = new LabTracker({ notebook });
  const run = new ExperimentRun(lessonExperiment(lesson, player.unknowns, true));
  const events = run.compiled.events;
  const dt = run.world.dt;
  const every = Math.max(1, Math.round((opts.sampleEvery_s ?? 0.25) / dt));
  let next = 0;
  let report = run.report();
  tracker.sample(report);
  player.observe(tracker.observe(report));
  const steps = Math.round(run.untilS / dt);
  for (let i = 1; i <= steps; i++) {
    const t = run.time + dt;
    // the drops ExperimentRun fires in this step, for the event log
    while (next < events.length && events[next].t <= t) {
      const e = events[next++];
      if (e.kind === 'drop') tracker.drop(e.t, e.dropper, e.volume * 1e6);
    }
    run.step();
    if (i % every === 0 || i === steps) {
      report = run.report();
      tracker.sample(report);
      player.observe(tracker.observe(report));
    }
  }
  const pending = player.pendingReason(tracker.observe(report));
  if (opts.answer !== false) {
    const given = new Map<string, number | string>();
    for (const a of lesson.data.script.answers ?? []) given.set(a.question, typeof a.value === 'object' ? player.unknowns[a.value.unknown] : a.value);
    for (const [k, v] of Object.entries(opts.answers ?? {})) given.set(k, v);
    for (const [q, v] of given) player.answer(q, v);
  }
  return { player, notebook, tracker, run, state: player.state, pending };
}
