// The lab autosave, so that nothing is lost. Every few seconds, when
// the page is hidden and on pagehide, the lab's snapshot goes to a key-value store (IndexedDB in
// the browser: src/lesson/autosave.ts's IndexedDbKV). On load it is validated (the envelope with
// zod, then the snapshot by restore(), which throws naming the field) and restored. A record that
// cannot be restored is set aside under `<key>:corrupt:<time>` with a notice, and the lab starts
// fresh; it never throws. A full quota is reported once with a notice, and the lab keeps running.

import type { KeyValueStore } from '../../lesson/autosave';
import { envelope, readEnvelope } from './envelope';

export const AUTOSAVE_KEY = 'lab:autosave';
export const AUTOSAVE_EVERY_MS = 3000;

export interface AutosaveTarget {
  /** the bench this lab was built for: a save from another bench is never restored */
  bench: string;
  /** the lab now (from the model's worker: a promise) */
  snapshot(): unknown;
  /** throws (naming the field) when the snapshot does not fit */
  restore(snapshot: unknown): void;
}

export type NoticeKind = 'restored' | 'corrupt' | 'quota' | 'error' | null;

export interface AutosaveStatus {
  saves: number;
  failures: number;
  lastError: string | null;
  loaded: 'restored' | 'none' | 'corrupt' | 'other-bench' | null;
  setAside: string | null;
}

export class LabAutosave {
  readonly status: AutosaveStatus = { saves: 0, failures: 0, lastError: null, loaded: null, setAside: null };
  private timer: ReturnType<typeof setInterval> | undefined;
  private saving = false;
  private again = false;

  constructor(
    private readonly store: KeyValueStore,
    private readonly target: AutosaveTarget,
    private readonly notify: (kind: NoticeKind, detail?: string) => void,
    private readonly key = AUTOSAVE_KEY,
  ) {}

  /** Restores the last save, if there is one that fits; sets a damaged one aside. Never throws. */
  async load(): Promise<AutosaveStatus['loaded']> {
    let raw: unknown;
    try {
      raw = await this.store.get(this.key);
    } catch (e) {
      this.status.lastError = String(e);
      this.notify('error', String(e));
      return (this.status.loaded = 'none');
    }
    if (raw === undefined || raw === null) return (this.status.loaded = 'none');
    const env = readEnvelope(raw);
    let problem = env.ok ? null : env.error;
    if (env.ok && env.value.bench !== this.target.bench) return (this.status.loaded = 'other-bench');
    if (env.ok) {
      try {
        this.target.restore(env.value.lab);
        this.notify('restored');
        return (this.status.loaded = 'restored');
      } catch (e) {
        problem = (e as Error).message;
      }
    }
    await this.setAside(raw, problem ?? 'invalid');
    return (this.status.loaded = 'corrupt');
  }

  private async setAside(raw: unknown, problem: string): Promise<void> {
    const aside = `${this.key}:corrupt:${Date.now()}`;
    this.status.setAside = aside;
    this.status.lastError = problem;
    try {
      await this.store.put(aside, { problem, record: raw });
      await this.store.delete(this.key);
    } catch {
      // storage itself is failing: leave it; the next save overwrites the record
    }
    console.warn(`autosave: the saved lab could not be restored (${problem}); set aside as ${aside}`);
    this.notify('corrupt', problem);
  }

  /** Saves now (coalesced: one write in flight at a time). Never throws. */
  async save(): Promise<void> {
    if (this.saving) {
      this.again = true;
      return;
    }
    this.saving = true;
    try {
      await this.store.put(this.key, envelope(this.target.bench, await this.target.snapshot()));
      this.status.saves++;
      if (this.status.failures) this.notify(null);
      this.status.failures = 0;
    } catch (e) {
      const quota = isQuota(e);
      this.status.failures++;
      this.status.lastError = `${(e as Error)?.name ?? 'Error'}: ${(e as Error)?.message ?? e}`;
      if (this.status.failures === 1) {
        console.warn(`autosave: ${this.status.lastError}`);
        this.notify(quota ? 'quota' : 'error', this.status.lastError);
      }
    } finally {
      this.saving = false;
      if (this.again) {
        this.again = false;
        void this.save();
      }
    }
  }

  /** Saves every `everyMs`, when the page is hidden and on pagehide. */
  start(everyMs = AUTOSAVE_EVERY_MS): void {
    this.timer = setInterval(() => void this.save(), everyMs);
    document.addEventListener('visibilitychange', () => {
      if (document.visibilityState === 'hidden') void this.save();
    });
    window.addEventListener('pagehide', () => void this.save());
  }

  stop(): void {
    clearInterval(this.timer);
  }
}

function isQuota(e: unknown): boolean {
  const n = (e as { name?: string })?.name;
  return n === 'QuotaExceededError' || n === 'NS_ERROR_DOM_QUOTA_REACHED' || (e as { code?: number })?.code === 22;
}
