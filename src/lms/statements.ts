// cmi5 statements (cmi5 spec §9): initialized, progressed, answered, completed, passed,
// failed, terminated; each with a fresh UUID id, the registration, the cmi5 category (for the
// cmi5-defined verbs), the session id and a timestamp, over the LMS's contextTemplate (cmi5
// §10.2.1: merged into every statement). Answers are cmi.interaction activities with their
// type, choices and correct-responses pattern (xAPI §2.4.4.1). Pure: the caller queues them.

import type { Actor } from './launch';
import type { XapiStatement } from './outbox';

export const VERBS = {
  initialized: { id: 'http://adlnet.gov/expapi/verbs/initialized', display: { 'en-US': 'initialized' } },
  progressed: { id: 'http://adlnet.gov/expapi/verbs/progressed', display: { 'en-US': 'progressed' } },
  answered: { id: 'http://adlnet.gov/expapi/verbs/answered', display: { 'en-US': 'answered' } },
  completed: { id: 'http://adlnet.gov/expapi/verbs/completed', display: { 'en-US': 'completed' } },
  passed: { id: 'http://adlnet.gov/expapi/verbs/passed', display: { 'en-US': 'passed' } },
  failed: { id: 'http://adlnet.gov/expapi/verbs/failed', display: { 'en-US': 'failed' } },
  terminated: { id: 'http://adlnet.gov/expapi/verbs/terminated', display: { 'en-US': 'terminated' } },
} as const;
export type VerbName = keyof typeof VERBS;

const CMI5_CATEGORY = { id: 'https://w3id.org/xapi/cmi5/context/categories/cmi5' };
const MOVEON_CATEGORY = { id: 'https://w3id.org/xapi/cmi5/context/categories/moveon' };
export const SESSION_EXT = 'https://w3id.org/xapi/cmi5/context/extensions/sessionid';
/** cmi5 §9.6.3.2: the masteryScore on passed and failed when the LMS gave one */
export const MASTERY_EXT = 'https://w3id.org/xapi/cmi5/context/extensions/masteryscore';
/** the learner's hidden unknowns (id → value), on answered, passed and failed: the teacher's view compares them with the answers */
export const UNKNOWNS_EXT = 'https://meniscus.app/xapi/extensions/unknowns';
export const PROGRESS_EXT = 'https://w3id.org/xapi/cmi5/result/extensions/progress';
const CMI5_DEFINED: readonly VerbName[] = ['initialized', 'completed', 'passed', 'failed', 'terminated'];

export function uuid(): string {
  const c = globalThis.crypto;
  if (typeof c?.randomUUID === 'function') return c.randomUUID();
  const b = new Uint8Array(16);
  c.getRandomValues(b);
  b[6] = (b[6] & 0x0f) | 0x40;
  b[8] = (b[8] & 0x3f) | 0x80;
  const h = [...b].map((x) => x.toString(16).padStart(2, '0')).join('');
  return `${h.slice(0, 8)}-${h.slice(8, 12)}-${h.slice(12, 16)}-${h.slice(16, 20)}-${h.slice(20)}`;
}

/** ISO 8601 duration of ms, e.g. PT12.5S. */
export function isoDuration(ms: number): string {
  return `PT${Math.max(0, Math.round(ms / 10) / 100)}S`;
}

export interface StatementContext {
  actor: Actor;
  registration: string;
  activityId: string;
  sessionId: string;
  /** the lesson's title per language, for the activity definition */
  name?: Record<string, string>;
  /** cmi5 §10.2.1: the LMS's context template (LaunchData) */
  template?: Record<string, unknown>;
}

export interface StatementExtras {
  result?: Record<string, unknown>;
  object?: Record<string, unknown>;
  timestamp?: string;
  /** more context extensions (masteryScore, unknowns) */
  contextExtensions?: Record<string, unknown>;
}

type Activity = { id?: unknown };
const asList = (x: unknown): Activity[] => (Array.isArray(x) ? x : x && typeof x === 'object' ? [x as Activity] : []);

/** The template's contextActivities with ours added (each list once per activity id). */
function mergeActivities(template: unknown, ours: Record<string, Activity[]>): Record<string, Activity[]> | undefined {
  const out: Record<string, Activity[]> = {};
  const t = template && typeof template === 'object' ? (template as Record<string, unknown>) : {};
  for (const k of new Set([...Object.keys(t), ...Object.keys(ours)])) {
    const list = [...asList(t[k]), ...(ours[k] ?? [])];
    out[k] = list.filter((a, i) => list.findIndex((b) => b.id === a.id) === i);
  }
  return Object.keys(out).length ? out : undefined;
}

export function statement(verb: VerbName, ctx: StatementContext, extras: StatementExtras = {}): XapiStatement {
  const category = CMI5_DEFINED.includes(verb) ? (verb === 'passed' || verb === 'failed' || verb === 'completed' ? [CMI5_CATEGORY, MOVEON_CATEGORY] : [CMI5_CATEGORY]) : undefined;
  const template = structuredClone(ctx.template ?? {});
  const contextActivities = mergeActivities(template.contextActivities, category ? { category } : {});
  const templateExt = template.extensions && typeof template.extensions === 'object' ? (template.extensions as Record<string, unknown>) : {};
  return {
    id: uuid(),
    actor: ctx.actor,
    verb: VERBS[verb],
    object: extras.object ?? { objectType: 'Activity', id: ctx.activityId, ...(ctx.name ? { definition: { name: ctx.name } } : {}) },
    ...(extras.result ? { result: extras.result } : {}),
    context: {
      ...template,
      registration: ctx.registration,
      ...(contextActivities ? { contextActivities } : {}),
      extensions: { ...templateExt, [SESSION_EXT]: ctx.sessionId, ...(extras.contextExtensions ?? {}) },
    },
    timestamp: extras.timestamp ?? new Date().toISOString(),
  };
}

export interface InteractionDetail {
  /** choice questions: each choice's id and text per language */
  choices?: { id: string; description: Record<string, string> }[];
  /** xAPI correctResponsesPattern: a choice id, or a numeric range "min[:]max" */
  correctResponsesPattern?: string[];
}

/** The activity of one question, as a cmi.interaction with its type, choices and correct responses. */
export function questionObject(activityId: string, questionId: string, kind: 'numeric' | 'choice', prompt: Record<string, string>, detail: InteractionDetail = {}): Record<string, unknown> {
  return {
    objectType: 'Activity',
    id: `${activityId}/questions/${encodeURIComponent(questionId)}`,
    definition: {
      type: 'http://adlnet.gov/expapi/activities/cmi.interaction',
      interactionType: kind,
      description: prompt,
      ...(detail.correctResponsesPattern ? { correctResponsesPattern: detail.correctResponsesPattern } : {}),
      ...(kind === 'choice' && detail.choices ? { choices: detail.choices } : {}),
    },
  };
}
