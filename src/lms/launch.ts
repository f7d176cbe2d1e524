// cmi5 launch parameters (cmi5 spec §8.1): endpoint, fetch, actor, registration, activityId,
// validated with zod so that a bad or hostile launch URL is refused with the parameter named
//. After launch the parameters are stripped from the address bar (history.replaceState)
// so the one-time fetch URL and the learner's identity do not linger in history or screenshots.

import { z } from 'zod';

export class LaunchError extends Error {
  constructor(
    readonly param: string,
    message: string,
  ) {
    super(`${param}: ${message}`);
    this.name = 'LaunchError';
  }
}

const httpUrl = z
  .string()
  .max(2000)
  .refine((s) => {
    try {
      const u = new URL(s);
      return u.protocol === 'https:' || u.protocol === 'http:';
    } catch {
      return false;
    }
  }, 'expected an http(s) URL');

const Account = z.strictObject({ homePage: z.string().max(2000), name: z.string().min(1).max(500) });
export const Actor = z.object({
  objectType: z.literal('Agent').optional(),
  name: z.string().max(500).optional(),
  account: Account.optional(),
  mbox: z.string().regex(/^mailto:[^@\s]+@[^@\s]+$/, 'expected mailto:…').max(500).optional(),
}).refine((a) => !!a.account !== !!a.mbox, 'expected exactly one of account or mbox');
export type Actor = z.infer<typeof Actor>;

const uuid = z.string().regex(/^[0-9a-f]{8}-[0-9a-f]{4}-[1-8][0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}$/i, 'expected a UUID');

export interface Cmi5Launch {
  endpoint: string;
  fetch: string;
  actor: Actor;
  registration: string;
  activityId: string;
}

export const LAUNCH_PARAMS = ['endpoint', 'fetch', 'actor', 'registration', 'activityId'] as const;

/** The launch parameters of a cmi5 launch URL; throws LaunchError naming the first bad one. */
export function parseCmi5Launch(url: string | URL): Cmi5Launch {
  const q = new URL(String(url)).searchParams;
  const need = (k: string): string => {
    const v = q.get(k);
    if (v === null || v === '') throw new LaunchError(k, 'missing');
    return v;
  };
  const check = <T>(k: string, schema: z.ZodType<T>, v: unknown): T => {
    const r = schema.safeParse(v);
    if (!r.success) throw new LaunchError(k, r.error.issues[0]?.message ?? 'invalid');
    return r.data;
  };
  const endpoint = check('endpoint', httpUrl, need('endpoint'));
  const fetchUrl = check('fetch', httpUrl, need('fetch'));
  let actorJson: unknown;
  try {
    actorJson = JSON.parse(need('actor'));
  } catch (e) {
    if (e instanceof LaunchError) throw e;
    throw new LaunchError('actor', 'expected JSON');
  }
  const actor = check('actor', Actor, actorJson);
  const registration = check('registration', uuid, need('registration'));
  const activityId = check('activityId', z.string().min(1).max(2000).regex(/^[a-z][a-z0-9+.-]*:/i, 'expected an IRI'), need('activityId'));
  return { endpoint: endpoint.endsWith('/') ? endpoint : `${endpoint}/`, fetch: fetchUrl, actor, registration, activityId };
}

/** True when a launch URL's query carries cmi5 launch parameters (cmi5 §8.1), valid or not: the app then connects as a cmi5 AU and parseCmi5Launch names any bad one. */
export function isCmi5Launch(q: URLSearchParams): boolean {
  return q.has('endpoint') && q.has('fetch') && q.has('registration');
}

/** The URL with the launch parameters removed. */
export function withoutLaunchParams(url: string | URL): string {
  const u = new URL(String(url));
  for (const k of LAUNCH_PARAMS) u.searchParams.delete(k);
  return u.toString();
}

/** Removes the launch parameters from the address bar without a reload. */
export function stripLaunchParams(loc: { href: string } = globalThis.location, history: Pick<History, 'replaceState'> | undefined = globalThis.history): void {
  if (!loc || !history) return;
  history.replaceState(null, '', withoutLaunchParams(loc.href));
}
