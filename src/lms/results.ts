// The teacher's results: xAPI statements as the lab sends them (src/lms/statements.ts)
// summarised per lesson and learner — status, score, each question's last answer, the learner's
// hidden unknowns (to set against their numeric answers), the time spent — and the table as CSV
// with a UTF-8 BOM (so spreadsheet programs read Japanese right). Pure: no fetch, no DOM. A
// statement that is not one (no actor, verb, object or timestamp) is counted, never trusted.

import { z } from 'zod';
import { UNKNOWNS_EXT } from './statements';

export type ResultStatus = 'passed' | 'failed' | 'completed' | 'in progress';

export interface AnswerCell {
  question: string;
  response: string;
  success: boolean | null;
}

export interface ResultRow {
  /** the lesson's activity id (the cmi5 AU) */
  lesson: string;
  /** its title per language tag, as the statements name it */
  title: Record<string, string>;
  learner: string;
  learnerId: string;
  status: ResultStatus;
  /** scaled score 0..1 of the last passed/failed, or null */
  score: number | null;
  answers: AnswerCell[];
  unknowns: Record<string, number>;
  /** s: the sessions' durations (terminated), else the longest result duration */
  time_s: number;
  sessions: number;
  last: string;
}

const Agent = z.object({
  name: z.string().optional(),
  mbox: z.string().optional(),
  account: z.object({ homePage: z.string(), name: z.string() }).optional(),
});
const Statement = z.object({
  id: z.string(),
  actor: Agent.refine((a) => !!(a.account || a.mbox), 'an actor without an account or mbox'),
  verb: z.object({ id: z.string() }),
  object: z.object({ id: z.string(), definition: z.object({ name: z.record(z.string(), z.string()).optional() }).passthrough().optional() }).passthrough(),
  result: z
    .object({
      success: z.boolean().optional(),
      completion: z.boolean().optional(),
      response: z.string().optional(),
      duration: z.string().optional(),
      score: z.object({ scaled: z.number().optional() }).passthrough().optional(),
    })
    .passthrough()
    .optional(),
  context: z.object({ registration: z.string().optional(), extensions: z.record(z.string(), z.unknown()).optional() }).passthrough().optional(),
  timestamp: z.string(),
});
type Statement = z.infer<typeof Statement>;

const SESSION_EXT = 'https://w3id.org/xapi/cmi5/context/extensions/sessionid';

/** ISO 8601 duration (PT1H2M3.5S, P1DT2H) in s; NaN when it is not one. */
export function durationSeconds(d: string): number {
  const m = /^P(?:(\d+(?:\.\d+)?)D)?(?:T(?:(\d+(?:\.\d+)?)H)?(?:(\d+(?:\.\d+)?)M)?(?:(\d+(?:\.\d+)?)S)?)?$/.exec(d);
  if (!m || d === 'P' || d.endsWith('T')) return Number.NaN;
  const [, D, H, M, S] = m.map((x) => (x === undefined ? 0 : Number(x)));
  return D * 86400 + H * 3600 + M * 60 + S;
}

const verbOf = (s: Statement) => s.verb.id.split('/').pop() ?? '';
const learnerKey = (a: Statement['actor']) => (a.account ? `${a.account.homePage}::${a.account.name}` : (a.mbox ?? ''));

/** The rows, one per (lesson, learner), sorted by lesson then learner; `bad` counts statements that were not readable. */
export function summarise(raw: readonly unknown[]): { rows: ResultRow[]; bad: number } {
  const rows = new Map<string, ResultRow & { sessionTimes: Map<string, number>; resultTime: number; at: Map<string, string> }>();
  let bad = 0;
  const list: Statement[] = [];
  for (const x of raw) {
    const r = Statement.safeParse(x);
    if (r.success) list.push(r.data);
    else bad++;
  }
  list.sort((a, b) => a.timestamp.localeCompare(b.timestamp));
  for (const s of list) {
    const verb = verbOf(s);
    const q = s.object.id.indexOf('/questions/');
    const lesson = q >= 0 ? s.object.id.slice(0, q) : s.object.id;
    const id = learnerKey(s.actor);
    const key = `${lesson}\u0000${id}`;
    let row = rows.get(key);
    if (!row) {
      row = { lesson, title: {}, learner: s.actor.name ?? s.actor.account?.name ?? s.actor.mbox?.replace(/^mailto:/, '') ?? '', learnerId: id, status: 'in progress', score: null, answers: [], unknowns: {}, time_s: 0, sessions: 0, last: s.timestamp, sessionTimes: new Map(), resultTime: 0, at: new Map() };
      rows.set(key, row);
    }
    row.last = s.timestamp;
    const name = q < 0 ? s.object.definition?.name : undefined;
    if (name) row.title = { ...row.title, ...name };
    const session = s.context?.extensions?.[SESSION_EXT];
    if (typeof session === 'string' && !row.sessionTimes.has(session)) row.sessionTimes.set(session, 0);
    const unknowns = s.context?.extensions?.[UNKNOWNS_EXT];
    if (unknowns && typeof unknowns === 'object') for (const [k, v] of Object.entries(unknowns)) if (typeof v === 'number' && Number.isFinite(v)) row.unknowns[k] = v;
    const dur = s.result?.duration ? durationSeconds(s.result.duration) : Number.NaN;
    if (verb === 'answered' && q >= 0) {
      const question = decodeURIComponent(s.object.id.slice(q + '/questions/'.length));
      const cell = { question, response: s.result?.response ?? '', success: s.result?.success ?? null };
      const i = row.answers.findIndex((a) => a.question === question);
      if (i >= 0) row.answers[i] = cell;
      else row.answers.push(cell);
    } else if (verb === 'passed' || verb === 'failed') {
      // a pass stands: a later failed (not sent by the lab) does not undo it
      if (!(row.status === 'passed' && verb === 'failed')) row.status = verb;
      const scaled = s.result?.score?.scaled;
      if (typeof scaled === 'number' && (verb === 'passed' || row.status !== 'passed')) row.score = scaled;
      if (Number.isFinite(dur)) row.resultTime = Math.max(row.resultTime, dur);
    } else if (verb === 'completed') {
      if (row.status === 'in progress') row.status = 'completed';
    } else if (verb === 'terminated' && Number.isFinite(dur)) {
      row.sessionTimes.set(typeof session === 'string' ? session : s.id, dur);
    }
  }
  const out = [...rows.values()].map(({ sessionTimes, resultTime, at: _at, ...row }) => {
    const terminated = [...sessionTimes.values()].reduce((a, b) => a + b, 0);
    return { ...row, sessions: sessionTimes.size, time_s: Math.round(Math.max(terminated, resultTime) * 10) / 10 };
  });
  out.sort((a, b) => a.lesson.localeCompare(b.lesson) || a.learner.localeCompare(b.learner));
  return { rows: out, bad };
}

export interface CsvLabels {
  lesson: string;
  learner: string;
  learnerId: string;
  status: string;
  score: string;
  time: string;
  sessions: string;
  answers: string;
  unknowns: string;
  last: string;
  statusText: (s: ResultStatus) => string;
  titleOf: (r: ResultRow) => string;
}

/** `q = response (✓|✗)` per question, joined with '; ' */
export function answersText(r: ResultRow): string {
  return r.answers.map((a) => `${a.question} = ${a.response}${a.success === null ? '' : a.success ? ' (✓)' : ' (✗)'}`).join('; ');
}

export function unknownsText(r: ResultRow): string {
  return Object.entries(r.unknowns)
    .map(([k, v]) => `${k} = ${v}`)
    .join('; ');
}

/** RFC 4180 CSV with a UTF-8 BOM; a text cell a spreadsheet would run as a formula is prefixed with '. */
export function resultsCsv(rows: readonly ResultRow[], l: CsvLabels): string {
  const head = [l.lesson, l.learner, l.learnerId, l.status, l.score, l.time, l.sessions, l.answers, l.unknowns, l.last];
  const body = rows.map((r) => [l.titleOf(r), r.learner, r.learnerId, l.statusText(r.status), r.score === null ? '' : String(Math.round(r.score * 1000) / 10), String(r.time_s), String(r.sessions), answersText(r), unknownsText(r), r.last]);
  return `\uFEFF${[head, ...body].map((cells) => cells.map(csvCell).join(',')).join('\r\n')}\r\n`;
}

function csvCell(v: string): string {
  let s = v;
  if (/^[=+\-@\t\r]/.test(s)) s = `'${s}`;
  return /[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}
