// A lesson's bench and script as the lab model runs them: the learner's apparatus
// (the lesson's experiment with their unknowns, without the script) laid out as the app's
// bench, and the lesson's own script as a ScriptDriver. The browser (?lesson, ?replay), the
// headless play-through and `meniscus lesson` build both here, so a lesson replays the same
// bits wherever it runs.

import { compileExperiment } from '../experiment/index';
import { benchModel, experimentLayout, type BenchLayout } from '../lab/bench-layout';
import type { LabModel } from '../lab/lab-model';
import { ScriptDriver } from '../lab/script-driver';
import { type Lesson, lessonExperiment } from './load';

/** The learner's bench for a lesson: its apparatus with these unknowns, as the app lays it out. */
export function lessonLayout(lesson: Lesson, unknowns: Readonly<Record<string, number>>): BenchLayout {
  return experimentLayout(lesson.id, lessonExperiment(lesson, unknowns, false));
}

export function lessonModel(lesson: Lesson, unknowns: Readonly<Record<string, number>>): LabModel {
  return benchModel(lessonLayout(lesson, unknowns));
}

/** The lesson's script (its `script` actions) driving a model with fixed step `dt`. */
export function lessonScript(lesson: Lesson, unknowns: Readonly<Record<string, number>>, dt: number): ScriptDriver {
  return new ScriptDriver(compileExperiment(lessonExperiment(lesson, unknowns, true)), dt);
}
