// The LMS side of a cmi5 launch, for the tests, in front of a real Ralph LRS:
//   POST /lms/fetch                      the one-time auth token (cmi5 §8.2)
//   /xAPI/activities/state, /xAPI/agents/profile   the documents the LMS writes before launch
//        (LMS.LaunchData, cmi5LearnerPreferences) and the AU's own state, kept in memory —
//        Ralph 5.1 implements only the Statement resource, which is where the results go:
//   /xAPI/statements                     passed through to Ralph (a test can fail chosen POSTs)
//   anything else                        the files of `dir` (the built app or an unzipped
//        package), with the production CSP but framing allowed from this origin (an LMS iframe)
// Everything is on one origin, so the app's `connect-src 'self'` holds.
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { createServer as netServer } from 'node:net';
import { tmpdir } from 'node:os';
import { extname, join, normalize, sep } from 'node:path';
import { promisify } from 'node:util';
import { CSP, HEADERS } from '../../scripts/serve.mjs';

const run = promisify(execFile);
const SCRIPT = new URL('../../scripts/ralph.sh', import.meta.url).pathname;
export const RALPH_USER = 'meniscus';
export const RALPH_PASS = 'meniscus-test';
const AUTH = `Basic ${Buffer.from(`${RALPH_USER}:${RALPH_PASS}`).toString('base64')}`;
const MIME = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.svg': 'image/svg+xml', '.xml': 'application/xml' };

export function freePort() {
  return new Promise((resolve, reject) => {
    const s = netServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const a = s.address();
      s.close(() => resolve(a.port));
    });
  });
}

export class RalphLrs {
  constructor(port) {
    this.port = port;
    this.dir = mkdtempSync(join(tmpdir(), 'meniscus-ralph-'));
  }
  get endpoint() {
    return `http://127.0.0.1:${this.port}/xAPI/`;
  }
  async start() {
    try {
      await run('bash', [SCRIPT, 'start', this.dir, String(this.port)], { timeout: 300_000 });
    } catch (e) {
      throw new Error(`Ralph LRS could not start (scripts/ralph.sh start): ${e.stderr || e.message}`);
    }
  }
  async stop() {
    await run('bash', [SCRIPT, 'stop', this.dir], { timeout: 30_000 });
  }
  /** Every statement of a registration, oldest first. */
  async statements(registration) {
    const out = [];
    let url = `${this.endpoint}statements?registration=${registration}&limit=100`;
    while (url) {
      const res = await fetch(url, { headers: { Authorization: AUTH, 'X-Experience-API-Version': '1.0.3' } });
      if (!res.ok) throw new Error(`GET statements: ${res.status} ${await res.text()}`);
      const body = await res.json();
      out.push(...body.statements);
      url = body.more ? new URL(body.more, `http://127.0.0.1:${this.port}`).toString() : null;
    }
    return out.sort((a, b) => String(a.stored).localeCompare(String(b.stored)) || String(a.timestamp).localeCompare(String(b.timestamp)));
  }
}

const docKey = (resource, q) =>
  resource === 'activities/state' ? `state|${q.get('activityId')}|${canonAgent(q.get('agent'))}|${q.get('registration') ?? ''}|${q.get('stateId')}` : `profile|${canonAgent(q.get('agent'))}|${q.get('profileId')}`;

function canonAgent(s) {
  try {
    const a = JSON.parse(s ?? '');
    return a.account ? `${a.account.homePage}::${a.account.name}` : String(a.mbox);
  } catch {
    return String(s);
  }
}

/**
 * Starts the stub on a free port. `dir`: files to serve; `ralph`: the LRS; `failPost(statement)`
 * → an HTTP status to answer instead of passing a statement POST through (or undefined).
 */
export async function startLmsStub({ dir, ralph, failPost = () => undefined, extraFiles = {}, connectSrc = '' }) {
  const docs = new Map();
  const log = { tokens: 0, statementPosts: [], keepaliveBatches: 0, authHeaders: [], requests: [] };
  // framing from this origin (an LMS iframe); `connectSrc` adds hosts the pages may reach (the results page's LRS)
  const frameCsp = CSP.replace("frame-ancestors 'none'", "frame-ancestors 'self'").replace("connect-src 'self'", `connect-src 'self'${connectSrc ? ` ${connectSrc}` : ''}`);
  const headers = { ...HEADERS, 'Content-Security-Policy': frameCsp };
  const server = createServer(async (req, res) => {
    const u = new URL(req.url, 'http://x');
    const body = await new Promise((r) => {
      const chunks = [];
      req.on('data', (c) => chunks.push(c));
      req.on('end', () => r(Buffer.concat(chunks)));
    });
    try {
      if (u.pathname === '/lms/fetch') {
        log.tokens++;
        if (req.method !== 'POST') return void res.writeHead(405).end();
        return void res.writeHead(200, { 'Content-Type': 'application/json' }).end(JSON.stringify({ 'auth-token': Buffer.from(`${RALPH_USER}:${RALPH_PASS}`).toString('base64') }));
      }
      // an "LRS" that answers statements that are not (malformed), or not xAPI at all
      if (u.pathname === '/malformed/xAPI/statements') return void res.writeHead(200, { 'Content-Type': 'application/json' }).end(JSON.stringify({ statements: [{ id: 'x' }, 7, { actor: {}, verb: {} }], more: '' }));
      if (u.pathname === '/notxapi/xAPI/statements') return void res.writeHead(200, { 'Content-Type': 'text/html' }).end('<!doctype html><p>a login page</p>');
      if (u.pathname.startsWith('/xAPI/')) {
        log.authHeaders.push(req.headers.authorization ?? '');
        if (req.headers.authorization !== AUTH) return void res.writeHead(401).end('unauthorised');
        const resource = u.pathname.slice('/xAPI/'.length);
        log.requests.push(`${req.method} ${resource}${u.searchParams.get('stateId') ? ` ${u.searchParams.get('stateId')}` : ''}${u.searchParams.get('profileId') ? ` ${u.searchParams.get('profileId')}` : ''}`);
        if (resource === 'activities/state' || resource === 'agents/profile') {
          const key = docKey(resource, u.searchParams);
          const single = u.searchParams.has(resource === 'activities/state' ? 'stateId' : 'profileId');
          if (req.method === 'GET' && !single) {
            // the ids of the documents (xAPI §2.7.2 / §2.7.4)
            const prefix = key.slice(0, key.lastIndexOf('|') + 1);
            const ids = [...docs.keys()].filter((k) => k.startsWith(prefix)).map((k) => k.slice(prefix.length));
            return void res.writeHead(200, { 'Content-Type': 'application/json' }).end(JSON.stringify(ids));
          }
          if (req.method === 'GET') {
            if (!docs.has(key)) return void res.writeHead(404).end();
            return void res.writeHead(200, { 'Content-Type': 'application/json' }).end(JSON.stringify(docs.get(key)));
          }
          if (req.method === 'PUT' || req.method === 'POST') {
            docs.set(key, JSON.parse(body.toString('utf8')));
            return void res.writeHead(204).end();
          }
          return void res.writeHead(405).end();
        }
        if (resource === 'statements' && req.method === 'POST') {
          const parsed = JSON.parse(body.toString('utf8'));
          const list = Array.isArray(parsed) ? parsed : [parsed];
          if (Array.isArray(parsed)) log.keepaliveBatches++;
          log.statementPosts.push(...list.map((s) => s.verb?.id?.split('/').pop()));
          const status = list.length === 1 ? failPost(list[0]) : undefined;
          if (status) return void res.writeHead(status, { 'Content-Type': 'text/plain' }).end(`refused by the test (${status})`);
        }
        const r = await fetch(`${ralph.endpoint}${resource}${u.search}`, {
          method: req.method,
          headers: { Authorization: AUTH, 'X-Experience-API-Version': '1.0.3', 'Content-Type': 'application/json' },
          body: req.method === 'GET' || req.method === 'HEAD' ? undefined : body,
        });
        const text = await r.text();
        return void res.writeHead(r.status, { 'Content-Type': r.headers.get('content-type') ?? 'application/json' }).end(text);
      }
      // static files
      if (extraFiles[u.pathname]) {
        const [type, text] = extraFiles[u.pathname];
        return void res.writeHead(200, { ...headers, 'Content-Type': type }).end(text);
      }
      let path = decodeURIComponent(u.pathname);
      if (path.endsWith('/')) path += 'index.html';
      const file = normalize(join(dir, path));
      if (!file.startsWith(dir + sep) || !statSync(file, { throwIfNoEntry: false })?.isFile()) return void res.writeHead(404, headers).end('not found');
      res.writeHead(200, { ...headers, 'Content-Type': MIME[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
    } catch (e) {
      res.writeHead(500).end(String(e));
    }
  });
  const port = await freePort();
  await new Promise((r) => server.listen(port, '127.0.0.1', r));
  const origin = `http://127.0.0.1:${port}`;
  return {
    origin,
    log,
    /** the LMS writes a document before launch (LaunchData, learner preferences) */
    setState(activityId, actor, registration, stateId, value) {
      docs.set(docKey('activities/state', new URLSearchParams({ activityId, agent: JSON.stringify(actor), registration, stateId })), value);
    },
    setProfile(actor, profileId, value) {
      docs.set(docKey('agents/profile', new URLSearchParams({ agent: JSON.stringify(actor), profileId })), value);
    },
    getState(activityId, actor, registration, stateId) {
      return docs.get(docKey('activities/state', new URLSearchParams({ activityId, agent: JSON.stringify(actor), registration, stateId })));
    },
    /** a cmi5 launch URL (cmi5 §8.1) for `path` of the served app */
    launchUrl(path, { actor, registration, activityId }) {
      const u = new URL(path, origin);
      u.searchParams.set('endpoint', `${origin}/xAPI/`);
      u.searchParams.set('fetch', `${origin}/lms/fetch`);
      u.searchParams.set('actor', JSON.stringify(actor));
      u.searchParams.set('registration', registration);
      u.searchParams.set('activityId', activityId);
      return u.toString();
    },
    close: () =>
      new Promise((r) => {
        server.close(r);
        server.closeAllConnections();
      }),
  };
}
