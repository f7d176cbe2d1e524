// `meniscus lesson FILE [--json] [--seed S] [--until S]`: plays a lesson headless through its
// own script on the learner's bench — the same LabModel, ScriptDriver and LessonSession the
// browser's ?lesson=…&replay=N uses (src/lesson/lesson-bench.ts) — then gives the script's
// answers, and prints the lesson's result and the lab's report. A teacher checks that a new
// lesson can be completed; the browser test compares this report with the browser's, bit for
// bit. Exit codes: 0 played (passed or not), 2 an invalid file or argument, 1 anything else.

import { ExperimentError } from '../experiment/index';
import { parseLesson, playThrough } from '../lesson/index';
import { readTextFile } from './read-text';

export interface LessonArgs {
  json: boolean;
  /** the learner's seed for the hidden unknowns (default, as in the browser without an LMS: "guest") */
  seed?: string;
  /** lab time to run to, s (default: the script's end) */
  until?: number;
}

/** A learner seed: what an LMS id or a teacher's ?seed= looks like. */
const SEED = /^[A-Za-z0-9_.:@-]{1,128}$/;

export function lessonMain(file: string, a: LessonArgs, out: (s: string) => void, err: (s: string) => void): number {
  if (a.seed !== undefined && !SEED.test(a.seed)) {
    err(`--seed: expected 1 to 128 letters, digits or _ . : @ -, got ${JSON.stringify(a.seed)}\n`);
    return 2;
  }
  const text = readTextFile(file, err);
  if (text === null) return 2;
  try {
    const lesson = parseLesson(text, file);
    const r = playThrough(lesson, { seed: a.seed, until_s: a.until });
    const report = r.model.report();
    const s = r.state;
    const result = { lesson: lesson.id, seed: a.seed ?? 'guest', status: s.status, score: s.score, steps_done: s.steps.filter((x) => x.done).length, steps: s.steps.length, step_times: s.steps.map((x) => [x.id, x.done, x.completedAt_s]), pending: r.pending, unknowns: r.player.unknowns };
    if (a.json) out(`${JSON.stringify({ result, report }, null, 2)}\n`);
    else {
      out(`${lesson.id}: ${s.status}, score ${s.score.raw}/${s.score.max}, ${result.steps_done}/${result.steps} steps at ${report.time_s.toFixed(2)} s\n`);
      if (r.pending) out(`  first unfinished step: ${r.pending}\n`);
    }
    return 0;
  } catch (e) {
    if (e instanceof ExperimentError) {
      err(`${e.message}\n`);
      return 2;
    }
    err(`meniscus: ${(e as Error).stack ?? String(e)}\n`);
    return 1;
  }
}
