// The teacher's results from statements the lab's own cmi5 client made (a lesson
// player through Cmi5Client, captured at the LRS's door): per lesson and learner the status,
// score, answers, the learner's unknown beside their numeric answer, the time spent; a CSV that
// spreadsheet programs open with Japanese intact; malformed statements counted and skipped;
// each LRS failure named.
import { describe, expect, it } from 'vitest';
import { LessonPlayer } from '../../src/lesson/index';
import { Cmi5Client, type FetchLike } from '../../src/lms/index';
import { basicAuth, fetchStatements, LrsError } from '../../src/lms/lrs-query';
import { durationSeconds, resultsCsv, summarise } from '../../src/lms/results';
import { loadLesson } from '../lesson/helpers';

/** An LRS door that keeps every statement POSTed (and answers 404 to documents). */
function capture(): { fetch: FetchLike; got: unknown[] } {
  const got: unknown[] = [];
  const res = (status: number, text = '') => ({ ok: status < 300, status, text: async () => text, headers: new Headers() });
  const fetch: FetchLike = async (url, init) => {
    if (url.includes('/fetch')) return res(200, JSON.stringify({ 'auth-token': 'dTpw' }));
    if (url.includes('/statements') && init.method === 'POST') {
      const b = JSON.parse(init.body ?? 'null');
      got.push(...(Array.isArray(b) ? b : [b]));
      return res(200, '[]');
    }
    return res(404);
  };
  return { fetch, got };
}

async function learnerDoes(name: string, lessonFile: string, act: (p: LessonPlayer) => void, got: ReturnType<typeof capture>, t0: number) {
  const registration = crypto.randomUUID();
  const u = new URL('https://meniscus.example/index.html');
  for (const [k, v] of Object.entries({ endpoint: 'https://lrs.example/xAPI/', fetch: 'https://lms.example/fetch', registration, activityId: `https://school.example/au/${lessonFile}`, actor: JSON.stringify({ name, account: { homePage: 'https://lms.example', name: name.toLowerCase() } }) })) u.searchParams.set(k, v);
  let now = t0;
  const client = await Cmi5Client.launch(u, { fetch: got.fetch, stripUrl: false, now: () => now });
  const player = new LessonPlayer(loadLesson(lessonFile), { seed: `${registration}|${name}` });
  await client.initialize();
  client.connect(player);
  act(player);
  now += 754_000;
  await client.terminate();
  await client.outbox.drainAll(5_000);
  return player;
}

describe('the results table', () => {
  it('summarises two learners: status, score, answers against their own unknowns, time spent; CSV with a BOM', async () => {
    const lrs = capture();
    const a = await learnerDoes('Hanako', '02-titration.json', (p) => p.answer('conc', Number((p.unknowns.c_NaOH * 1.02).toFixed(4))), lrs, 0);
    const b = await learnerDoes('Taro', '02-titration.json', (p) => p.answer('conc', 0.5), lrs, 0);
    const { rows, bad } = summarise([...lrs.got, { id: 'x' }, 42, { actor: {}, verb: { id: 'v' } }]);
    expect(bad).toBe(3);
    expect(rows.map((r) => r.learner)).toEqual(['Hanako', 'Taro']);
    const [ra, rb] = rows;
    expect(ra.unknowns.c_NaOH).toBe(a.unknowns.c_NaOH);
    expect(rb.unknowns.c_NaOH).toBe(b.unknowns.c_NaOH);
    expect(ra.unknowns.c_NaOH).not.toBe(rb.unknowns.c_NaOH);
    expect(ra.answers).toEqual([{ question: 'conc', response: String(Number((a.unknowns.c_NaOH * 1.02).toFixed(4))), success: true }]);
    expect(rb.answers[0].success).toBe(false);
    expect(ra.time_s).toBe(754);
    expect(ra.sessions).toBe(1);
    expect(ra.status).toBe('in progress'); // steps not done, not handed in
    expect(ra.title['ja-JP']).toBe(loadLesson('02-titration.json').data.title.ja);
    const csv = resultsCsv(rows, { lesson: 'レッスン', learner: '学習者', learnerId: 'ID', status: '状態', score: '得点', time: '時間', sessions: '回数', answers: '解答', unknowns: '未知', last: '最終', statusText: (s) => s, titleOf: (r) => r.title['ja-JP'] ?? r.lesson });
    expect(csv.charCodeAt(0)).toBe(0xfeff);
    const lines = csv.slice(1).split('\r\n');
    expect(lines[0]).toBe('レッスン,学習者,ID,状態,得点,時間,回数,解答,未知,最終');
    expect(lines[1]).toContain('中和滴定');
    expect(lines[1]).toContain(`c_NaOH = ${a.unknowns.c_NaOH}`);
    expect(lines).toHaveLength(4); // header, two rows, the final CRLF
  });

  it('a passed lesson: status and score; a formula-looking name is defused in the CSV', async () => {
    const lrs = capture();
    await learnerDoes('=HYPERLINK("x")', '04-precipitation.json', (p) => {
      p.observe({ time_s: 1, report: { time_s: 1, containers: { salt: { volume_mL: 10, solids_mg: { AgCl: 5 } }, lead: { volume_mL: 5, solids_mg: { PbI2: 9 } } }, totals: { spilled_mL: 0 } }, events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {} } });
      p.answer('agcl-colour', 'white');
      p.answer('pbi2-colour', 'yellow');
    }, lrs, 0);
    const { rows } = summarise(lrs.got);
    expect(rows[0].status).toBe('passed');
    expect(rows[0].score).toBe(1);
    const csv = resultsCsv(rows, { lesson: 'l', learner: 'n', learnerId: 'i', status: 's', score: 'p', time: 't', sessions: 'x', answers: 'a', unknowns: 'u', last: 'z', statusText: (s) => s, titleOf: (r) => r.lesson });
    expect(csv).toContain(`"'=HYPERLINK(""x"")"`);
    expect(csv).toContain(',100,');
  });

  it('reads ISO 8601 durations', () => {
    expect(durationSeconds('PT12.5S')).toBe(12.5);
    expect(durationSeconds('PT1H2M3S')).toBe(3723);
    expect(durationSeconds('P1DT1S')).toBe(86401);
    expect(durationSeconds('PT')).toBeNaN();
    expect(durationSeconds('12')).toBeNaN();
  });
});

describe('reading an LRS', () => {
  const answer = (status: number, text: string) => async () => ({ ok: status < 300, status, text: async () => text });
  it('follows more links and sends basic auth', async () => {
    const seen: string[] = [];
    const pages: Record<string, string> = {
      'https://lrs.example/xAPI/statements?limit=500': JSON.stringify({ statements: [{ id: 1 }], more: '/xAPI/statements?page=2' }),
      'https://lrs.example/xAPI/statements?page=2': JSON.stringify({ statements: [{ id: 2 }], more: '' }),
    };
    const got = await fetchStatements('https://lrs.example/xAPI', basicAuth('教師', 'p:w'), async (url, init) => {
      seen.push(init.headers.Authorization);
      return { ok: true, status: 200, text: async () => pages[url] ?? '{}' };
    });
    expect(got).toEqual([{ id: 1 }, { id: 2 }]);
    expect(seen[0]).toBe(`Basic ${Buffer.from('教師:p:w').toString('base64')}`);
  });
  it.each([
    ['unreachable', async () => Promise.reject(new TypeError('Failed to fetch'))],
    ['credentials', answer(401, 'no')],
    ['credentials', answer(403, 'no')],
    ['http', answer(500, 'oops')],
    ['malformed', answer(200, '<html>')],
    ['malformed', answer(200, '{"statements": 3}')],
  ] as const)('names the failure: %s', async (kind, f) => {
    await expect(fetchStatements('https://lrs.example/xAPI/', 'Basic x', f)).rejects.toMatchObject({ kind });
  });
  it('refuses an endpoint with credentials in it, or not http(s)', async () => {
    for (const e of ['https://u:p@lrs.example/xAPI/', 'javascript:alert(1)', 'lrs']) await expect(fetchStatements(e, 'Basic x', answer(200, '{}'))).rejects.toBeInstanceOf(LrsError);
  });
});
