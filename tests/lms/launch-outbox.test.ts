// cmi5 launch validation and the outbox under faults: 401, 500, network errors and
// a lost response are retried with backoff; 409 counts as delivered; nothing is lost or sent
// twice; a reload resumes from IndexedDB; corrupt saved data is set aside with a message.
import 'fake-indexeddb/auto';
import { describe, expect, it } from 'vitest';
import { HttpError, IndexedDbOutboxStore, isCmi5Launch, LaunchError, MemoryOutboxStore, Outbox, parseCmi5Launch, statement, stripLaunchParams, type XapiStatement } from '../../src/lms/index';

const REG = '4a1e2b3c-1d2e-4f5a-8b6c-7d8e9f0a1b2c';
const base = () => {
  const u = new URL('https://lab.example.com/index.html?lesson=x');
  u.searchParams.set('endpoint', 'https://lrs.example.com/xapi');
  u.searchParams.set('fetch', 'https://lms.example.com/fetch/123');
  u.searchParams.set('actor', JSON.stringify({ objectType: 'Agent', account: { homePage: 'https://lms.example.com', name: 'l1' } }));
  u.searchParams.set('registration', REG);
  u.searchParams.set('activityId', 'https://meniscus.example.com/lessons/x');
  return u;
};

describe('cmi5 launch parameters', () => {
  it('parses a valid launch', () => {
    const l = parseCmi5Launch(base());
    expect(l.endpoint).toBe('https://lrs.example.com/xapi/');
    expect(l.actor.account?.name).toBe('l1');
    expect(isCmi5Launch(base().searchParams)).toBe(true);
    const noReg = base();
    noReg.searchParams.delete('registration');
    expect(isCmi5Launch(noReg.searchParams)).toBe(false);
  });

  const bad: [string, (u: URL) => void, string][] = [
    ['endpoint', (u) => u.searchParams.delete('endpoint'), 'missing'],
    ['endpoint', (u) => u.searchParams.set('endpoint', 'javascript:alert(1)'), 'http(s) URL'],
    ['fetch', (u) => u.searchParams.set('fetch', 'not a url'), 'http(s) URL'],
    ['actor', (u) => u.searchParams.set('actor', '{oops'), 'JSON'],
    ['actor', (u) => u.searchParams.set('actor', '{"name":"x"}'), 'account or mbox'],
    ['registration', (u) => u.searchParams.set('registration', '<script>'), 'UUID'],
    ['activityId', (u) => u.searchParams.set('activityId', 'no-scheme'), 'IRI'],
  ];
  for (const [param, mut, msg] of bad) {
    it(`rejects a bad ${param} naming it`, () => {
      const u = base();
      mut(u);
      expect(() => parseCmi5Launch(u)).toThrow(LaunchError);
      expect(() => parseCmi5Launch(u)).toThrow(new RegExp(`^${param}: .*${msg.replace(/[()]/g, '\\$&')}`));
    });
  }

  it('strips the launch parameters from the address bar', () => {
    let replaced = '';
    stripLaunchParams({ href: base().toString() }, { replaceState: (_d: unknown, _t: string, url?: string | URL | null) => void (replaced = String(url)) });
    expect(replaced).toBe('https://lab.example.com/index.html?lesson=x');
  });
});

const ctx = { actor: { objectType: 'Agent' as const, mbox: 'mailto:a@example.com' }, registration: REG, activityId: 'https://x.example.com/a', sessionId: 's' };
const tick = (ms = 0) => new Promise((r) => setTimeout(r, ms));

/** A fake LRS: stores by id (409 on repeats), with scripted faults. */
function fakeLrs(faults: (n: number) => 'ok' | 401 | 500 | 'network' | 'lost') {
  const stored = new Map<string, XapiStatement>();
  const order: string[] = [];
  let n = 0;
  const send = async (s: XapiStatement) => {
    const f = faults(n++);
    if (f === 401 || f === 500) throw new HttpError(f, 'nope');
    if (f === 'network') throw new TypeError('fetch failed');
    if (stored.has(s.id)) throw new HttpError(409, 'exists');
    stored.set(s.id, s);
    order.push(s.id);
    if (f === 'lost') throw new TypeError('connection reset after the LRS stored it');
  };
  return { send, stored, order, calls: () => n };
}

describe('Outbox', () => {
  it('retries 401, 500, network errors and lost responses with backoff; keeps order; no loss, no duplicates', async () => {
    const script: ('ok' | 401 | 500 | 'network' | 'lost')[] = [401, 500, 'network', 'ok', 'lost', 'ok', 500, 'ok', 'ok'];
    const lrs = fakeLrs((n) => script[n] ?? 'ok');
    const statuses: string[] = [];
    const box = new Outbox(lrs.send, { store: new MemoryOutboxStore(), baseDelay_ms: 5, maxDelay_ms: 20, onStatus: (s) => statuses.push(s.state) });
    await box.open();
    const sent = [0, 1, 2, 3].map(() => statement('progressed', ctx));
    for (const s of sent) await box.enqueue(s);
    await box.enqueue(sent[1]); // the same id again: ignored
    await box.drainAll(5000);
    expect(lrs.order).toEqual(sent.map((s) => s.id));
    expect(lrs.stored.size).toBe(4);
    expect(box.pending).toBe(0);
    expect(statuses).toContain('waiting');
    await box.enqueue(sent[0]); // already delivered: ignored
    expect(box.pending).toBe(0);
  });

  it('backs off exponentially up to the cap', async () => {
    const delays: number[] = [];
    const lrs = fakeLrs(() => 500);
    const box = new Outbox(lrs.send, { store: new MemoryOutboxStore(), baseDelay_ms: 10, maxDelay_ms: 80, random: () => 1, onStatus: (s) => s.retryIn_ms !== null && delays.push(s.retryIn_ms) });
    await box.enqueue(statement('initialized', ctx));
    await tick(400);
    box.close();
    expect(delays.slice(0, 5)).toEqual([10, 20, 40, 80, 80]);
    expect(box.pending).toBe(1);
  });

  it('sets a statement the LRS refuses (400) aside and goes on', async () => {
    const order: string[] = [];
    const bad = statement('answered', ctx);
    const box = new Outbox(
      async (s) => {
        if (s.id === bad.id) throw new HttpError(400, 'bad statement');
        order.push(s.id);
      },
      { store: new MemoryOutboxStore() },
    );
    const ok = statement('terminated', ctx);
    await box.enqueue(bad);
    await box.enqueue(ok);
    await box.drainAll(1000);
    expect(order).toEqual([ok.id]);
    expect(box.rejected.map((r) => r.statement.id)).toEqual([bad.id]);
  });

  it('survives a reload through IndexedDB: queued statements are sent by the next session', async () => {
    const key = `outbox:${REG}`;
    const down = new Outbox(async () => Promise.reject(new TypeError('offline')), { store: new IndexedDbOutboxStore(key), baseDelay_ms: 1000 });
    await down.open();
    const a = statement('initialized', ctx);
    const b = statement('progressed', ctx);
    await down.enqueue(a);
    await down.enqueue(b);
    await tick(20);
    down.close(); // the tab is closed
    const lrs = fakeLrs(() => 'ok');
    const next = new Outbox(lrs.send, { store: new IndexedDbOutboxStore(key) });
    await next.open();
    await next.drainAll(2000);
    expect(lrs.order).toEqual([a.id, b.id]);
    expect(JSON.stringify([...lrs.stored.values()])).not.toContain('Basic');
  });

  it('sets corrupt saved data aside with a message and starts clean', async () => {
    const key = 'outbox:corrupt';
    const db: IDBDatabase = await new Promise((res) => {
      const r = indexedDB.open('meniscus-lms', 1);
      r.onupgradeneeded = () => r.result.createObjectStore('kv');
      r.onsuccess = () => res(r.result);
    });
    await new Promise<void>((res) => {
      const t = db.transaction('kv', 'readwrite');
      t.objectStore('kv').put([{ statement: { id: 'not-a-uuid' } }, 42, { statement: statement('initialized', ctx), attempts: 1 }], key);
      t.oncomplete = () => res();
    });
    db.close();
    const problems: string[] = [];
    const store = new IndexedDbOutboxStore(key, (m) => problems.push(m));
    const items = await store.load();
    expect(items).toHaveLength(1);
    expect(problems[0]).toMatch(/2 saved statements could not be read and were set aside/);
  });
});
