// Where the outbox keeps its statements between sessions: IndexedDB in the browser (survives a
// reload or a crash), memory headless. Statements hold no credentials. Saved data that
// is not a list of statements is set aside under another key with a message, never crashing.

import { IndexedDbKV } from '../storage/kv';

export interface StoredStatement {
  statement: { id: string; [k: string]: unknown };
  attempts: number;
}

export interface OutboxStore {
  load(): Promise<StoredStatement[]>;
  save(items: readonly StoredStatement[]): Promise<void>;
}

export class MemoryOutboxStore implements OutboxStore {
  private items: StoredStatement[] = [];
  async load(): Promise<StoredStatement[]> {
    return this.items.map((i) => structuredClone(i));
  }
  async save(items: readonly StoredStatement[]): Promise<void> {
    this.items = items.map((i) => structuredClone(i));
  }
}

/** The valid entries of saved data; `bad` counts what was not. */
export function validStored(raw: unknown): { items: StoredStatement[]; bad: number } {
  if (!Array.isArray(raw)) return { items: [], bad: raw === undefined || raw === null ? 0 : 1 };
  const items: StoredStatement[] = [];
  let bad = 0;
  for (const x of raw) {
    const s = (x as StoredStatement | null)?.statement;
    if (s && typeof s === 'object' && typeof s.id === 'string' && /^[0-9a-f-]{36}$/i.test(s.id)) items.push({ statement: s, attempts: Number((x as StoredStatement).attempts) || 0 });
    else bad++;
  }
  return { items, bad };
}

export class IndexedDbOutboxStore implements OutboxStore {
  private readonly kv: IndexedDbKV;

  constructor(
    /** one queue per registration, e.g. `outbox:<registration>` */
    private readonly key: string,
    private readonly onProblem: (message: string) => void = () => {},
    idb: IDBFactory = globalThis.indexedDB,
    dbName = 'meniscus-lms',
  ) {
    this.kv = new IndexedDbKV(dbName, idb);
  }

  async load(): Promise<StoredStatement[]> {
    const raw = await this.kv.get(this.key);
    const { items, bad } = validStored(raw);
    if (bad > 0) {
      await this.kv.put(`${this.key}:corrupt:${Date.now()}`, raw);
      this.onProblem(`${bad} saved statements could not be read and were set aside`);
    }
    return items;
  }

  async save(items: readonly StoredStatement[]): Promise<void> {
    try {
      await this.kv.put(this.key, items);
    } catch (e) {
      // a full quota must not stop the lab: the queue stays in memory and is retried on the next save
      this.onProblem(`could not save the statement queue: ${e instanceof Error ? e.name : String(e)}`);
    }
  }
}
