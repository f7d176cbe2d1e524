// cmi5 conformance against a real LRS: Ralph stores the statements; the LMS's part
// (the fetch URL, LMS.LaunchData, cmi5LearnerPreferences, the AU's State document) is the stub
// in front of it (tests/lms/lms-stub.mjs). Each test reads back what Ralph stored.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type LabObservation, LessonPlayer } from '../../src/lesson/index';
import { AU_STATE_ID, Cmi5Client, MemoryOutboxStore } from '../../src/lms/index';
import { MemoryKV } from '../../src/storage/kv';
import { loadLesson } from '../lesson/helpers';
import { freePort, RalphLrs, type Stmt, startLmsStub } from './lms-stub.mjs';

const obs = (containers: Record<string, Record<string, unknown>>): LabObservation => ({
  time_s: 1,
  report: { time_s: 1, containers: Object.fromEntries(Object.entries(containers).map(([k, v]) => [k, { volume_mL: 10, ...v }])), totals: { spilled_mL: 0 } },
  events: { drops: {}, added_mL: {}, removed_mL: {}, stirred_s: {} },
});
const bothSteps = obs({ salt: { solids_mg: { AgCl: 5 } }, lead: { solids_mg: { PbI2: 9 } } });

const ACTOR = { objectType: 'Agent' as const, name: 'Hanako', account: { homePage: 'https://lms.school.example', name: 'hanako-7' } };
const ACTIVITY = 'https://school.example/au/precipitation';
const GROUPING = 'https://school.example/course/chem-1';
const SESSION_EXT = 'https://w3id.org/xapi/cmi5/context/extensions/sessionid';
const MASTERY_EXT = 'https://w3id.org/xapi/cmi5/context/extensions/masteryscore';

let ralph: RalphLrs;
let stub: Awaited<ReturnType<typeof startLmsStub>>;
let failPost: (s: { verb?: { id?: string } }) => number | undefined = () => undefined;

beforeAll(async () => {
  ralph = new RalphLrs(await freePort());
  await ralph.start();
  stub = await startLmsStub({ dir: '/nonexistent', ralph, failPost: (s: { verb?: { id?: string } }) => failPost(s) });
}, 320_000);

afterAll(async () => {
  await stub?.close();
  await ralph?.stop();
});

/** The LMS prepares a launch (cmi5 §10: LaunchData exists before the AU starts) and returns its URL. */
function prepare(registration: string, launchData: Record<string, unknown>, prefs?: Record<string, unknown>): string {
  stub.setState(ACTIVITY, ACTOR, registration, 'LMS.LaunchData', launchData);
  if (prefs) stub.setProfile(ACTOR, 'cmi5LearnerPreferences', prefs);
  return stub.launchUrl('/index.html?lesson=precipitation', { actor: ACTOR, registration, activityId: ACTIVITY });
}

const verbs = (list: Stmt[]) => list.map((s) => String(s.verb.id).split('/').pop());
/** the statement that must be there */
const must = (s: Stmt | undefined): Stmt => {
  if (!s) throw new Error('statement missing');
  return s;
};
const quick = { stripUrl: false, baseDelay_ms: 50, maxDelay_ms: 200 };

describe('cmi5 conformance against Ralph', () => {
  it('reads LaunchData before initialized, merges the contextTemplate, takes the masteryScore, moveOn, returnURL and the language', async () => {
    const registration = crypto.randomUUID();
    const sid = crypto.randomUUID();
    const url = prepare(
      registration,
      {
        contextTemplate: { contextActivities: { grouping: [{ id: GROUPING }] }, extensions: { [SESSION_EXT]: sid, 'https://school.example/ext/term': '2026-2' } },
        launchMode: 'Normal',
        moveOn: 'Passed',
        masteryScore: 0.9,
        returnURL: 'https://lms.school.example/course/chem-1',
      },
      { languagePreference: 'ja-JP,en-US', audioPreference: 'on' },
    );
    stub.log.requests.length = 0;
    const client = await Cmi5Client.launch(url, { ...quick, kv: new MemoryKV() });
    expect(client.language(['ja', 'en'])).toBe('ja');
    expect(client.masteryScore).toBe(0.9);
    expect(client.returnURL).toBe('https://lms.school.example/course/chem-1');
    expect(client.sessionId).toBe(sid);
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { seed: registration, passAt: client.masteryScore });
    await client.initialize();
    client.connect(player);
    player.observe(bothSteps);
    expect(client.satisfied).toBe(false);
    player.answer('agcl-colour', 'white');
    player.answer('pbi2-colour', 'white');
    player.finish(); // hands in with 3 of 4 = 0.75: the lesson's 0.6 would pass, the LMS's 0.9 does not
    expect(player.state.status).toBe('failed');
    expect(client.satisfied).toBe(false); // moveOn Passed
    await client.terminate();
    await client.outbox.drainAll(20_000);

    const reqs = stub.log.requests;
    expect(reqs.indexOf('GET activities/state LMS.LaunchData')).toBeGreaterThanOrEqual(0);
    expect(reqs.indexOf('GET activities/state LMS.LaunchData')).toBeLessThan(reqs.indexOf('POST statements'));
    expect(reqs).toContain('GET agents/profile cmi5LearnerPreferences');

    const got = await ralph.statements(registration);
    expect(verbs(got)).toEqual(['initialized', 'progressed', 'progressed', 'answered', 'answered', 'failed', 'terminated']);
    for (const s of got) {
      expect(s.context.contextActivities.grouping.map((g: { id: string }) => g.id)).toEqual([GROUPING]);
      expect(s.context.extensions[SESSION_EXT]).toBe(sid);
      expect(s.context.extensions['https://school.example/ext/term']).toBe('2026-2');
    }
    const failed = must(got.find((s) => s.verb.id.endsWith('failed')));
    expect(failed.context.extensions[MASTERY_EXT]).toBe(0.9);
    expect(failed.result.score.scaled).toBe(0.75);
    expect(failed.context.contextActivities.category.map((c: { id: string }) => c.id)).toEqual(['https://w3id.org/xapi/cmi5/context/categories/cmi5', 'https://w3id.org/xapi/cmi5/context/categories/moveon']);
    // full interactions: type, choices and the correct pattern
    const a = must(got.find((s) => s.verb.id.endsWith('answered') && s.object.id.endsWith('agcl-colour')));
    expect(a.object.definition.interactionType).toBe('choice');
    expect(a.object.definition.correctResponsesPattern).toEqual(['white']);
    expect(a.object.definition.choices.map((c: { id: string }) => c.id)).toContain('white');
    expect(a.object.definition.choices.find((c: { id: string }) => c.id === 'white').description['ja-JP']).toBeTruthy();
  }, 60_000);

  it('a numeric answer carries the learner’s own accepted range and unknown', async () => {
    const registration = crypto.randomUUID();
    const url = prepare(registration, { contextTemplate: {}, launchMode: 'Normal', moveOn: 'CompletedAndPassed' });
    const client = await Cmi5Client.launch(url, quick);
    const player = new LessonPlayer(loadLesson('02-titration.json'), { seed: `${registration}|x` });
    await client.initialize();
    client.connect(player);
    const c = player.unknowns.c_NaOH;
    player.answer('conc', c * 1.05);
    await client.terminate();
    await client.outbox.drainAll(20_000);
    const a = must((await ralph.statements(registration)).find((s) => s.verb.id.endsWith('answered')));
    expect(a.object.definition.interactionType).toBe('numeric');
    const [lo, hi] = a.object.definition.correctResponsesPattern[0].split('[:]').map(Number);
    expect(lo).toBeCloseTo(c * 0.9, 9);
    expect(hi).toBeCloseTo(c * 1.1, 9);
    expect(a.context.extensions['https://meniscus.app/xapi/extensions/unknowns']).toEqual({ c_NaOH: c });
    expect(a.result.success).toBe(true);
  }, 60_000);

  it('terminated is truly last: nothing is queued once terminate() is called', async () => {
    const registration = crypto.randomUUID();
    const url = prepare(registration, { contextTemplate: {}, launchMode: 'Normal', moveOn: 'CompletedAndPassed' });
    const client = await Cmi5Client.launch(url, quick);
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { seed: registration });
    await client.initialize();
    client.connect(player);
    const ending = client.terminate();
    player.observe(bothSteps); // events after terminate() began: not reported
    player.answer('agcl-colour', 'white');
    await ending;
    await client.outbox.drainAll(20_000);
    expect(verbs(await ralph.statements(registration))).toEqual(['initialized', 'terminated']);
  }, 60_000);

  it('Browse mode sends no completed, passed or failed', async () => {
    const registration = crypto.randomUUID();
    const url = prepare(registration, { contextTemplate: {}, launchMode: 'Browse', moveOn: 'CompletedAndPassed' });
    const client = await Cmi5Client.launch(url, quick);
    expect(client.recordsResults).toBe(false);
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { seed: registration });
    await client.initialize();
    client.connect(player);
    player.observe(bothSteps);
    player.answer('agcl-colour', 'white');
    player.answer('pbi2-colour', 'yellow');
    expect(player.state.status).toBe('passed');
    await client.terminate();
    await client.outbox.drainAll(20_000);
    expect(verbs(await ralph.statements(registration))).toEqual(['initialized', 'progressed', 'progressed', 'answered', 'answered', 'terminated']);
  }, 60_000);

  it('Review mode sends no results and leaves the AU state as it was', async () => {
    const registration = crypto.randomUUID();
    const url = prepare(registration, { contextTemplate: {}, launchMode: 'Review', moveOn: 'CompletedAndPassed' });
    const client = await Cmi5Client.launch(url, quick);
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { seed: registration });
    await client.initialize();
    client.connect(player);
    player.observe(bothSteps);
    player.answer('agcl-colour', 'white');
    player.answer('pbi2-colour', 'yellow');
    await client.terminate();
    await client.outbox.drainAll(20_000);
    expect(verbs(await ralph.statements(registration)).filter((v) => v === 'completed' || v === 'passed' || v === 'failed')).toEqual([]);
    expect(stub.getState(ACTIVITY, ACTOR, registration, AU_STATE_ID)).toBeUndefined();
  }, 60_000);

  it('a 403 in the middle is set aside and reported, a 503 is retried, and the rest arrive in order', async () => {
    const registration = crypto.randomUUID();
    const url = prepare(registration, { contextTemplate: {}, launchMode: 'Normal', moveOn: 'CompletedAndPassed' });
    let answered = 0;
    let progressed = 0;
    failPost = (s) => {
      const v = s.verb?.id?.split('/').pop();
      if (v === 'answered' && answered++ === 0) return 403;
      if (v === 'progressed' && progressed++ < 2) return 503;
      return undefined;
    };
    const reported: string[] = [];
    const client = await Cmi5Client.launch(url, { ...quick, onRejected: (_s, e) => reported.push(e) });
    const player = new LessonPlayer(loadLesson('04-precipitation.json'), { seed: registration });
    await client.initialize();
    client.connect(player);
    player.observe(bothSteps);
    player.answer('agcl-colour', 'yellow'); // refused by the LRS: 403
    player.answer('agcl-colour', 'white');
    player.answer('pbi2-colour', 'yellow');
    await client.terminate();
    await client.outbox.drainAll(20_000);
    failPost = () => undefined;
    expect(client.outbox.rejected.map((r) => r.error)).toEqual([expect.stringContaining('HTTP 403')]);
    expect(reported).toHaveLength(1);
    const got = await ralph.statements(registration);
    expect(verbs(got)).toEqual(['initialized', 'progressed', 'progressed', 'answered', 'answered', 'completed', 'passed', 'terminated']);
    expect(got.filter((s) => s.verb.id.endsWith('answered')).map((s) => s.result.response)).toEqual(['white', 'yellow']);
  }, 60_000);

  it('a relaunch resumes, never sends completed or passed twice, and does not revive the ended session', async () => {
    const registration = crypto.randomUUID();
    const store = new MemoryOutboxStore(); // this device's saved queue, across the two launches
    const kv = new MemoryKV();
    const sid1 = crypto.randomUUID();
    const url1 = prepare(registration, { contextTemplate: { extensions: { [SESSION_EXT]: sid1 } }, launchMode: 'Normal', moveOn: 'CompletedAndPassed' });
    const first = await Cmi5Client.launch(url1, { ...quick, store, kv });
    const lesson = loadLesson('04-precipitation.json');
    const player = new LessonPlayer(lesson, { seed: registration });
    await first.initialize();
    first.connect(player);
    player.observe(bothSteps);
    player.answer('agcl-colour', 'white');
    player.answer('pbi2-colour', 'yellow');
    await first.outbox.drainAll(20_000);
    // the page dies while `terminated` cannot be delivered: it stays in the saved queue
    failPost = (s) => (s.verb?.id?.endsWith('terminated') ? 503 : undefined);
    await first.terminate();
    first.outbox.close();
    failPost = () => undefined;
    expect(first.outbox.pending).toBe(1);
    expect(stub.getState(ACTIVITY, ACTOR, registration, AU_STATE_ID).sent).toEqual({ completed: true, passed: true, failed: false });

    // the LMS abandons session 1 and launches session 2 of the same registration
    const sid2 = crypto.randomUUID();
    const url2 = prepare(registration, { contextTemplate: { extensions: { [SESSION_EXT]: sid2 } }, launchMode: 'Normal', moveOn: 'CompletedAndPassed' });
    const second = await Cmi5Client.launch(url2, { ...quick, store, kv });
    const resumed = LessonPlayer.restore(lesson, second.saved?.snapshot);
    expect(resumed.state.status).toBe('passed');
    expect(Object.keys(resumed.state.answers).sort()).toEqual(['agcl-colour', 'pbi2-colour']);
    await second.initialize();
    expect(second.outbox.rejected.map((r) => r.error)).toEqual([expect.stringContaining('earlier session')]);
    second.connect(resumed);
    // the learner starts again and passes again
    resumed.reset();
    resumed.observe(bothSteps);
    resumed.answer('agcl-colour', 'white');
    resumed.answer('pbi2-colour', 'yellow');
    await second.terminate();
    await second.outbox.drainAll(20_000);

    const got = await ralph.statements(registration);
    const bySession = (sid: string) => verbs(got.filter((s) => s.context.extensions[SESSION_EXT] === sid));
    expect(bySession(sid1)).toEqual(['initialized', 'progressed', 'progressed', 'answered', 'answered', 'completed', 'passed']);
    expect(bySession(sid2)).toEqual(['initialized', 'progressed', 'progressed', 'answered', 'answered', 'terminated']);
    expect(verbs(got).filter((v) => v === 'passed' || v === 'completed')).toEqual(['completed', 'passed']);
  }, 90_000);
});
