// Where the outbox keeps its statements between sessions: IndexedDB in the browser (survives a
// reload or a crash), memory headless. Statements hold no credentials (issue 7). Saved data that
// is not a list of statements is set aside under another key with a message, never crashing.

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
  private db: Promise<IDBDatabase> | null = null;

  constructor(
    /** one queue per registration, e.g. `outbox:<registration>` */
    private readonly key: string,
    private readonly onProblem: (message: string) => void = () => {},
    private readonly idb: IDBFactory = globalThis.indexedDB,
    private readonly dbName = 'meniscus-lms',
  ) {}

  private open(): Promise<IDBDatabase> {
    this.db ??= new Promise((resolve, reject) => {
      const req = this.idb.open(this.dbName, 1);
      req.onupgradeneeded = () => req.result.createObjectStore('kv');
      req.onsuccess = () => resolve(req.result);
      req.onerror = () => reject(req.error);
    });
    return this.db;
  }

  private async tx<T>(mode: IDBTransactionMode, f: (s: IDBObjectStore) => IDBRequest<T>): Promise<T> {
    const db = await this.open();
    return new Promise((resolve, reject) => {
      const t = db.transaction('kv', mode);
      const r = f(t.objectStore('kv'));
      t.oncomplete = () => resolve(r.result);
      t.onerror = () => reject(t.error);
      t.onabort = () => reject(t.error);
    });
  }

  async load(): Promise<StoredStatement[]> {
    const raw = await this.tx('readonly', (s) => s.get(this.key));
    const { items, bad } = validStored(raw);
    if (bad > 0) {
      await this.tx('readwrite', (s) => s.put(raw, `${this.key}:corrupt:${Date.now()}`));
      this.onProblem(`${bad} saved statements could not be read and were set aside`);
    }
    return items;
  }

  async save(items: readonly StoredStatement[]): Promise<void> {
    try {
      await this.tx('readwrite', (s) => s.put(items, this.key));
    } catch (e) {
      // a full quota must not stop the lab: the queue stays in memory and is retried on the next save
      this.onProblem(`could not save the statement queue: ${e instanceof Error ? e.name : String(e)}`);
    }
  }
}
