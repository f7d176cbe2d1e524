// cmi5 statements (cmi5 spec §9): initialized, progressed, answered, completed, passed,
// failed, terminated; each with a fresh UUID id, the registration, the cmi5 category (for the
// cmi5-defined verbs), the session id and a timestamp. Pure: the caller queues them.

import type { Actor } from './launch';
import type { XapiStatement } from './Outbox';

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
const SESSION_EXT = 'https://w3id.org/xapi/cmi5/context/extensions/sessionid';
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
}

export interface StatementExtras {
  result?: Record<string, unknown>;
  object?: Record<string, unknown>;
  timestamp?: string;
}

export function statement(verb: VerbName, ctx: StatementContext, extras: StatementExtras = {}): XapiStatement {
  const category = CMI5_DEFINED.includes(verb) ? (verb === 'passed' || verb === 'failed' || verb === 'completed' ? [CMI5_CATEGORY, MOVEON_CATEGORY] : [CMI5_CATEGORY]) : undefined;
  return {
    id: uuid(),
    actor: ctx.actor,
    verb: VERBS[verb],
    object: extras.object ?? { objectType: 'Activity', id: ctx.activityId, ...(ctx.name ? { definition: { name: ctx.name } } : {}) },
    ...(extras.result ? { result: extras.result } : {}),
    context: {
      registration: ctx.registration,
      ...(category ? { contextActivities: { category } } : {}),
      extensions: { [SESSION_EXT]: ctx.sessionId },
    },
    timestamp: extras.timestamp ?? new Date().toISOString(),
  };
}

/** The activity of one question, as a cmi.interaction. */
export function questionObject(activityId: string, questionId: string, kind: 'numeric' | 'choice', prompt: Record<string, string>): Record<string, unknown> {
  return {
    objectType: 'Activity',
    id: `${activityId}/questions/${encodeURIComponent(questionId)}`,
    definition: { type: 'http://adlnet.gov/expapi/activities/cmi.interaction', interactionType: kind, description: prompt },
  };
}
