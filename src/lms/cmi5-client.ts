// The cmi5 client: launched with cmi5 parameters (cmi5 §8.1), it fetches the auth
// token (§8.2), strips the parameters from the URL, reads the LMS's LaunchData (§10) and the
// learner's preferences (§11) before `initialized`, and reports the LessonPlayer to the LRS:
// `initialized` first, `progressed` per step, `answered` per answer (a full cmi.interaction),
// `completed` and `passed` or `failed` with the score, `terminated` last (§9.3). Statements go
// through the Outbox, so they survive the LRS being down. The AU's own State document keeps the
// learner's progress and which results were sent, so a relaunch resumes and never sends
// `completed` or `passed` twice in a registration (§9.3.3, §9.3.4). The credential lives only
// inside this object's xAPI transports (closures): it is not stored, logged, put in a URL or
// serialised (toJSON leaves it out).

import type { LessonPlayer, PlayerEvent } from '../lesson/lesson-player';
import type { KeyValueStore } from '../storage/kv';
import { type FetchLike, HttpError, type XapiDocuments, xapiClient, xapiDocuments } from './http';
import { interactionDetail } from './interactions';
import { type Cmi5Launch, parseCmi5Launch, stripLaunchParams } from './launch';
import { DEFAULT_LAUNCH_DATA, LAUNCH_DATA_STATE_ID, LEARNER_PREFS_PROFILE_ID, type LaunchData, type LearnerPreferences, movedOn, preferredLanguage, readLaunchData, readLearnerPreferences } from './launch-data';
import { Outbox, type OutboxStatus, type XapiStatement } from './outbox';
import { isoDuration, MASTERY_EXT, PROGRESS_EXT, questionObject, SESSION_EXT, type StatementContext, statement, UNKNOWNS_EXT, uuid, type VerbName } from './statements';
import { MemoryOutboxStore, type OutboxStore } from './stores';

/** the AU's own State document: the learner's progress and the results already sent */
export const AU_STATE_ID = 'https://meniscus.app/xapi/state/progress';

export interface Cmi5Options {
  fetch?: FetchLike;
  store?: OutboxStore;
  /** where the AU keeps a copy of its State document on this device (IndexedDB in the browser) */
  kv?: KeyValueStore;
  onStatus?: (s: OutboxStatus) => void;
  /** a statement was set aside (refused by the LRS, or left by an ended session) */
  onRejected?: (s: XapiStatement, error: string) => void;
  baseDelay_ms?: number;
  maxDelay_ms?: number;
  /** strip the launch parameters from the address bar (default: true in a browser) */
  stripUrl?: boolean;
  now?: () => number;
}

/** What was sent in this registration (cmi5 §9.3.3–9.3.5: completed and passed at most once). */
export interface ResultsSent {
  completed: boolean;
  passed: boolean;
  failed: boolean;
}

export interface AuState {
  v: 1;
  savedAt: string;
  /** the player's snapshot (LessonPlayer.snapshot), or null after "Start again" */
  snapshot: unknown;
  sent: ResultsSent;
}

/** POSTs the cmi5 fetch URL (once) and returns the auth token. */
export async function fetchAuthToken(fetchUrl: string, fetchFn: FetchLike): Promise<string> {
  const res = await fetchFn(fetchUrl, { method: 'POST', headers: { Accept: 'application/json' } });
  const text = await res.text();
  if (!res.ok) throw new HttpError(res.status, 'the cmi5 fetch URL refused the token request');
  let token: unknown;
  try {
    token = (JSON.parse(text) as Record<string, unknown>)['auth-token'];
  } catch {
    token = undefined;
  }
  if (typeof token !== 'string' || token.length === 0 || token.length > 4096) throw new Error('the cmi5 fetch URL answered without an auth-token');
  return token;
}

const sessionOf = (s: XapiStatement): unknown => (s.context as { extensions?: Record<string, unknown> } | undefined)?.extensions?.[SESSION_EXT];

function readAuState(raw: unknown): AuState | null {
  const r = raw as AuState | null | undefined;
  if (!r || typeof r !== 'object' || r.v !== 1 || typeof r.savedAt !== 'string' || !r.sent || typeof r.sent !== 'object') return null;
  return { v: 1, savedAt: r.savedAt, snapshot: r.snapshot ?? null, sent: { completed: r.sent.completed === true, passed: r.sent.passed === true, failed: r.sent.failed === true } };
}

export class Cmi5Client {
  readonly outbox: Outbox;
  /** the LMS's session id (contextTemplate, cmi5 §10.2.1), else our own */
  sessionId = uuid();
  launchData: LaunchData = DEFAULT_LAUNCH_DATA;
  preferences: LearnerPreferences = {};
  /** what did not go as the spec says (a missing LaunchData, a failed State write): for the app's log, never with credentials */
  readonly problems: string[] = [];
  /** the AU state saved by an earlier launch of this registration, or null */
  saved: AuState | null = null;
  private sent: ResultsSent = { completed: false, passed: false, failed: false };
  private readonly docs: XapiDocuments;
  private readonly kv: KeyValueStore | null;
  private readonly ctx: StatementContext;
  private readonly started: number;
  private readonly now: () => number;
  private initialized = false;
  private terminated = false;
  private off: (() => void) | null = null;
  private player: LessonPlayer | null = null;

  /** From a launch URL: validates the parameters, gets the token, strips the URL, reads LaunchData and the preferences. */
  static async launch(url: string | URL, opts: Cmi5Options = {}): Promise<Cmi5Client> {
    const launch = parseCmi5Launch(url);
    const fetchFn = opts.fetch ?? (globalThis.fetch.bind(globalThis) as unknown as FetchLike);
    if (opts.stripUrl ?? typeof window !== 'undefined') stripLaunchParams();
    const token = await fetchAuthToken(launch.fetch, fetchFn);
    const client = new Cmi5Client(launch, `Basic ${token}`, opts);
    await client.prepare();
    return client;
  }

  constructor(
    readonly launch: Cmi5Launch,
    auth: string,
    opts: Cmi5Options = {},
  ) {
    const fetchFn = opts.fetch ?? (globalThis.fetch.bind(globalThis) as unknown as FetchLike);
    const xapi = xapiClient(launch.endpoint, auth, fetchFn);
    this.docs = xapiDocuments(launch.endpoint, auth, fetchFn);
    this.kv = opts.kv ?? null;
    this.outbox = new Outbox((s) => xapi.sendStatement({ statement: s as never }), {
      store: opts.store ?? new MemoryOutboxStore(),
      onStatus: opts.onStatus,
      onRejected: opts.onRejected,
      baseDelay_ms: opts.baseDelay_ms,
      maxDelay_ms: opts.maxDelay_ms,
    });
    this.now = opts.now ?? Date.now;
    this.started = this.now();
    this.ctx = { actor: launch.actor, registration: launch.registration, activityId: launch.activityId, sessionId: this.sessionId };
  }

  /** The launch without the credential (safe to log). */
  toJSON(): Record<string, unknown> {
    return { endpoint: this.launch.endpoint, registration: this.launch.registration, activityId: this.launch.activityId, sessionId: this.sessionId, launchMode: this.launchData.launchMode };
  }

  private stateParams(stateId: string): Record<string, string> {
    return { activityId: this.launch.activityId, agent: JSON.stringify(this.launch.actor), registration: this.launch.registration, stateId };
  }

  private get localKey(): string {
    return `cmi5:${this.launch.registration}:au`;
  }

  /**
   * cmi5 §10: the AU gets LMS.LaunchData from the State API before it sends anything; §11: the
   * learner's preferences from the Agent Profile API; and the AU's own state of an earlier
   * launch (the State API, or this device's copy, whichever is newer).
   */
  async prepare(): Promise<void> {
    const get = async (what: string, f: () => Promise<{ status: number; body: unknown }>): Promise<unknown> => {
      try {
        const r = await f();
        return r.status === 404 ? undefined : r.body;
      } catch (e) {
        this.problems.push(`${what}: ${e instanceof Error ? e.message : String(e)}`);
        return undefined;
      }
    };
    // the lists of documents first (xAPI §2.7.2, §2.7.4: 200 with their ids), so that a document
    // the LMS never wrote is not asked for (a 404 each, logged by browsers as errors)
    const agent = JSON.stringify(this.launch.actor);
    const [stateIds, profileIds] = await Promise.all([
      get('State ids', () => this.docs.get('activities/state', { activityId: this.launch.activityId, agent, registration: this.launch.registration })),
      get('Agent Profile ids', () => this.docs.get('agents/profile', { agent })),
    ]);
    const listed = (ids: unknown, id: string) => !Array.isArray(ids) || ids.includes(id);
    const none = async () => ({ status: 404, body: undefined });
    const [ld, prefs, au] = await Promise.all([
      get('LaunchData', () => (listed(stateIds, LAUNCH_DATA_STATE_ID) ? this.docs.get('activities/state', this.stateParams(LAUNCH_DATA_STATE_ID)) : none())),
      get('learner preferences', () => (listed(profileIds, LEARNER_PREFS_PROFILE_ID) ? this.docs.get('agents/profile', { agent, profileId: LEARNER_PREFS_PROFILE_ID }) : none())),
      get('AU state', () => (listed(stateIds, AU_STATE_ID) ? this.docs.get('activities/state', this.stateParams(AU_STATE_ID)) : none())),
    ]);
    const { data, problem } = readLaunchData(ld);
    if (problem) this.problems.push(problem);
    this.launchData = data;
    const sid = (data.contextTemplate.extensions as Record<string, unknown> | undefined)?.[SESSION_EXT];
    if (typeof sid === 'string' && sid.length > 0 && sid.length <= 200) this.sessionId = sid;
    this.ctx.sessionId = this.sessionId;
    this.ctx.template = data.contextTemplate;
    this.preferences = readLearnerPreferences(prefs);
    const local = this.kv ? readAuState(await this.kv.get(this.localKey).catch(() => undefined)) : null;
    const remote = readAuState(au);
    this.saved = [remote, local].filter((x): x is AuState => !!x).sort((a, b) => b.savedAt.localeCompare(a.savedAt))[0] ?? null;
    // results sent in any earlier launch count, wherever they were recorded
    for (const s of [remote, local]) if (s) this.sent = { completed: this.sent.completed || s.sent.completed, passed: this.sent.passed || s.sent.passed, failed: this.sent.failed || s.sent.failed };
  }

  /** Browse and Review (cmi5 §10.2.2): the learner looks, nothing is recorded as a result. */
  get recordsResults(): boolean {
    return this.launchData.launchMode === 'Normal';
  }

  /** The pass mark from the LMS (cmi5 §10.2.4), or undefined. */
  get masteryScore(): number | undefined {
    return this.launchData.masteryScore;
  }

  /** The learner's preferred language among `supported` (cmi5 §11 languagePreference), or null. */
  language<L extends string>(supported: readonly L[]): L | null {
    return preferredLanguage(this.preferences.languagePreference, supported);
  }

  /** Whether the learner has met the LMS's moveOn criterion (cmi5 §10.2.5) by what this AU reported. */
  get satisfied(): boolean {
    const st = this.player?.state;
    return movedOn(this.launchData.moveOn, this.sent.completed || !!st?.completed, this.sent.passed || st?.status === 'passed');
  }

  /** Where to go after `terminated` (cmi5 §10.2.6), or null. */
  get returnURL(): string | null {
    return this.launchData.returnURL ?? null;
  }

  /** Builds and queues a statement; the queue order is the call order (enqueue pushes before it awaits). */
  private send(verb: VerbName, extras: Parameters<typeof statement>[2] = {}): Promise<void> {
    return this.outbox.enqueue(statement(verb, this.ctx, extras));
  }

  /**
   * Loads statements this session left on an earlier page (they go first) — those of any other
   * session are set aside, never sent: the LMS has abandoned that session (cmi5 §9.3.6) — then
   * sends `initialized` (§9.3.2).
   */
  async initialize(): Promise<void> {
    if (this.initialized) return;
    this.initialized = true;
    await this.outbox.open((s) => sessionOf(s) === this.sessionId);
    await this.send('initialized');
  }

  /** Reports the player's events from now on. */
  connect(player: LessonPlayer): void {
    this.player = player;
    this.ctx.name = { 'ja-JP': player.lesson.data.title.ja, 'en-US': player.lesson.data.title.en };
    this.off?.();
    this.off = player.subscribe((state, e) => {
      if (e) this.onEvent(player, state.progress, e);
    });
  }

  /** Queues the statements of one event synchronously, so they keep the events' order. */
  private onEvent(player: LessonPlayer, progress: number, e: PlayerEvent): void {
    if (this.terminated) return;
    const unknowns = Object.keys(player.unknowns).length ? { [UNKNOWNS_EXT]: { ...player.unknowns } } : {};
    if (e.type === 'step-completed') {
      void this.send('progressed', { result: { extensions: { [PROGRESS_EXT]: Math.round(progress * 100) } } });
    } else if (e.type === 'answered') {
      const q = player.lesson.questions.find((x) => x.id === e.questionId);
      if (!q) return;
      void this.send('answered', {
        object: questionObject(this.launch.activityId, q.id, q.kind, { 'ja-JP': q.prompt.ja, 'en-US': q.prompt.en }, interactionDetail(player, q)),
        result: { success: e.correct, response: String(e.value), extensions: { 'https://meniscus.app/xapi/attempt': e.attempts } },
        contextExtensions: unknowns,
      });
    } else if (e.type === 'finished' && this.recordsResults) {
      // cmi5 §10.2.2: in Browse and Review no completed, passed or failed
      const duration = isoDuration(this.now() - this.started);
      const score = { scaled: round4(e.scaled), raw: e.raw, min: 0, max: e.max };
      const mastery = this.masteryScore !== undefined ? { [MASTERY_EXT]: this.masteryScore } : {};
      if (player.state.completed && !this.sent.completed) {
        this.sent.completed = true;
        void this.send('completed', { result: { completion: true, duration } });
      }
      // §9.3.4: passed once per registration; §9.3.5: no failed after passed
      if (e.passed && !this.sent.passed) {
        this.sent.passed = true;
        void this.send('passed', { result: { score, success: true, duration }, contextExtensions: { ...mastery, ...unknowns } });
      } else if (!e.passed && !this.sent.passed && !this.sent.failed) {
        this.sent.failed = true;
        void this.send('failed', { result: { score, success: false, duration }, contextExtensions: { ...mastery, ...unknowns } });
      }
    }
    if (e.type !== 'language' && this.launchData.launchMode !== 'Review') void this.saveState(player.snapshot());
  }

  /** Writes the AU's State document (and this device's copy); `snapshot` null forgets the progress ("Start again"). */
  async saveState(snapshot: unknown, opts: { keepalive?: boolean } = {}): Promise<void> {
    const doc: AuState = { v: 1, savedAt: new Date(this.now()).toISOString(), snapshot, sent: { ...this.sent } };
    await this.kv?.put(this.localKey, doc).catch(() => undefined);
    try {
      await this.docs.put('activities/state', this.stateParams(AU_STATE_ID), doc, opts);
    } catch (e) {
      const msg = `AU state not saved: ${e instanceof Error ? e.message : String(e)}`;
      if (!this.problems.includes(msg)) this.problems.push(msg);
    }
  }

  /** cmi5 §9.3.8: `terminated` is the last statement; the flag is set first, so nothing is queued after it. */
  async terminate(): Promise<void> {
    if (this.terminated) return;
    this.terminated = true;
    this.off?.();
    await this.send('terminated', { result: { duration: isoDuration(this.now() - this.started) } });
    await this.outbox.flush();
  }

  /**
   * The page is going away (pagehide): `terminated` is queued last, and everything still queued
   * goes in one POST with keepalive, which outlives the page (the LRS keeps one copy of a
   * statement it already has). What it misses stays in the saved queue, but a later launch will
   * not send it: the LMS has ended this session.
   */
  terminateOnPagehide(): void {
    if (this.terminated) return;
    this.terminated = true;
    this.off?.();
    void this.send('terminated', { result: { duration: isoDuration(this.now() - this.started) } });
    const batch = this.outbox.queued;
    this.outbox.close();
    if (batch.length) void this.docs.postStatements(batch, { keepalive: true }).catch(() => undefined);
  }
}

function round4(x: number): number {
  return Math.round(x * 1e4) / 1e4;
}
