// The cmi5 client (issue 6): launched with cmi5 parameters, it fetches the auth token, strips
// the parameters from the URL, and reports the LessonPlayer to the LRS: `initialized` first,
// `progressed` per step, `answered` with the result per answer, `completed` and `passed` or
// `failed` with the score, `terminated` last. Statements go through the Outbox, so they survive
// the LRS being down. The credential lives only inside this object's xAPI client (memory): it
// is not stored, logged, put in a URL or serialised (toJSON leaves it out) — issue 7.

import type { LessonPlayer, PlayerEvent } from '../lesson/LessonPlayer';
import { type FetchLike, HttpError, xapiClient } from './http';
import { type Cmi5Launch, parseCmi5Launch, stripLaunchParams } from './launch';
import { Outbox, type OutboxStatus } from './Outbox';
import { isoDuration, PROGRESS_EXT, questionObject, type StatementContext, statement, uuid, type VerbName } from './statements';
import { MemoryOutboxStore, type OutboxStore } from './stores';

export interface Cmi5Options {
  fetch?: FetchLike;
  store?: OutboxStore;
  onStatus?: (s: OutboxStatus) => void;
  baseDelay_ms?: number;
  maxDelay_ms?: number;
  /** strip the launch parameters from the address bar (default: true in a browser) */
  stripUrl?: boolean;
  now?: () => number;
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

export class Cmi5Client {
  readonly outbox: Outbox;
  readonly sessionId = uuid();
  private readonly ctx: StatementContext;
  private readonly started: number;
  private readonly now: () => number;
  private initialized = false;
  private terminated = false;
  private off: (() => void) | null = null;

  /** From a launch URL: validates the parameters, gets the token, strips the URL. */
  static async launch(url: string | URL, opts: Cmi5Options = {}): Promise<Cmi5Client> {
    const launch = parseCmi5Launch(url);
    const fetchFn = opts.fetch ?? (globalThis.fetch as unknown as FetchLike);
    if (opts.stripUrl ?? typeof window !== 'undefined') stripLaunchParams();
    const token = await fetchAuthToken(launch.fetch, fetchFn);
    return new Cmi5Client(launch, `Basic ${token}`, opts);
  }

  constructor(
    readonly launch: Cmi5Launch,
    auth: string,
    opts: Cmi5Options = {},
  ) {
    const xapi = xapiClient(launch.endpoint, auth, opts.fetch ?? (globalThis.fetch as unknown as FetchLike));
    this.outbox = new Outbox((s) => xapi.sendStatement({ statement: s as never }), {
      store: opts.store ?? new MemoryOutboxStore(),
      onStatus: opts.onStatus,
      baseDelay_ms: opts.baseDelay_ms,
      maxDelay_ms: opts.maxDelay_ms,
    });
    this.now = opts.now ?? Date.now;
    this.started = this.now();
    this.ctx = { actor: launch.actor, registration: launch.registration, activityId: launch.activityId, sessionId: this.sessionId };
  }

  /** The launch without the credential (safe to log). */
  toJSON(): Record<string, unknown> {
    return { endpoint: this.launch.endpoint, registration: this.launch.registration, activityId: this.launch.activityId, sessionId: this.sessionId };
  }

  /** Builds and queues a statement; the queue order is the call order (enqueue pushes before it awaits). */
  private send(verb: VerbName, extras: Parameters<typeof statement>[2] = {}): Promise<void> {
    return this.outbox.enqueue(statement(verb, this.ctx, extras));
  }

  /** Loads statements left by an earlier session (they go first), then sends `initialized`. */
  async initialize(): Promise<void> {
    if (this.initialized) return;
    this.initialized = true;
    await this.outbox.open();
    await this.send('initialized');
  }

  /** Reports the player's events from now on. */
  connect(player: LessonPlayer): void {
    this.ctx.name = { 'ja-JP': player.lesson.data.title.ja, 'en-US': player.lesson.data.title.en };
    this.off?.();
    this.off = player.subscribe((state, e) => {
      if (e) this.onEvent(player, state.progress, e);
    });
  }

  /** Queues the statements of one event synchronously, so they keep the events' order. */
  private onEvent(player: LessonPlayer, progress: number, e: PlayerEvent): void {
    if (this.terminated) return;
    if (e.type === 'step-completed') {
      void this.send('progressed', { result: { extensions: { [PROGRESS_EXT]: Math.round(progress * 100) } } });
    } else if (e.type === 'answered') {
      const q = player.lesson.questions.find((x) => x.id === e.questionId);
      if (!q) return;
      void this.send('answered', {
        object: questionObject(this.launch.activityId, q.id, q.kind, { 'ja-JP': q.prompt.ja, 'en-US': q.prompt.en }),
        result: { success: e.correct, response: String(e.value), extensions: { 'https://meniscus.app/xapi/attempt': e.attempts } },
      });
    } else if (e.type === 'finished') {
      const duration = isoDuration(this.now() - this.started);
      const score = { scaled: round4(e.scaled), raw: e.raw, min: 0, max: e.max };
      if (player.state.completed) void this.send('completed', { result: { completion: true, duration } });
      void this.send(e.passed ? 'passed' : 'failed', { result: { score, success: e.passed, duration } });
    }
  }

  /** Sends `terminated` (last) and tries to deliver everything. */
  async terminate(): Promise<void> {
    if (this.terminated) return;
    await this.send('terminated', { result: { duration: isoDuration(this.now() - this.started) } });
    this.terminated = true;
    this.off?.();
    await this.outbox.flush();
  }
}

function round4(x: number): number {
  return Math.round(x * 1e4) / 1e4;
}
