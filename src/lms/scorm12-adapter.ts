// SCORM 1.2 runtime adapter: finds the LMS's `API` object (the window, its
// parents, the opener), and reports the LessonPlayer: cmi.core.lesson_status (incomplete →
// passed or failed; browsed in browse mode; nothing in review mode), cmi.core.score.raw/min/max
// (0–100), cmi.core.lesson_location (the current step), cmi.interactions (one per answer, with
// type, response, result and the correct pattern), cmi.suspend_data (the player's snapshot, at
// most 4096 characters, so a relaunch resumes), and on leaving cmi.core.exit = suspend and
// cmi.core.session_time; LMSCommit after each change, LMSFinish once. It reads the learner's
// id, cmi.core.lesson_mode, cmi.student_preference.language and cmi.student_data.mastery_score.

import type { LessonPlayer } from '../lesson/lesson-player';

/** The SCORM 1.2 API an LMS puts on a window (values are strings; some runtimes return booleans). */
export interface Scorm12Api {
  LMSInitialize(arg: ''): string | boolean;
  LMSFinish(arg: ''): string | boolean;
  LMSGetValue(key: string): string;
  LMSSetValue(key: string, value: string): string | boolean;
  LMSCommit(arg: ''): string | boolean;
  LMSGetLastError(): string | number;
  LMSGetErrorString?(code: string | number): string;
}

/** SCORM 1.2's limit on cmi.suspend_data, characters */
export const SUSPEND_MAX = 4096;

export type Scorm12Mode = 'normal' | 'browse' | 'review';

interface WinLike {
  API?: unknown;
  parent?: WinLike | null;
  opener?: WinLike | null;
}

const isApi = (x: unknown): x is Scorm12Api => typeof x === 'object' && x !== null && typeof (x as Scorm12Api).LMSInitialize === 'function';

/** The nearest SCORM 1.2 API: this window, up to 10 parents, then the opener's chain. */
export function findScorm12Api(win: WinLike | undefined = globalThis as unknown as WinLike): Scorm12Api | null {
  const walk = (w: WinLike | null | undefined): Scorm12Api | null => {
    for (let i = 0; w && i <= 10; i++) {
      try {
        if (isApi(w.API)) return w.API;
      } catch {
        return null; // a cross-origin frame
      }
      if (!w.parent || w.parent === w) break;
      w = w.parent;
    }
    return null;
  };
  return walk(win) ?? walk(win?.opener);
}

const ok = (r: string | boolean) => r === true || r === 'true';

export class Scorm12Adapter {
  private started = 0;
  private off: (() => void) | null = null;
  private finished = false;
  private interactions = 0;
  /** what went wrong with the last call, for the app's message (never includes learner data) */
  lastError: string | null = null;

  constructor(
    readonly api: Scorm12Api,
    private readonly now: () => number = Date.now,
  ) {}

  /** LMSInitialize; marks a first attempt incomplete; returns the saved snapshot (or null). */
  initialize(): unknown {
    if (!ok(this.api.LMSInitialize(''))) {
      this.lastError = `LMSInitialize failed (${this.api.LMSGetLastError()})`;
      return null;
    }
    this.started = this.now();
    const status = this.api.LMSGetValue('cmi.core.lesson_status');
    if (status === 'not attempted' || status === '') this.set('cmi.core.lesson_status', 'incomplete');
    const saved = this.api.LMSGetValue('cmi.suspend_data');
    this.commit();
    if (!saved) return null;
    try {
      return JSON.parse(saved);
    } catch {
      this.lastError = 'cmi.suspend_data is not JSON; starting fresh';
      return null;
    }
  }

  /** The learner's LMS id (a seed for hidden unknowns), or null. */
  studentId(): string | null {
    return this.api.LMSGetValue('cmi.core.student_id') || null;
  }

  /** cmi.core.lesson_mode: 'normal' unless the LMS says browse or review. */
  lessonMode(): Scorm12Mode {
    const m = this.api.LMSGetValue('cmi.core.lesson_mode');
    return m === 'browse' || m === 'review' ? m : 'normal';
  }

  /** cmi.student_preference.language ('' when the LMS has none), e.g. 'ja' or 'en-US'. */
  language(): string | null {
    return this.api.LMSGetValue('cmi.student_preference.language') || null;
  }

  /** cmi.student_data.mastery_score as a scaled pass mark 0..1, or null when the LMS has none. */
  masteryScore(): number | null {
    const v = this.api.LMSGetValue('cmi.student_data.mastery_score');
    const x = v === '' || v === undefined || v === null ? Number.NaN : Number(v);
    return Number.isFinite(x) && x >= 0 && x <= 100 ? x / 100 : null;
  }

  connect(player: LessonPlayer): void {
    this.off?.();
    const mode = this.lessonMode();
    this.interactions = Number(this.api.LMSGetValue('cmi.interactions._count')) || 0;
    this.off = player.subscribe((state, e) => {
      if (!e || e.type === 'language' || mode === 'review') return;
      const json = JSON.stringify(player.snapshot());
      if (json.length <= SUSPEND_MAX) this.set('cmi.suspend_data', json);
      else this.lastError = `suspend data is ${json.length} characters; SCORM 1.2 allows ${SUSPEND_MAX}`;
      this.set('cmi.core.lesson_location', player.currentStep?.id ?? 'questions');
      if (e.type === 'answered') this.interaction(player, e.questionId, e.value, e.correct);
      if (mode === 'browse') {
        this.set('cmi.core.lesson_status', 'browsed');
        this.commit();
        return;
      }
      this.set('cmi.core.score.min', '0');
      this.set('cmi.core.score.max', '100');
      this.set('cmi.core.score.raw', String(Math.round(state.score.scaled * 100)));
      if (e.type === 'finished') this.set('cmi.core.lesson_status', e.passed ? 'passed' : 'failed');
      if (e.type === 'reset') this.set('cmi.core.lesson_status', 'incomplete');
      this.commit();
    });
  }

  /** One answer as cmi.interactions.n (SCORM 1.2 RTE 3.4.2.8: write-only, appended). */
  private interaction(player: LessonPlayer, questionId: string, value: number | string, correct: boolean): void {
    const q = player.lesson.questions.find((x) => x.id === questionId);
    if (!q) return;
    const n = `cmi.interactions.${this.interactions++}`;
    this.set(`${n}.id`, q.id);
    this.set(`${n}.type`, q.kind === 'choice' ? 'choice' : 'numeric');
    this.set(`${n}.time`, clockTime(new Date()));
    this.set(`${n}.correct_responses.0.pattern`, String(player.expected(q)));
    this.set(`${n}.student_response`, String(value).slice(0, 255));
    this.set(`${n}.result`, correct ? 'correct' : 'wrong');
  }

  /** On leaving (pagehide): exit = suspend (the LMS keeps suspend_data for the next launch), session time, LMSCommit and LMSFinish — once. */
  finish(): void {
    if (this.finished) return;
    this.finished = true;
    this.off?.();
    this.set('cmi.core.exit', 'suspend');
    this.set('cmi.core.session_time', scormTime(this.now() - this.started));
    this.commit();
    if (!ok(this.api.LMSFinish(''))) this.lastError = `LMSFinish failed (${this.api.LMSGetLastError()})`;
  }

  private set(key: string, value: string): void {
    if (!ok(this.api.LMSSetValue(key, value))) this.lastError = `LMSSetValue ${key} failed (${this.api.LMSGetLastError()})`;
  }

  private commit(): void {
    if (!ok(this.api.LMSCommit(''))) this.lastError = `LMSCommit failed (${this.api.LMSGetLastError()})`;
  }
}

/** SCORM 1.2 CMITimespan: HHHH:MM:SS.SS */
export function scormTime(ms: number): string {
  const s = Math.max(0, ms) / 1000;
  const h = Math.floor(s / 3600);
  const m = Math.floor((s % 3600) / 60);
  const sec = s % 60;
  return `${String(h).padStart(4, '0')}:${String(m).padStart(2, '0')}:${sec.toFixed(2).padStart(5, '0')}`;
}

/** SCORM 1.2 CMITime of the wall clock: HH:MM:SS */
function clockTime(d: Date): string {
  return [d.getHours(), d.getMinutes(), d.getSeconds()].map((x) => String(x).padStart(2, '0')).join(':');
}
