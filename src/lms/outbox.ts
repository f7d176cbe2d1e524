// The statement outbox: statements queue while offline and through LRS faults. Statements are
// persisted before they are sent, sent one at a time in order, and removed only when the LRS
// has them: 2xx, or 409 (xAPI ids are ours, so a 409 means an earlier try that seemed to fail
// did land). Network errors, timeouts, 401, 429 and 5xx are retried with exponential backoff and
// jitter; nothing is lost, and the id makes every retry idempotent, so nothing is duplicated.
// A 400, 403, 404, 413 or 422 (the LRS refuses this statement, or this request, and a retry
// would get the same answer) would block the queue forever, so that statement is set aside in
// `rejected` (kept, reported through onRejected) and the rest go on. Statements an
// earlier session left can be set aside on open (`open(keep)`): cmi5 sessions are not revived.

import { HttpError } from './http';
import type { OutboxStore, StoredStatement } from './stores';

export interface XapiStatement {
  id: string;
  [k: string]: unknown;
}

export type OutboxStatus = { state: 'idle' | 'sending' | 'waiting'; pending: number; lastError: string | null; retryIn_ms: number | null };

export interface OutboxOptions {
  store: OutboxStore;
  /** first retry delay, ms (default 500); doubles per failure */
  baseDelay_ms?: number;
  /** the longest delay, ms (default 30 000) */
  maxDelay_ms?: number;
  random?: () => number;
  onStatus?: (s: OutboxStatus) => void;
  /** a statement was set aside: the LRS refused it for good (status), or it belongs to an ended session */
  onRejected?: (s: XapiStatement, error: string) => void;
}

/** HTTP answers that a retry cannot change: the statement is set aside, the queue goes on. */
export const REJECT_STATUSES: ReadonlySet<number> = new Set([400, 403, 404, 413, 422]);

export class Outbox {
  private queue: StoredStatement[] = [];
  readonly rejected: { statement: XapiStatement; error: string }[] = [];
  private readonly delivered = new Set<string>();
  private sending: Promise<void> | null = null;
  private timer: ReturnType<typeof setTimeout> | null = null;
  private failures = 0;
  private lastError: string | null = null;
  private retryIn: number | null = null;
  private closed = false;
  private readonly opts: Required<Omit<OutboxOptions, 'onStatus' | 'onRejected'>> & Pick<OutboxOptions, 'onStatus' | 'onRejected'>;

  constructor(
    private readonly send: (s: XapiStatement) => Promise<unknown>,
    opts: OutboxOptions,
  ) {
    this.opts = { baseDelay_ms: 500, maxDelay_ms: 30_000, random: Math.random, ...opts };
  }

  /**
   * Loads statements saved by an earlier page (a reload or a crash) and sends them first; those
   * `keep` refuses (another session's) are set aside in `rejected` instead.
   */
  async open(keep: (s: XapiStatement) => boolean = () => true): Promise<void> {
    const saved = await this.opts.store.load();
    const have = new Set(this.queue.map((q) => q.statement.id));
    const fresh = saved.filter((s) => !have.has(s.statement.id));
    const kept = fresh.filter((x) => keep(x.statement as XapiStatement));
    for (const s of fresh) if (!kept.includes(s)) this.reject(s.statement as XapiStatement, 'left by an earlier session, which the LMS has ended: not sent');
    this.queue = [...kept, ...this.queue];
    if (kept.length !== fresh.length) await this.persist();
    this.kick();
  }

  /** The queued statements, oldest first (copies), for a last send with keepalive. */
  get queued(): XapiStatement[] {
    return this.queue.map((q) => structuredClone(q.statement as XapiStatement));
  }

  private reject(s: XapiStatement, error: string): void {
    this.rejected.push({ statement: s, error });
    this.opts.onRejected?.(s, error);
  }

  get pending(): number {
    return this.queue.length;
  }

  get pendingIds(): string[] {
    return this.queue.map((q) => q.statement.id);
  }

  /** Queues a statement (ignored when its id is already queued or delivered) and starts sending. */
  async enqueue(s: XapiStatement): Promise<void> {
    if (this.delivered.has(s.id) || this.queue.some((q) => q.statement.id === s.id)) return;
    this.queue.push({ statement: s, attempts: 0 });
    await this.persist();
    this.kick();
  }

  /** Tries to send everything now (cancels a backoff wait); resolves when the queue is empty or a send failed. */
  flush(): Promise<void> {
    if (this.timer) {
      clearTimeout(this.timer);
      this.timer = null;
    }
    this.sending ??= this.drain().finally(() => {
      this.sending = null;
    });
    return this.sending;
  }

  /** Resolves when every queued statement is delivered, retrying as it goes; rejects after timeout_ms. */
  async drainAll(timeout_ms = 60_000): Promise<void> {
    const end = Date.now() + timeout_ms;
    while (this.queue.length > 0) {
      if (Date.now() > end) throw new Error(`outbox: ${this.queue.length} statements still pending (${this.lastError ?? 'no error'})`);
      await this.flush();
      if (this.queue.length > 0) await new Promise((r) => setTimeout(r, Math.min(200, this.retryIn ?? 200)));
    }
  }

  close(): void {
    this.closed = true;
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
  }

  private kick(): void {
    if (this.closed || this.sending || this.timer) return;
    void this.flush();
  }

  private async drain(): Promise<void> {
    while (this.queue.length > 0 && !this.closed) {
      const item = this.queue[0];
      this.status('sending');
      try {
        await this.send(item.statement);
        this.done(item);
      } catch (e) {
        const status = e instanceof HttpError ? e.status : 0;
        if (status === 409) {
          this.done(item);
        } else if (REJECT_STATUSES.has(status)) {
          this.queue.shift();
          this.reject(item.statement, (e as Error).message);
        } else {
          item.attempts++;
          this.failures++;
          this.lastError = e instanceof Error ? e.message : String(e);
          await this.persist();
          this.scheduleRetry();
          return;
        }
      }
      this.failures = 0;
      this.lastError = null;
      await this.persist();
    }
    this.retryIn = null;
    this.status('idle');
  }

  private done(item: StoredStatement): void {
    this.delivered.add(item.statement.id);
    this.queue.shift();
  }

  private scheduleRetry(): void {
    if (this.closed) return;
    const exp = Math.min(this.opts.maxDelay_ms, this.opts.baseDelay_ms * 2 ** Math.min(20, this.failures - 1));
    const delay = Math.round(exp * (0.5 + 0.5 * this.opts.random()));
    this.retryIn = delay;
    this.status('waiting');
    this.timer = setTimeout(() => {
      this.timer = null;
      void this.flush();
    }, delay);
  }

  private async persist(): Promise<void> {
    await this.opts.store.save(this.queue);
  }

  private status(state: OutboxStatus['state']): void {
    this.opts.onStatus?.({ state, pending: this.queue.length, lastError: this.lastError, retryIn_ms: state === 'waiting' ? this.retryIn : null });
  }
}
