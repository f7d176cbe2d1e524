// SCORM 1.2 runtime adapter (issue 6): finds the LMS's `API` object (the window, its parents,
// the opener), and reports the LessonPlayer: cmi.core.lesson_status (incomplete → passed or
// failed), cmi.core.score.raw/min/max (0–100), cmi.suspend_data (the player's snapshot, so a
// relaunch resumes), cmi.core.session_time; LMSCommit after each change, LMSFinish at the end.

import type { LessonPlayer } from '../lesson/LessonPlayer';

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

const SUSPEND_MAX = 4096;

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

  connect(player: LessonPlayer): void {
    this.off?.();
    this.off = player.subscribe((state, e) => {
      if (!e || e.type === 'language') return;
      const json = JSON.stringify(player.snapshot());
      if (json.length <= SUSPEND_MAX) this.set('cmi.suspend_data', json);
      else this.lastError = `suspend data is ${json.length} characters; SCORM 1.2 allows ${SUSPEND_MAX}`;
      this.set('cmi.core.score.min', '0');
      this.set('cmi.core.score.max', '100');
      this.set('cmi.core.score.raw', String(Math.round(state.score.scaled * 100)));
      if (e.type === 'finished') this.set('cmi.core.lesson_status', e.passed ? 'passed' : 'failed');
      this.commit();
    });
  }

  /** Session time, LMSCommit and LMSFinish (once). */
  finish(): void {
    if (this.finished) return;
    this.finished = true;
    this.off?.();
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
