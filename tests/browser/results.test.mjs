// The teacher's results page against a real Ralph LRS: two learners first complete
// a lesson in the app, launched by cmi5 (tests/lms/lms-stub.mjs); then results.html, with the
// endpoint and credentials typed in, shows one row per learner (status, score, answers, time),
// exports a CSV with a UTF-8 BOM, and explains an unreachable LRS, refused credentials and
// malformed statements in the page. The credentials never reach the URL, storage or the console.
// The results page runs in a browser of its own: the failures it is shown are logged by
// Chromium as failed loads, which the shared run's zero-console-errors check would count; here
// every console line is checked instead.
import { cpSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { distDir, glArgs, launch } from '../../scripts/browser-env.mjs';
import { freePort, RALPH_PASS, RALPH_USER, RalphLrs, startLmsStub } from '../lms/lms-stub.mjs';
import { assert } from './harness.mjs';

/** A copy of the built app, so a rebuild of dist/ during the test cannot pull files from under it. */
function privateBuild() {
  const dir = mkdtempSync(join(tmpdir(), 'meniscus-dist-'));
  cpSync(distDir, dir, { recursive: true });
  return dir;
}
const ACTIVITY = 'https://school.example/au/colour-mixing';

async function until(fn, pred, ms) {
  const t0 = Date.now();
  let v = await fn();
  while (!pred(v) && Date.now() - t0 < ms) {
    await new Promise((r) => setTimeout(r, 300));
    v = await fn();
  }
  return v;
}

/** One learner launched by the LMS plays colour-mixing to passed and exits. */
async function learnerCompletes(context, stub, actor) {
  const registration = crypto.randomUUID();
  stub.setState(ACTIVITY, actor, registration, 'LMS.LaunchData', { contextTemplate: {}, launchMode: 'Normal', moveOn: 'CompletedAndPassed' });
  const page = await context.newPage();
  await page.goto(stub.launchUrl('/index.html?lesson=colour-mixing&replay=8&lang=en', { actor, registration, activityId: ACTIVITY }));
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  const lesson = () => page.evaluate(() => window.meniscus.lesson());
  const s = await until(lesson, (x) => x.steps.every((st) => st.done), 120_000);
  assert(s.steps.every((st) => st.done), `${actor.name}: every step done`);
  for (const [q, v] of [['colour', 'green'], ['faster', 'faster']]) {
    const box = page.locator(`.lesson-question[data-question="${q}"]`);
    await box.locator(`input[type=radio][value="${v}"]`).check();
    await box.locator('.lesson-answer').click();
  }
  assert((await until(lesson, (x) => x.status === 'passed', 5_000)).status === 'passed', `${actor.name}: passed`);
  await page.locator('#exit').click();
  await until(() => page.locator('.notice').allTextContents(), (t) => t.some((x) => x.includes('saved')), 10_000);
  await page.close();
  return registration;
}

export async function resultsPageReadsTwoLearnersFromRalph({ context }) {
  const ralph = new RalphLrs(await freePort());
  await ralph.start();
  const closed = await freePort(); // nothing listens here: an unreachable LRS
  const stub = await startLmsStub({ dir: privateBuild(), ralph, connectSrc: `http://127.0.0.1:${closed}` });
  const own = await launch(glArgs());
  const lines = [];
  own.context.on('console', (m) => lines.push(`${m.type()}: ${m.text()}`));
  own.context.on('weberror', (e) => lines.push(`pageerror: ${e.error().message}`));
  try {
    const regs = [];
    for (const actor of [
      { name: 'Hanako', account: { homePage: 'https://lms.school.example', name: 'hanako-7' } },
      { name: 'Taro', account: { homePage: 'https://lms.school.example', name: 'taro-3' } },
    ])
      regs.push(await learnerCompletes(context, stub, actor));
    for (const r of regs) await until(() => ralph.statements(r), (l) => l.some((s) => s.verb.id.endsWith('terminated')), 10_000);

    const page = await own.context.newPage();
    await page.goto(`${stub.origin}/results.html?lang=ja`);
    await page.waitForSelector('.results-load');
    const load = async (endpoint, user, pass) => {
      await page.fill('.results-endpoint-input', endpoint);
      await page.fill('.results-user-input', user);
      await page.fill('.results-password-input', pass);
      await page.click('.results-load');
      await page.waitForFunction(() => !document.querySelector('.results-load').disabled && !/読み込んでいます/.test(document.querySelector('.results-message').textContent));
      return page.textContent('.results-message');
    };

    const msg = await load(`${stub.origin}/xAPI/`, RALPH_USER, RALPH_PASS);
    const rows = await page.$$eval('tr.results-row', (trs) => trs.map((tr) => [...tr.querySelectorAll('td')].map((td) => td.textContent)));
    console.log(`     results: "${msg}"; ${rows.map((r) => `${r[1]} ${r[2]} ${r[3]} [${r[4]}] ${r[6]}`).join(' | ')}`);
    assert(rows.length === 2, `one row per learner (${rows.length})`);
    assert(rows.map((r) => r[1]).join() === 'Hanako,Taro', 'both learners are listed');
    for (const r of rows) {
      assert(r[0] === '色の混合と拡散', `the lesson by its Japanese title (${r[0]})`);
      assert(r[2] === '合格' && r[3] === '100 %', `status and score (${r[2]} ${r[3]})`);
      assert(r[4].includes('colour = green (✓)') && r[4].includes('faster = faster (✓)'), `the answers (${r[4]})`);
      assert(/^\d+(\.\d)? 秒$/.test(r[6]) && Number.parseFloat(r[6]) > 0, `the time spent (${r[6]})`);
    }
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('.results-csv')]);
    const csv = readFileSync(await download.path(), 'utf8');
    assert(csv.charCodeAt(0) === 0xfeff, 'the CSV starts with a UTF-8 BOM');
    assert(csv.slice(1).startsWith('レッスン,学習者,学習者 ID,状態,得点'), `the CSV's header is in the page's language (${csv.slice(1, 40)})`);
    assert(csv.split('\r\n').filter((l) => l.includes('色の混合と拡散')).length === 2, 'one CSV line per learner, Japanese intact');

    const wrong = await load(`${stub.origin}/xAPI/`, RALPH_USER, 'not-the-password');
    assert(wrong.includes('拒否') && wrong.includes('401'), `wrong credentials are explained (${wrong})`);
    assert((await page.$$('tr.results-row')).length === 0, 'no stale rows after a failure');
    const away = await load(`http://127.0.0.1:${closed}/xAPI/`, RALPH_USER, RALPH_PASS);
    assert(away.includes('接続できません'), `an unreachable LRS is explained (${away})`);
    const junk = await load(`${stub.origin}/malformed/xAPI/`, RALPH_USER, RALPH_PASS);
    assert(junk.includes('3 件') && junk.includes('読めなかった'), `malformed statements are counted and skipped (${junk})`);
    const html = await load(`${stub.origin}/notxapi/xAPI/`, RALPH_USER, RALPH_PASS);
    assert(html.includes('xAPI の記録の一覧ではありません'), `a non-xAPI answer is explained (${html})`);
    const bad = await load('ftp://lrs.example/', RALPH_USER, RALPH_PASS);
    assert(bad.includes('http(s)'), `a bad endpoint is explained (${bad})`);

    // the credentials stay in the page's memory: not in the URL, storage or any console line
    const stored = await page.evaluate(() => JSON.stringify({ l: { ...localStorage }, s: { ...sessionStorage }, url: location.href, title: document.title }));
    assert(!stored.includes(RALPH_PASS) && !page.url().includes(RALPH_PASS), 'the password is in no URL or storage');
    assert(!lines.some((l) => l.includes(RALPH_PASS) || l.includes('not-the-password')), 'the password is in no console line');
    const unexpected = lines.filter((l) => !/^error: Failed to load resource: (the server responded with a status of 401|net::ERR_CONNECTION_REFUSED)/.test(l));
    assert(unexpected.length === 0, `the only console lines are the failed loads the page was shown: ${unexpected.join(' / ')}`);
    // no page.close(): own.close() closes its browser, and kills it if Chromium hangs (browser-env.mjs)
  } finally {
    await own.close();
    await stub.close();
    await ralph.stop();
  }
}
