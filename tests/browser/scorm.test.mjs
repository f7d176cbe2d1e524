// The SCORM 1.2 package in an LMS: the built per-lesson package is unzipped beside a
// host page whose window.API is scorm-again's Scorm12API (as Moodle provides one), and the SCO
// opens in an iframe at the manifest's href plus the item's parameters. A learner plays the
// lesson to passed; the LMS sees the status, the score, the interactions, and on leaving
// exit=suspend with suspend_data; reopened with what the LMS kept, the progress is back.
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { unzipSync } from 'fflate';
import { startLmsStub } from '../lms/lms-stub.mjs';
import { assert } from './harness.mjs';
import { distDir } from '../../scripts/browser-env.mjs';

const repo = new URL('../../', import.meta.url).pathname;

const HOST_HTML = `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="../favicon.svg"><title>LMS</title>
<script src="scorm12.js"></script><script src="host.js"></script></head><body><div id="player"></div></body></html>`;
// the LMS page: an API over the data it kept, a log of every call, the SCO in an iframe
const HOST_JS = `window.calls = [];
window.startSco = function (cmi, src) {
  var api = new window.Scorm12API({ autocommit: true, lmsCommitUrl: false, logLevel: 5 });
  api.loadFromJSON(cmi);
  ['LMSInitialize', 'LMSFinish', 'LMSCommit'].forEach(function (m) { api.on(m, function () { window.calls.push(m); }); });
  api.on('LMSSetValue.cmi.*', function (k, v) { window.calls.push('set ' + k + '=' + v); });
  window.API = api;
  var f = document.createElement('iframe');
  f.width = '1000'; f.height = '620'; f.src = src;
  document.getElementById('player').replaceChildren(f);
};
window.closeSco = function () { document.getElementById('player').replaceChildren(); };`;

function unpack() {
  const dir = mkdtempSync(join(tmpdir(), 'meniscus-scorm-lms-'));
  const out = join(dir, 'course.zip');
  execFileSync(process.execPath, [join(repo, 'scripts', 'package-scorm.mjs'), '--out', out, '--dist', distDir], { cwd: repo, stdio: 'pipe' });
  const files = unzipSync(new Uint8Array(readFileSync(join(dir, 'scorm12', 'meniscus-colour-mixing.zip'))));
  const root = join(dir, 'pkg');
  for (const [name, bytes] of Object.entries(files)) {
    mkdirSync(dirname(join(root, name)), { recursive: true });
    writeFileSync(join(root, name), bytes);
  }
  const xml = new TextDecoder().decode(files['imsmanifest.xml']);
  const href = xml.match(/adlcp:scormtype="sco" href="([^"]+)"/)[1];
  const params = xml.match(/parameters="([^"]+)"/)[1].replace(/&amp;/g, '&');
  return { root, launch: `${href}${params}` };
}

const inFrame = (page) => page.frames().find((f) => f.url().includes('lms=scorm12'));

async function openSco(page, cmi, src) {
  await page.evaluate(([c, s]) => window.startSco(c, s), [cmi, src]);
  let frame = null;
  for (let i = 0; i < 100 && !frame; i++) {
    await page.waitForTimeout(100);
    frame = inFrame(page);
  }
  assert(frame, 'the SCO opened in the iframe');
  await frame.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await frame.evaluate(() => window.meniscus.ready);
  // inside the LMS's iframe, from the package's files, the model still runs on its worker
  const thread = await frame.evaluate(() => window.meniscus.modelThread());
  assert(thread === 'worker', `the model runs on its worker inside the LMS's iframe (${thread})`);
  return frame;
}

async function until(fn, pred, ms) {
  const t0 = Date.now();
  let v = await fn();
  while (!pred(v) && Date.now() - t0 < ms) {
    await new Promise((r) => setTimeout(r, 300));
    v = await fn();
  }
  return v;
}

export async function scormPackageInAnLmsPlaysToPassedAndResumes({ context }) {
  const { root, launch } = unpack();
  const stub = await startLmsStub({ dir: root, ralph: null, extraFiles: { '/lms/host.html': ['text/html; charset=utf-8', HOST_HTML], '/lms/host.js': ['text/javascript; charset=utf-8', HOST_JS], '/lms/scorm12.js': ['text/javascript; charset=utf-8', readFileSync(join(repo, 'node_modules', 'scorm-again', 'dist', 'scorm12.js'))] } });
  const page = await context.newPage();
  try {
    await page.setViewportSize({ width: 1100, height: 700 });
    await page.goto(`${stub.origin}/lms/host.html`);
    const learner = { core: { student_id: 'stu-1701', student_name: 'Suzuki, Hanako', lesson_mode: 'normal', lesson_status: 'not attempted' }, student_preference: { language: 'ja' } };
    // the SCO at the manifest's launch (href + the item's parameters); the test drives it with the lesson's script
    const sco = await openSco(page, learner, `../${launch}&replay=8`);
    assert((await sco.evaluate(() => window.meniscus.language())) === 'ja', 'the SCO speaks cmi.student_preference.language');
    assert((await page.evaluate(() => window.API.cmi.core.lesson_status)) === 'incomplete', 'LMSInitialize: the attempt is incomplete');
    const done = await until(() => sco.evaluate(() => window.meniscus.lesson()), (s) => s.steps.every((x) => x.done), 120_000);
    assert(done.steps.every((x) => x.done), 'the script did every step');
    assert((await page.evaluate(() => window.API.cmi.core.lesson_location)) === 'questions', 'lesson_location follows the learner');
    for (const [q, v] of [['colour', 'purple'], ['colour', 'green'], ['faster', 'faster']]) {
      const box = sco.locator(`.lesson-question[data-question="${q}"]`);
      await box.locator(`input[type=radio][value="${v}"]`).check();
      await box.locator('.lesson-answer').click();
      await page.waitForTimeout(100);
    }
    const s = await until(() => sco.evaluate(() => window.meniscus.lesson()), (x) => x.finished, 5_000);
    const core = await page.evaluate(() => ({ status: window.API.cmi.core.lesson_status, raw: window.API.cmi.core.score.raw, min: window.API.cmi.core.score.min, max: window.API.cmi.core.score.max, n: window.API.cmi.interactions._count }));
    const calls = await page.evaluate(() => window.calls);
    const wrote = (k) => calls.filter((c) => c.startsWith(`set ${k}=`)).map((c) => c.slice(c.indexOf('=') + 1));
    console.log(`     LMS: ${core.status}, score ${core.raw} (${core.min}–${core.max}), ${core.n} interactions; player ${s.status} ${s.score.raw}/${s.score.max}`);
    assert(s.status === 'passed' && core.status === 'passed', 'lesson_status moves from incomplete to passed');
    assert(core.raw === String(Math.round(s.score.scaled * 100)) && core.min === '0' && core.max === '100', 'score raw, min and max are set');
    assert(core.n === 3, 'one interaction per answer');
    assert(JSON.stringify([0, 1, 2].map((n) => [wrote(`cmi.interactions.${n}.id`)[0], wrote(`cmi.interactions.${n}.result`)[0]])) === JSON.stringify([['colour', 'wrong'], ['colour', 'correct'], ['faster', 'correct']]), 'the interactions say which answer was right');
    assert(wrote('cmi.interactions.0.type')[0] === 'choice' && wrote('cmi.interactions.0.student_response')[0] === 'purple' && wrote('cmi.interactions.0.correct_responses.0.pattern')[0] === 'green', 'each interaction has its type, response and correct pattern');

    // the learner closes the activity: exit = suspend with suspend_data, LMSFinish
    await page.evaluate(() => window.closeSco());
    const finished = await until(() => page.evaluate(() => window.calls), (c) => c.includes('LMSFinish'), 5_000);
    assert(finished.includes('LMSFinish'), 'LMSFinish on pagehide');
    assert(finished.includes('set cmi.core.exit=suspend'), 'cmi.core.exit = suspend on leaving');
    const kept = await page.evaluate(() => ({ suspend_data: window.API.cmi.suspend_data, lesson_status: window.API.cmi.core.lesson_status, lesson_location: window.API.cmi.core.lesson_location, score: window.API.cmi.core.score.raw }));
    assert(kept.suspend_data.length > 20 && kept.suspend_data.length <= 4096, `suspend_data is kept within SCORM 1.2's 4096 characters (${kept.suspend_data.length})`);

    // reopened later (a new attempt window, no script): the LMS hands back what it kept
    const sco2 = await openSco(page, { core: { ...learner.core, lesson_status: kept.lesson_status, lesson_location: kept.lesson_location, entry: 'resume', score: { raw: kept.score } }, suspend_data: kept.suspend_data, student_preference: { language: 'ja' } }, `../${launch}`);
    const back = await sco2.evaluate(() => window.meniscus.lesson());
    console.log(`     reopened: ${back.status}, ${back.steps.filter((x) => x.done).length}/${back.steps.length} steps, answers ${Object.keys(back.answers)}`);
    assert(back.status === 'passed' && back.steps.every((x) => x.done) && back.answers.colour?.value === 'green' && back.answers.faster?.correct, 'the progress and answers are back');
    assert((await page.evaluate(() => window.API.cmi.core.lesson_status)) === 'passed', 'the status stays passed');
  } finally {
    await page.close();
    await stub.close();
  }
}
