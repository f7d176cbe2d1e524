// The lesson player model: which step the learner is on, the hints shown, the
// answers and their results, the score and pass/fail. No DOM: the desktop side panel, the VR
// panel and the LMS clients all follow it through `subscribe`. Feed it observations of the lab
// (`observe`) and the learner's actions (`showHint`, `answer`, `finish`). `snapshot()` and
// `LessonPlayer.restore()` carry the progress through an autosave.

import { z } from 'zod';
import { evaluateCheck } from './checks';
import { LessonStateError } from './errors';
import type { Lesson } from './load';
import type { Notebook } from './notebook';
import type { LabObservation } from './observation';
import type { Lang, LocalizedText, QuestionData } from './schema';
import { drawUnknowns } from './unknowns';

export type LessonStatus = 'in-progress' | 'passed' | 'failed';

export interface AnswerRecord {
  value: number | string;
  correct: boolean;
  attempts: number;
}

export interface PlayerState {
  lessonId: string;
  lang: Lang;
  mode: 'guided' | 'explore';
  /** the current step's index; steps.length when every step is done */
  stepIndex: number;
  steps: readonly { id: string; done: boolean; completedAt_s: number | null }[];
  /** hints shown, per step or question id */
  hints: Readonly<Record<string, number>>;
  answers: Readonly<Record<string, AnswerRecord>>;
  score: { raw: number; max: number; scaled: number };
  /** 0..1: steps done and questions settled over all of them */
  progress: number;
  /** every step done and every question settled */
  completed: boolean;
  status: LessonStatus;
  finished: boolean;
}

export type PlayerEvent =
  | { type: 'step-completed'; stepId: string; index: number; t_s: number }
  | { type: 'hint'; id: string; count: number }
  | { type: 'answered'; questionId: string; value: number | string; correct: boolean; attempts: number }
  | { type: 'finished'; passed: boolean; scaled: number; raw: number; max: number }
  | { type: 'language'; lang: Lang }
  | { type: 'reset' };

export type PlayerListener = (state: PlayerState, event: PlayerEvent | null) => void;

export interface PlayerOptions {
  /** the learner's seed for hidden unknowns (e.g. the LMS registration); default "guest" */
  seed?: string;
  lang?: Lang;
  notebook?: Notebook;
  /** the pass mark, 0..1, when the LMS gives one (cmi5 masteryScore, SCORM mastery_score); default the lesson's pass_at */
  passAt?: number;
}

const Snapshot = z.strictObject({
  v: z.literal(1),
  lessonId: z.string(),
  seed: z.string(),
  lang: z.enum(['ja', 'en']),
  done: z.record(z.string(), z.number()),
  hints: z.record(z.string(), z.number().int().min(0)),
  answers: z.record(z.string(), z.strictObject({ value: z.union([z.number(), z.string()]), correct: z.boolean(), attempts: z.number().int().min(1) })),
  finished: z.boolean(),
  /** the graduated glasses' readings when each step was done, and at the start, mL (absent in older saves) */
  readings: z.record(z.string(), z.record(z.string(), z.number())).optional(),
  readings_start: z.record(z.string(), z.number()).optional(),
  /** each glass's liquid temperature when first observed, °C (temperature_rise answers; absent in older saves) */
  temperatures_start: z.record(z.string(), z.number()).optional(),
});
export type PlayerSnapshot = z.infer<typeof Snapshot>;

export class LessonPlayer {
  readonly unknowns: Readonly<Record<string, number>>;
  readonly seed: string;
  /** the scaled score that passes, 0..1 */
  readonly passAt: number;
  private lang: Lang;
  private readonly done = new Map<string, number>();
  // null-prototype tables keyed by step and question ids
  private readonly hints: Record<string, number> = Object.create(null);
  private readonly answers: Record<string, AnswerRecord> = Object.create(null);
  private finished = false;
  private readonly listeners = new Set<PlayerListener>();
  private readonly notebook?: Notebook;
  private lastTime = 0;
  /** the graduated glasses' true readings at the last observation, and when each step was done, mL (reading answers) */
  private readonly readingsNow: Record<string, number> = Object.create(null);
  private readonly readingsAt: Record<string, Record<string, number>> = Object.create(null);
  private readingsStart: Record<string, number> | null = null;
  /** each glass's liquid temperature when first seen with liquid, and now, °C (temperature_rise answers) */
  private readonly temperaturesStart: Record<string, number> = Object.create(null);
  private readonly temperaturesNow: Record<string, number> = Object.create(null);

  constructor(
    readonly lesson: Lesson,
    opts: PlayerOptions = {},
  ) {
    this.seed = opts.seed ?? 'guest';
    this.lang = opts.lang ?? 'en';
    this.notebook = opts.notebook;
    this.passAt = opts.passAt !== undefined && opts.passAt >= 0 && opts.passAt <= 1 ? opts.passAt : lesson.data.score.pass_at;
    this.unknowns = drawUnknowns(lesson.unknowns, this.seed, lesson.id);
  }

  /** Calls `fn` now and after every change; returns the unsubscribe function. */
  subscribe(fn: PlayerListener): () => void {
    this.listeners.add(fn);
    fn(this.state, null);
    return () => this.listeners.delete(fn);
  }

  get language(): Lang {
    return this.lang;
  }

  setLanguage(lang: Lang): void {
    if (lang === this.lang) return;
    this.lang = lang;
    this.emit({ type: 'language', lang });
  }

  /** A lesson text in the current language. */
  text(t: LocalizedText): string {
    return t[this.lang];
  }

  get currentStep() {
    return this.lesson.steps.find((s) => !this.done.has(s.id)) ?? null;
  }

  /** Checks the current step (and any after it that already hold) against the lab. */
  observe(obs: LabObservation): void {
    this.lastTime = obs.time_s;
    const containers = obs.report.containers;
    for (const id of Object.keys(containers)) {
      const r = containers[id].reading_mL;
      if (typeof r === 'number') this.readingsNow[id] = r;
      const T = containers[id].temperature_C;
      if (typeof T === 'number') {
        this.temperaturesNow[id] = T;
        this.temperaturesStart[id] ??= T;
      }
    }
    this.readingsStart ??= Object.assign(Object.create(null), this.readingsNow);
    if (this.finished) return;
    for (let step = this.currentStep; step && evaluateCheck(step.check, obs).ok; step = this.currentStep) {
      this.done.set(step.id, obs.time_s);
      this.readingsAt[step.id] = Object.assign(Object.create(null), this.readingsNow);
      const index = this.lesson.steps.indexOf(step);
      this.notebook?.add({ t_s: obs.time_s, kind: 'step', detail: step.id });
      this.emit({ type: 'step-completed', stepId: step.id, index, t_s: obs.time_s });
    }
    this.finishIfComplete();
  }

  /** Why the current step is not done yet (for logs and tests), or null. */
  pendingReason(obs: LabObservation): string | null {
    const s = this.currentStep;
    return s ? (evaluateCheck(s.check, obs).reason ?? null) : null;
  }

  /** Reveals the next hint of the current step (or of a question); returns its text or null. */
  showHint(questionId?: string): string | null {
    const owner = questionId ? this.lesson.questions.find((q) => q.id === questionId) : this.currentStep;
    const list = owner?.hints ?? [];
    if (!owner || list.length === 0) return null;
    const n = this.hints[owner.id] ?? 0;
    if (n >= list.length) return this.text(list[list.length - 1]);
    this.hints[owner.id] = n + 1;
    this.notebook?.add({ t_s: this.lastTime, kind: 'hint', detail: `${owner.id}#${n + 1}` });
    this.emit({ type: 'hint', id: owner.id, count: n + 1 });
    return this.text(list[n]);
  }

  /** The hints shown so far for a step or question, in the current language. */
  hintsShown(id: string): string[] {
    const owner = this.lesson.steps.find((s) => s.id === id) ?? this.lesson.questions.find((q) => q.id === id);
    return (owner?.hints ?? []).slice(0, this.hints[id] ?? 0).map((h) => this.text(h));
  }

  /** Answers a question: a number (or numeric text, e.g. "0.１２") or a choice id. Returns whether it is right. */
  answer(questionId: string, value: number | string): boolean {
    const q = this.lesson.questions.find((x) => x.id === questionId);
    if (!q) throw new Error(`no question "${questionId}"`);
    const prev = this.answers[q.id];
    if (this.finished || prev?.correct || (prev && prev.attempts >= (q.max_attempts ?? Infinity))) return prev?.correct ?? false;
    const correct = this.isCorrect(q, value);
    const rec = { value, correct, attempts: (prev?.attempts ?? 0) + 1 };
    this.answers[q.id] = rec;
    this.notebook?.add({ t_s: this.lastTime, kind: 'answer', detail: `${q.id}=${value} (${correct ? 'correct' : 'wrong'})` });
    this.emit({ type: 'answered', questionId: q.id, value, correct, attempts: rec.attempts });
    this.finishIfComplete();
    return correct;
  }

  /** The right answer to a numeric question for this learner (their unknown), or the choice id. */
  expected(q: QuestionData): number | string {
    if (q.kind === 'choice') return q.answer;
    if (typeof q.answer === 'number') return q.answer;
    if ('unknown' in q.answer) return this.unknowns[q.answer.unknown];
    if ('temperature_rise' in q.answer) return this.temperatureRise(q.answer.temperature_rise);
    return this.reading(q.answer);
  }

  /** A graduated glass's true reading, mL: now, or when step `at_step` was done (NaN before anything was observed). */
  reading(r: { reading: string; at_step?: string; at_start?: true }): number {
    const table = r.at_start ? this.readingsStart : r.at_step !== undefined ? this.readingsAt[r.at_step] : this.readingsNow;
    return table?.[r.reading] ?? Number.NaN;
  }

  /** How much glass `id`'s liquid has warmed since it was first observed, °C (NaN before). */
  temperatureRise(id: string): number {
    const a = this.temperaturesStart[id];
    const b = this.temperaturesNow[id];
    return a === undefined || b === undefined ? Number.NaN : b - a;
  }

  private isCorrect(q: QuestionData, value: number | string): boolean {
    if (q.kind === 'choice') return value === q.answer;
    const x = typeof value === 'number' ? value : parseNumber(value);
    if (!Number.isFinite(x)) return false;
    const a = this.expected(q) as number;
    if (!Number.isFinite(a)) return false;
    const tol = Math.max(q.tolerance.abs ?? 0, (q.tolerance.rel ?? 0) * Math.abs(a));
    return Math.abs(x - a) <= tol + 1e-12;
  }

  /** Ends the lesson now (the learner hands in); emits passed or failed once. */
  finish(): void {
    if (this.finished) return;
    this.finished = true;
    const s = this.score();
    this.emit({ type: 'finished', passed: s.scaled >= this.passAt, ...s });
  }

  /** Starts the lesson again (the learner confirmed "Start again"): no steps done, no hints, no answers; emits `reset`. */
  reset(): void {
    this.done.clear();
    for (const k of Object.keys(this.readingsAt)) delete this.readingsAt[k];
    this.readingsStart = null;
    for (const k of Object.keys(this.temperaturesStart)) delete this.temperaturesStart[k];
    for (const k of Object.keys(this.hints)) delete this.hints[k];
    for (const k of Object.keys(this.answers)) delete this.answers[k];
    this.finished = false;
    this.emit({ type: 'reset' });
  }

  private finishIfComplete(): void {
    if (!this.finished && this.lesson.mode === 'guided' && this.isComplete()) this.finish();
  }

  private isComplete(): boolean {
    return this.lesson.steps.every((s) => this.done.has(s.id)) && this.lesson.questions.every((q) => this.settled(q));
  }

  private settled(q: QuestionData): boolean {
    const a = this.answers[q.id];
    return !!a && (a.correct || a.attempts >= (q.max_attempts ?? Infinity));
  }

  score(): { raw: number; max: number; scaled: number } {
    let raw = 0;
    let max = 0;
    for (const s of this.lesson.steps) {
      const p = s.points ?? 1;
      max += p;
      if (this.done.has(s.id)) raw += p;
    }
    for (const q of this.lesson.questions) {
      const p = q.points ?? 1;
      max += p;
      if (this.answers[q.id]?.correct) raw += p;
    }
    const penalty = (this.lesson.data.score.hint_penalty ?? 0) * Object.values(this.hints).reduce((a, b) => a + b, 0);
    raw = Math.max(0, raw - penalty);
    return { raw, max, scaled: max > 0 ? raw / max : 1 };
  }

  get state(): PlayerState {
    const steps = this.lesson.steps.map((s) => ({ id: s.id, done: this.done.has(s.id), completedAt_s: this.done.get(s.id) ?? null }));
    const cur = this.currentStep;
    const total = steps.length + this.lesson.questions.length;
    const settled = steps.filter((s) => s.done).length + this.lesson.questions.filter((q) => this.settled(q)).length;
    const score = this.score();
    const passed = score.scaled >= this.passAt;
    return {
      lessonId: this.lesson.id,
      lang: this.lang,
      mode: this.lesson.mode,
      stepIndex: cur ? this.lesson.steps.indexOf(cur) : steps.length,
      steps,
      hints: { ...this.hints },
      answers: { ...this.answers },
      score,
      progress: total > 0 ? settled / total : 0,
      completed: this.isComplete(),
      status: this.finished ? (passed ? 'passed' : 'failed') : 'in-progress',
      finished: this.finished,
    };
  }

  snapshot(): PlayerSnapshot {
    return { v: 1, lessonId: this.lesson.id, seed: this.seed, lang: this.lang, done: Object.fromEntries(this.done), hints: { ...this.hints }, answers: { ...this.answers }, finished: this.finished, ...(Object.keys(this.readingsAt).length ? { readings: { ...this.readingsAt } } : {}), ...(this.readingsStart ? { readings_start: { ...this.readingsStart } } : {}), ...(Object.keys(this.temperaturesStart).length ? { temperatures_start: { ...this.temperaturesStart } } : {}) };
  }

  /** A player from a saved snapshot; throws LessonStateError when it is corrupt or belongs to another lesson. */
  static restore(lesson: Lesson, saved: unknown, opts: Omit<PlayerOptions, 'seed' | 'lang'> & { lang?: Lang } = {}): LessonPlayer {
    const r = Snapshot.safeParse(saved);
    if (!r.success) throw new LessonStateError(`saved lesson state is corrupt: ${r.error.issues[0]?.message ?? 'invalid'}`);
    const s = r.data;
    if (s.lessonId !== lesson.id) throw new LessonStateError(`saved lesson state is for "${s.lessonId}", not "${lesson.id}"`);
    const p = new LessonPlayer(lesson, { ...opts, seed: s.seed, lang: opts.lang ?? s.lang });
    for (const [id, t] of Object.entries(s.done)) if (lesson.steps.some((x) => x.id === id)) p.done.set(id, t);
    for (const [id, n] of Object.entries(s.hints)) p.hints[id] = n;
    for (const [id, a] of Object.entries(s.answers)) if (lesson.questions.some((q) => q.id === id)) p.answers[id] = a;
    for (const [id, r] of Object.entries(s.readings ?? {})) if (lesson.steps.some((x) => x.id === id)) p.readingsAt[id] = Object.assign(Object.create(null), r);
    if (s.readings_start) p.readingsStart = Object.assign(Object.create(null), s.readings_start);
    Object.assign(p.temperaturesStart, s.temperatures_start ?? {});
    p.finished = s.finished;
    return p;
  }

  private emit(e: PlayerEvent): void {
    const st = this.state;
    for (const l of this.listeners) l(st, e);
  }
}

/** "0.12", "0,12", full-width "０．１２" → 0.12; NaN when it is not a number. */
export function parseNumber(s: string): number {
  const t = s.normalize('NFKC').trim().replace(/,/g, '.').replace(/\s+/g, '');
  return /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t) ? Number(t) : Number.NaN;
}
