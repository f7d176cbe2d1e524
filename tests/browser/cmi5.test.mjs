// The app launched by a cmi5 LMS: the built app, a real Ralph LRS, and the LMS's
// part (fetch URL, LaunchData, learner preferences, State documents) from tests/lms/lms-stub.mjs,
// all on one origin under the production CSP. A learner plays a lesson to passed; the page
// speaks the learner's language, strips the launch parameters, reports to Ralph with the LMS's
// context template and mastery score, and goes to the returnURL after `terminated`. A relaunch
// resumes from the State API, sends no second result, and `terminated` leaves with keepalive
// when the page goes away.
import { cpSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { distDir, glArgs, launch as launchBrowser } from '../../scripts/browser-env.mjs';
import { freePort, RalphLrs, startLmsStub } from '../lms/lms-stub.mjs';
import { assert } from './harness.mjs';

/** A copy of the built app, so a rebuild of dist/ during the test cannot pull files from under it. */
function privateBuild() {
  const dir = mkdtempSync(join(tmpdir(), 'meniscus-dist-'));
  cpSync(distDir, dir, { recursive: true });
  return dir;
}
const SESSION_EXT = 'https://w3id.org/xapi/cmi5/context/extensions/sessionid';
const MASTERY_EXT = 'https://w3id.org/xapi/cmi5/context/extensions/masteryscore';
const ACTOR = { objectType: 'Agent', name: 'Taro', account: { homePage: 'https://lms.school.example', name: 'taro-3' } };
const ACTIVITY = 'https://school.example/au/colour-mixing';

const lessonState = (page) => page.evaluate(() => window.meniscus.lesson());
const verbs = (list) => list.map((s) => s.verb.id.split('/').pop());

async function until(fn, pred, ms) {
  const t0 = Date.now();
  let v = await fn();
  while (!pred(v) && Date.now() - t0 < ms) {
    await new Promise((r) => setTimeout(r, 300));
    v = await fn();
  }
  return v;
}

async function launch(context, href) {
  const page = await context.newPage();
  await page.setViewportSize({ width: 1024, height: 640 });
  await page.goto(href);
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  return page;
}

export async function cmi5LaunchReportsResumesAndReturns({ context }) {
  const ralph = new RalphLrs(await freePort());
  await ralph.start();
  let refuse = () => undefined;
  const stub = await startLmsStub({ dir: privateBuild(), ralph, failPost: (st) => refuse(st), extraFiles: { '/returned.html': ['text/html; charset=utf-8', '<!doctype html><link rel="icon" href="./favicon.svg"><title>Course</title><p>Back in the course</p>'] } });
  try {
    const registration = crypto.randomUUID();
    const sid1 = crypto.randomUUID();
    const launchData = (sid) => ({
      contextTemplate: { contextActivities: { grouping: [{ id: 'https://school.example/course/chem-1' }] }, extensions: { [SESSION_EXT]: sid } },
      launchMode: 'Normal',
      moveOn: 'CompletedAndPassed',
      masteryScore: 0.5,
      returnURL: `${stub.origin}/returned.html`,
    });
    stub.setState(ACTIVITY, ACTOR, registration, 'LMS.LaunchData', launchData(sid1));
    stub.setProfile(ACTOR, 'cmi5LearnerPreferences', { languagePreference: 'ja-JP,en-US' });
    const href = (q) => stub.launchUrl(`/index.html?${q}`, { actor: ACTOR, registration, activityId: ACTIVITY });

    const page = await launch(context, href('lesson=colour-mixing&replay=8'));
    assert((await page.evaluate(() => window.meniscus.language())) === 'ja', 'the page speaks the language of the learner’s cmi5 preferences');
    assert(!/fetch=|registration=|actor=/.test(page.url()), `the launch parameters are gone from the address bar (${page.url()})`);
    const done = await until(() => lessonState(page), (s) => s.steps.every((x) => x.done), 120_000);
    assert(done.steps.every((x) => x.done), 'the script did every step');
    for (const [q, v] of [['colour', 'green'], ['faster', 'faster']]) {
      const box = page.locator(`.lesson-question[data-question="${q}"]`);
      await box.locator(`input[type=radio][value="${v}"]`).check();
      await box.locator('.lesson-answer').click();
    }
    const passed = await until(() => lessonState(page), (s) => s.status === 'passed', 5_000);
    assert(passed.status === 'passed', 'the lesson is passed in the page');
    const told = await until(() => page.locator('.notice').allTextContents(), (t) => t.some((x) => x.includes('条件を満たしました')), 3_000);
    assert(told.some((x) => x.includes('条件を満たしました')), `the learner is told the LMS's moveOn is met (${told.join(' / ')})`);
    await page.locator('#exit').click();
    await page.waitForURL(/returned\.html$/, { timeout: 15_000 });
    await page.close();

    const got = await until(() => ralph.statements(registration), (l) => l.some((s) => s.verb.id.endsWith('terminated')), 10_000);
    console.log(`     session 1 in Ralph: ${verbs(got).join(', ')}`);
    assert(JSON.stringify(verbs(got)) === JSON.stringify(['initialized', 'progressed', 'progressed', 'progressed', 'answered', 'answered', 'completed', 'passed', 'terminated']), 'Ralph has the lesson in order, terminated last');
    assert(got.every((s) => s.context.extensions[SESSION_EXT] === sid1 && s.context.contextActivities.grouping?.[0]?.id === 'https://school.example/course/chem-1'), 'every statement carries the LMS’s context template');
    const p = got.find((s) => s.verb.id.endsWith('passed'));
    assert(p.context.extensions[MASTERY_EXT] === 0.5 && p.result.score.scaled === 1, 'passed carries the score and the LMS’s masteryScore');
    assert(got.every((s) => s.actor.account.name === 'taro-3'), 'the learner is the LMS’s actor');
    assert(stub.log.tokens === 1, 'the fetch URL was used once');

    // the LMS launches the same registration again (a new session); the page goes away without Exit
    const sid2 = crypto.randomUUID();
    stub.setState(ACTIVITY, ACTOR, registration, 'LMS.LaunchData', launchData(sid2));
    const again = await launch(context, href('lesson=colour-mixing'));
    const resumed = await lessonState(again);
    assert(resumed.status === 'passed' && resumed.answers.colour?.value === 'green', `the relaunch resumes the learner’s progress (${resumed.status})`);
    // the learner works a while (the session's initialized has landed), then closes the page
    await until(() => ralph.statements(registration), (l) => l.some((x) => x.context.extensions[SESSION_EXT] === sid2), 10_000);
    const batches = stub.log.keepaliveBatches;
    await again.goto(`${stub.origin}/returned.html`); // pagehide (a navigation within the site: the page's process lives on to send)
    const all = await until(() => ralph.statements(registration), (l) => l.filter((s) => s.verb.id.endsWith('terminated')).length >= 2, 10_000);
    const second = verbs(all.filter((s) => s.context.extensions[SESSION_EXT] === sid2));
    console.log(`     session 2 in Ralph: ${second.join(', ')}`);
    assert(JSON.stringify(second) === JSON.stringify(['initialized', 'terminated']), `the relaunch sends no second completed or passed; terminated arrives after pagehide (keepalive batches ${stub.log.keepaliveBatches - batches}, last posts ${stub.log.statementPosts.slice(-3)}, last requests ${stub.log.requests.slice(-4)})`);
    assert(stub.log.keepaliveBatches > batches, 'terminated left in one keepalive request');
    assert(!stub.log.authHeaders.some((h) => h && !h.startsWith('Basic ')), 'only the fetched credential was used');
    await again.close();

    // Browse mode (another registration), and the LRS refuses the first answer with a 403. In a
    // browser of its own: Chromium logs the refused request as a console error, which the shared
    // run would count; here every console line is checked instead.
    const own = await launchBrowser(glArgs());
    const lines = [];
    own.context.on('console', (m) => lines.push(`${m.type()}: ${m.text()}`));
    own.context.on('weberror', (e) => lines.push(`pageerror: ${e.error().message}`));
    const reg3 = crypto.randomUUID();
    stub.setState(ACTIVITY, ACTOR, reg3, 'LMS.LaunchData', { ...launchData(crypto.randomUUID()), launchMode: 'Browse' });
    let refused = 0;
    refuse = (st) => (st.verb?.id?.endsWith('answered') && refused++ === 0 ? 403 : undefined);
    const browse = await launch(own.context, stub.launchUrl('/index.html?lesson=colour-mixing&replay=8&lang=en', { actor: ACTOR, registration: reg3, activityId: ACTIVITY }));
    assert((await browse.locator('.notice').allTextContents()).some((x) => x.includes('Review mode')), 'the learner is told nothing here changes their results');
    await until(() => lessonState(browse), (st) => st.steps.every((x) => x.done), 120_000);
    for (const [q, v] of [['colour', 'green'], ['faster', 'faster']]) {
      const box = browse.locator(`.lesson-question[data-question="${q}"]`);
      await box.locator(`input[type=radio][value="${v}"]`).check();
      await box.locator('.lesson-answer').click();
    }
    const shown = await until(() => browse.locator('.notice').allTextContents(), (t) => t.some((x) => x.includes('set aside')), 10_000);
    assert(shown.some((x) => x.includes('1 result statement(s) were refused')), `a refused statement is reported in the page (${shown.join(' / ')})`);
    await browse.locator('#exit').click();
    const third = await until(() => ralph.statements(reg3), (l) => l.some((x) => x.verb.id.endsWith('terminated')), 10_000);
    console.log(`     browse session in Ralph: ${verbs(third).join(', ')}`);
    assert(JSON.stringify(verbs(third)) === JSON.stringify(['initialized', 'progressed', 'progressed', 'progressed', 'answered', 'terminated']), 'Browse: no completed or passed; the refused answer set aside, the rest delivered');
    // no page.close() first: Chromium 156 now and then never answers it (seen here in a fresh-clone
    // run, the test pending for minutes after its last check); own.close() closes the browser, and
    // kills it after 15 s if it hangs (scripts/browser-env.mjs)
    await own.close();
    const unexpected = lines.filter((l) => !/^error: Failed to load resource: the server responded with a status of 403|^warning: lms: a statement was set aside: HTTP 403/.test(l));
    assert(unexpected.length === 0, `the only console lines are the refused request and its warning: ${unexpected.join(' / ')}`);
  } finally {
    await stub.close();
    await ralph.stop();
  }
}
