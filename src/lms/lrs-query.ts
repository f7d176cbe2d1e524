// Reading statements back from an LRS for the teacher's results page: GET
// /statements with basic auth, following `more` links, up to a bound. What went wrong is a
// kind the page can explain — the LRS unreachable, the credentials refused, another HTTP answer,
// an answer that is not xAPI — and never carries the credentials (they stay in the caller's
// memory, in the Authorization header of these requests only).

export type LrsProblem = 'unreachable' | 'credentials' | 'http' | 'malformed' | 'endpoint';

export class LrsError extends Error {
  constructor(
    readonly kind: LrsProblem,
    readonly status: number | null = null,
  ) {
    super(status ? `${kind} (HTTP ${status})` : kind);
    this.name = 'LrsError';
  }
}

export type QueryFetch = (url: string, init: { method: 'GET'; headers: Record<string, string> }) => Promise<{ ok: boolean; status: number; text(): Promise<string> }>;

/** Basic auth of a user (or key) and password (or secret), UTF-8 safe. */
export function basicAuth(user: string, password: string): string {
  const bytes = new TextEncoder().encode(`${user}:${password}`);
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return `Basic ${btoa(bin)}`;
}

/** The endpoint as a URL ending in '/', or null when it is not an http(s) URL. */
export function lrsEndpoint(s: string): URL | null {
  try {
    const u = new URL(s.trim());
    if (u.protocol !== 'http:' && u.protocol !== 'https:') return null;
    if (u.username || u.password) return null; // credentials go in their own fields, never in a URL
    if (!u.pathname.endsWith('/')) u.pathname += '/';
    return u;
  } catch {
    return null;
  }
}

/** Every statement the credentials may read (newest first, as the LRS gives them), at most `max`. */
export async function fetchStatements(endpoint: string, auth: string, fetchFn: QueryFetch, max = 20_000): Promise<unknown[]> {
  const base = lrsEndpoint(endpoint);
  if (!base) throw new LrsError('endpoint');
  const out: unknown[] = [];
  let url: string | null = new URL('statements?limit=500', base).toString();
  while (url && out.length < max) {
    let res: Awaited<ReturnType<QueryFetch>>;
    try {
      res = await fetchFn(url, { method: 'GET', headers: { Authorization: auth, 'X-Experience-API-Version': '1.0.3', Accept: 'application/json' } });
    } catch {
      throw new LrsError('unreachable');
    }
    if (res.status === 401 || res.status === 403) throw new LrsError('credentials', res.status);
    if (!res.ok) throw new LrsError('http', res.status);
    let body: { statements?: unknown; more?: unknown };
    try {
      body = JSON.parse(await res.text());
    } catch {
      throw new LrsError('malformed');
    }
    if (!body || !Array.isArray(body.statements)) throw new LrsError('malformed');
    out.push(...body.statements);
    url = typeof body.more === 'string' && body.more ? new URL(body.more, base).toString() : null;
  }
  return out.slice(0, max);
}
