// Builds the running app from the URL: the learner's language (?lang=ja|en, else the LMS's
// preference, else the saved choice, else the browser's), the bench (a shipped lesson's,
// ?lesson=<id>, or the free bench with a lesson picker), the learner's progress (restored,
// src/app/progress.ts), the Lab, the LessonSession on its model and the lesson's panels.
// The learner's seed (their unknowns) comes from the caller: the LMS, ?seed=, or this browser's id.
// `?speed=N` (1–8) runs the lab N× faster than the wall clock under the learner's own hands
// (the same fixed steps: a test's slow pipette delivery on a loaded machine).
// `?replay=N` (1–8, lessons only) drives the model with the lesson's own script (the same
// ScriptDriver as `meniscus lesson`) at N× lab speed — the browser tests' play-through.
// This is the composition root: the one place the lab's parts are built and wired. The Lab
// (model, view, input, HUD, the frame loop) gets the preferences store for its view and input;
// Access gets the lab as LabPorts and the store, and joins the lab's frame through AccessPart;
// the lesson session and its panels come last. No part builds another or holds another's class.

import { createI18n, type I18n, type Language, pickLanguage } from '../i18n/index';
import { benchModel, freeBench } from '../lab/bench-layout';
import type { LabModel } from '../lab/lab-model';
import type { RecordingOptions } from '../lab/checked-recording';
import { LessonSession, lessonLayout, lessonScript, Notebook, sampleEvery } from '../lesson/index';
import { InThreadHost, type ModelHost } from './model-host/model-host';
import workerUrl from 'virtual:model-worker-url';
import { type WorkerHostOptions, type WorkerPort, WorkerHost } from './model-host/worker-host';
import { InPagePort } from './model-host/in-page-port';
import type { KeyValueStore } from '../storage/kv';
import { Access } from './access';
import { Lab } from './lab';
import { findLesson } from './lessons';
import { LessonUI } from './lesson-ui';
import type { LmsLink } from './lms-link';
import { preferences } from './preferences';
import { traceMarks } from './trace-marks';
import { keepProgress, type LessonProgress, loadProgress, ScopedKV } from './progress';

const LANG_KEY = 'meniscus.lang';

export interface LessonParams {
  lesson: string | null;
  lang: string | null;
  replay: number;
  /** lab seconds per wall second for the learner's own hands (1–8; tests of slow deliveries), 1 by default */
  speed: number;
  /** the model runs in a module worker (?worker=off: in the page's own thread) */
  worker: boolean;
  /** ?modelslow=N (1–10): the model's worker takes N times as long (the browser bench's throttled run) */
  modelSlow: number;
  /** ?marks: each frame's edges are marked on the browser's trace, on both threads (the browser bench reads their CPU time) */
  marks: boolean;
}

/** ?lesson, ?lang and ?replay, checked against fixed vocabularies (the lesson id against the shipped list, later). */
export function parseLessonParams(search: string): LessonParams {
  const q = new URLSearchParams(search.slice(0, 4096));
  const lesson = q.get('lesson');
  const replay = Number.parseInt(q.get('replay') ?? '0', 10);
  const speed = Number.parseInt(q.get('speed') ?? '1', 10);
  return {
    lesson: lesson && /^[A-Za-z0-9_.-]{1,64}$/.test(lesson) ? lesson : null,
    lang: q.get('lang'),
    replay: Number.isFinite(replay) ? Math.max(0, Math.min(8, replay)) : 0,
    speed: Number.isFinite(speed) ? Math.max(1, Math.min(8, speed)) : 1,
    worker: q.get('worker') !== 'off',
    modelSlow: Math.max(1, Math.min(10, Number(q.get('modelslow') ?? 1) || 1)),
    marks: q.has('marks'),
  };
}

function savedLanguage(): string | null {
  try {
    return localStorage.getItem(LANG_KEY);
  } catch {
    return null;
  }
}

function saveLanguage(l: Language): void {
  try {
    localStorage.setItem(LANG_KEY, l);
  } catch {
    // storage unavailable (private mode): the choice lasts for this page only
  }
}

/** The i18n for this page (also for the start-failure message); `lmsLang`: the LMS's preference. */
export function pageI18n(search: string, lmsLang: string | null = null): I18n {
  const p = parseLessonParams(search);
  const i18n = createI18n(pickLanguage(p.lang, lmsLang, savedLanguage(), navigator.language));
  document.documentElement.lang = i18n.language;
  i18n.onChange((l) => {
    document.documentElement.lang = l;
  });
  return i18n;
}

export interface LabAppOptions {
  particles?: 'points' | 'instanced';
  search: string;
  /** the learner's seed for their unknowns */
  seed: string;
  /** show the seed in the notebook (no LMS: the per-browser id or the teacher's ?seed=) */
  showSeed: boolean;
  link: LmsLink | null;
  kv: KeyValueStore;
  /** save progress (off for ?autosave=off and the fuzzer) */
  save: boolean;
  /** record the run and check its invariants beside the model (?fuzz, ?ea) */
  record?: RecordingOptions | null;
  /** told when the model's worker died and was restarted from its last snapshot */
  onModelRestart?: () => void;
}

export interface LabApp {
  lab: Lab;
  /** keyboard operation, the bench list, the live region, the preferences dialog and sound */
  access: Access;
  session: LessonSession;
  ui: LessonUI;
  i18n: I18n;
  replaying: boolean;
  /** this learner's storage (progress and, for a lesson, the lab's autosave) */
  scoped: ScopedKV;
  progress: LessonProgress | null;
}

/**
 * The model's host: a module worker with a replica of `model` here (the same runner in the page
 * if no worker can start), or `model` itself in this thread (?worker=off, a browser without
 * workers). A worker boots while the lab is built; createLabApp waits for it before it returns.
 */
function modelHost(model: LabModel, worker: boolean, o: WorkerHostOptions): ModelHost {
  if (!worker || typeof Worker === 'undefined') return new InThreadHost(model, o.record);
  const spawn = () => new Worker(workerUrl, { type: 'module', name: 'meniscus-model' }) as unknown as WorkerPort;
  return new WorkerHost(model, spawn, o, () => new InPagePort());
}

export async function createLabApp(root: HTMLElement, opts: LabAppOptions): Promise<LabApp> {
  const p = parseLessonParams(opts.search);
  const i18n = pageI18n(opts.search, opts.link?.language ?? null);
  const lesson = findLesson(p.lesson);
  if (p.lesson && !lesson) console.warn('ignored URL parameter ?lesson: not a shipped lesson');
  const scoped = new ScopedKV(opts.kv, opts.link?.scope ?? `learner:${opts.seed}`);
  // the learner's unknowns come from the player's seed, so the bench is built from the same draw
  const replaying = !!(lesson && p.replay);
  const progress = lesson
    ? await loadProgress(scoped, lesson, { seed: opts.seed, lang: i18n.language, passAt: opts.link?.passAt, lmsSaved: opts.link?.saved ?? null, restore: opts.save && !replaying })
    : null;
  const notebook = progress?.notebook ?? new Notebook();
  const player = progress?.player ?? null;
  const layout = lesson && player ? lessonLayout(lesson, player.unknowns) : freeBench();
  const prefs = preferences();
  const bench = { lesson: lesson && player ? lesson.id : null, unknowns: player?.unknowns ?? {} };
  const model = benchModel(layout);
  traceMarks(p.marks);
  const host = modelHost(model, p.worker, {
    record: opts.record ?? null, bench, drive: replaying, reportEveryFrame: false, slow: p.modelSlow, marks: p.marks, sampleEvery: sampleEvery(model.dt), onRestart: () => opts.onModelRestart?.() });
  const lab = new Lab(root, layout, i18n, prefs, host, { particles: opts.particles });
  const access = new Access(lab, root, prefs);
  lab.attach(access);
  lab.timeScale = p.speed;
  if (lesson && player && replaying) {
    if (host.thread === 'main') lab.model.drive(lessonScript(lesson, player.unknowns, lab.model.dt));
    lab.timeScale = p.replay;
  }
  const session = new LessonSession(host, lesson, { notebook, ...(player ? { player } : {}) });
  const ui = new LessonUI(lab, session, i18n, root, { onLanguage: saveLanguage, speak: (text) => access.voice.say(text), ...(opts.showSeed ? { learnerId: opts.seed } : {}) });
  await host.ready;
  return { lab, access, session, ui, i18n, replaying, scoped, progress };
}

export { keepProgress };
