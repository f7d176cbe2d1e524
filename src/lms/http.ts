// The xAPI transport: @xapi/xapi with an adapter over an injectable fetch that keeps the HTTP
// status (the library's own fetch adapter drops it), so the outbox can tell a retryable 5xx or
// network failure from a 409 "already stored". The Authorization header never leaves here.

import XAPI from '@xapi/xapi';

interface AdapterRequest {
  url: string;
  method: string;
  headers?: Record<string, string>;
  data?: unknown;
}
type AdapterFunction = NonNullable<ConstructorParameters<typeof XAPI>[0]['adapter']>;

export class HttpError extends Error {
  constructor(
    readonly status: number,
    body: string,
  ) {
    // the body is the server's text; keep it short and never include request headers
    super(`HTTP ${status}: ${body.slice(0, 200)}`);
    this.name = 'HttpError';
  }
}

export type FetchLike = (input: string, init: { method: string; headers: Record<string, string>; body?: string; signal?: AbortSignal }) => Promise<{ ok: boolean; status: number; text(): Promise<string>; headers: { entries(): IterableIterator<[string, string]> } }>;

export function fetchAdapter(fetchFn: FetchLike, timeout_ms = 15_000): AdapterFunction {
  return (async ({ url, method, headers, data }: AdapterRequest) => {
    const h: Record<string, string> = { ...(headers ?? {}) };
    let body: string | undefined;
    if (data !== undefined) {
      body = typeof data === 'string' ? data : JSON.stringify(data);
      if (!Object.keys(h).some((k) => k.toLowerCase() === 'content-type')) h['Content-Type'] = 'application/json';
    }
    const ctrl = typeof AbortController === 'function' ? new AbortController() : null;
    const timer = ctrl ? setTimeout(() => ctrl.abort(), timeout_ms) : null;
    try {
      const res = await fetchFn(url, { method, headers: h, body, signal: ctrl?.signal });
      const text = await res.text();
      if (!res.ok) throw new HttpError(res.status, text);
      let parsed: unknown = text;
      try {
        parsed = JSON.parse(text);
      } catch {
        // not JSON: keep the text
      }
      return { data: parsed, headers: Object.fromEntries(res.headers.entries()), status: res.status };
    } finally {
      if (timer) clearTimeout(timer);
    }
  }) as AdapterFunction;
}

/** An xAPI client for `endpoint` with `Authorization: <auth>` ("Basic …"). */
export function xapiClient(endpoint: string, auth: string, fetchFn: FetchLike): XAPI {
  return new XAPI({ endpoint, auth, version: '1.0.3', adapter: fetchAdapter(fetchFn) });
}
