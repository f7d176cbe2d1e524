// A lesson's headless play-through (for the tests and `meniscus lesson`): the lesson's script
// drives the learner's bench — the same LabModel and ScriptDriver the browser's ?replay uses
// (lesson-bench.ts) — while the LessonSession samples the model and checks each step, as it
// does in the browser. Then the script's answers are given. The result says whether the
// lesson was completed.

import type { LabModel } from '../lab/lab-model';
import type { LabTracker } from './lab-tracker';
import { LessonPlayer, type PlayerState } from './lesson-player';
import { lessonModel, lessonScript } from './lesson-bench';
import { LessonSession } from './lesson-session';
import type { Lesson } from './load';
import { Notebook } from './notebook';

export interface PlayThroughOptions {
  seed?: string;
  /** run until this lab time, s (default: the script's end) */
  until_s?: number;
  /** answer questions with the script's answers (default true) */
  answer?: boolean;
  /** answers to give instead of the script's, by question id */
  answers?: Readonly<Record<string, number | string>>;
}

export interface PlayThroughResult {
  player: LessonPlayer;
  notebook: Notebook;
  tracker: LabTracker;
  model: LabModel;
  state: PlayerState;
  /** why the first unfinished step is not done, or null */
  pending: string | null;
}

/** A script answer's value: a reading is written as a learner writes it, to 0.01 mL; a temperature rise to 0.1 °C, as a thermometer shows it. */
function scriptValue(player: LessonPlayer, v: number | string | { unknown: string } | { reading: string; at_step?: string; at_start?: true } | { temperature_rise: string }): number | string {
  if (typeof v !== 'object') return v;
  if ('unknown' in v) return player.unknowns[v.unknown];
  if ('temperature_rise' in v) return Math.round(player.temperatureRise(v.temperature_rise) * 10) / 10;
  return Math.round(player.reading(v) * 100) / 100;
}

export function playThrough(lesson: Lesson, opts: PlayThroughOptions = {}): PlayThroughResult {
  const notebook = new Notebook();
  const player = new LessonPlayer(lesson, { seed: opts.seed, notebook });
  const model = lessonModel(lesson, player.unknowns);
  const script = lessonScript(lesson, player.unknowns, model.dt);
  model.drive(script);
  const session = new LessonSession(model, lesson, { player, notebook });
  model.runUntil(opts.until_s ?? script.compiled.untilS);
  session.sample();
  const pending = player.pendingReason(session.tracker.observe(model.report()));
  if (opts.answer !== false) {
    const given = new Map<string, number | string>();
    for (const a of lesson.data.script.answers ?? []) given.set(a.question, scriptValue(player, a.value));
    for (const [k, v] of Object.entries(opts.answers ?? {})) given.set(k, v);
    for (const [q, v] of given) player.answer(q, v);
  }
  session.detach();
  return { player, notebook, tracker: session.tracker, model, state: player.state, pending };
}
