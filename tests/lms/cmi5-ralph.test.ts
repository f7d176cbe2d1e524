// cmi5/xAPI against a real LRS (and under LRS faults): Ralph on 127.0.0.1 with basic
// auth and the filesystem backend. A lesson's statements are sent, read back and checked for
// order and content; Ralph is stopped mid-lesson and restarted, and nothing is lost or
// duplicated; a retry after a lost response is answered 409 and counted as delivered.
import { createServer, type Server } from 'node:http';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type LabObservation, LessonPlayer } from '../../src/lesson/index';
import { Cmi5Client } from '../../src/lms/index';
import { loadLesson } from '../lesson/helpers';
import { freePort, Ralph, RALPH_PASS, RALPH_USER } from './ralph';

const obs = (containers: Record<string, Record<string, unknown>>): LabObservation => ({
  time_s: 1,
  report: { time_s: 1, containers: Object.fromEntries(Object.entries(containers).map(([k, v]) => [k, { volume_mL: 10, ...v }])), totals: { spilled_mL: 0 } },
  events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {} },
});

let ralph: Ralph;
let fetchServer: Server;
let fetchPort: number;
let tokensIssued = 0;

beforeAll(async () => {
  ralph = new Ralph(await freePort());
  await ralph.start();
  // the LMS side of cmi5: the one-time fetch URL that hands out the auth token
  fetchServer = createServer((req, res) => {
    if (req.method !== 'POST') {
      res.writeHead(405).end();
      return;
    }
    tokensIssued++;
    res.writeHead(200, { 'Content-Type': 'application/json' }).end(JSON.stringify({ 'auth-token': Buffer.from(`${RALPH_USER}:${RALPH_PASS}`).toString('base64') }));
  });
  fetchPort = await freePort();
  await new Promise<void>((r) => fetchServer.listen(fetchPort, '127.0.0.1', () => r()));
}, 320_000);

afterAll(async () => {
  await ralph?.stop();
  await new Promise((r) => fetchServer?.close(r));
});

function launchUrl(registration: string): string {
  const u = new URL('http://127.0.0.1:5173/index.html?lesson=precipitation');
  u.searchParams.set('endpoint', ralph.endpoint);
  u.searchParams.set('fetch', `http://127.0.0.1:${fetchPort}/fetch/abc`);
  u.searchParams.set('actor', JSON.stringify({ objectType: 'Agent', name: 'Learner 42', account: { homePage: 'https://lms.example.com', name: 'learner-42' } }));
  u.searchParams.set('registration', registration);
  u.searchParams.set('activityId', 'https://meniscus.example.com/lessons/precipitation');
  return u.toString();
}

describe('cmi5 against Ralph', () => {
  it('sends a lesson in order, survives the LRS going down mid-lesson, loses and duplicates nothing', async () => {
    const registration = crypto.randomUUID();
    const logged: string[] = [];
    const client = await Cmi5Client.launch(launchUrl(registration), {
      stripUrl: false,
      baseDelay_ms: 100,
      maxDelay_ms: 800,
      onStatus: (s) => logged.push(JSON.stringify(s)),
    });
    expect(tokensIssued).toBe(1);
    expect(JSON.stringify(client)).not.toContain('Basic');
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { seed: registration });
    await client.initialize();
    client.connect(player);
    player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: {} }));
    await client.outbox.drainAll(20_000);

    // the LRS goes down in the middle of the lesson
    await ralph.stop();
    player.observe(obs({ salt: { solids_mg: { AgCl: 5 } }, lead: { solids_mg: { PbI2: 9 } } }));
    player.answer('agcl-colour', 'yellow');
    player.answer('agcl-colour', 'white');
    await client.outbox.flush();
    expect(client.outbox.pending).toBe(3);
    await new Promise((r) => setTimeout(r, 1500)); // a few backoff retries fail
    expect(client.outbox.pending).toBe(3);
    expect(logged.some((l) => l.includes('"waiting"'))).toBe(true);

    await ralph.start();
    player.answer('pbi2-colour', 'yellow'); // completes → completed, passed
    await client.terminate();
    await client.outbox.drainAll(30_000);
    expect(client.outbox.pending).toBe(0);
    expect(client.outbox.rejected).toEqual([]);

    const got = await ralph.statements(registration);
    const verbs = got.map((s) => s.verb.id.split('/').pop());
    expect(verbs).toEqual(['initialized', 'progressed', 'progressed', 'answered', 'answered', 'answered', 'completed', 'passed', 'terminated']);
    expect(new Set(got.map((s) => s.id)).size).toBe(got.length);
    for (const s of got) {
      expect(s.actor.account.name).toBe('learner-42');
      expect(s.context.registration).toBe(registration);
    }
    const answered = got.filter((s) => s.verb.id.endsWith('answered'));
    expect(answered.map((s) => [s.object.id.split('/').pop(), s.result.response, s.result.success])).toEqual([
      ['agcl-colour', 'yellow', false],
      ['agcl-colour', 'white', true],
      ['pbi2-colour', 'yellow', true],
    ]);
    const passed = got.find((s) => s.verb.id.endsWith('passed'))!;
    expect(passed.result.success).toBe(true);
    expect(passed.result.score.scaled).toBe(1);
    expect(passed.result.score.raw).toBe(4);
    expect(passed.context.contextActivities.category.map((c: { id: string }) => c.id)).toContain('https://w3id.org/xapi/cmi5/context/categories/moveon');
    expect(got[1].result.extensions['https://w3id.org/xapi/cmi5/result/extensions/progress']).toBe(25);
    // credentials are nowhere in what was logged
    expect(logged.join('\n')).not.toContain(RALPH_PASS);
  }, 240_000);

  it('a retry after a lost response is a 409 and counts as delivered: one copy in the LRS', async () => {
    const registration = crypto.randomUUID();
    let dropResponses = 1;
    const flaky: typeof fetch = async (input, init) => {
      const res = await fetch(input, init);
      if (init?.method === 'POST' && String(input).includes('/statements') && dropResponses-- > 0) throw new TypeError('network connection lost');
      return res;
    };
    const client = await Cmi5Client.launch(launchUrl(registration), { stripUrl: false, baseDelay_ms: 50, fetch: flaky as never });
    await client.initialize();
    await client.terminate();
    await client.outbox.drainAll(20_000);
    const got = await ralph.statements(registration);
    expect(got.map((s) => s.verb.id.split('/').pop())).toEqual(['initialized', 'terminated']);
  }, 60_000);
});
