// The learner without an LMS: each learner draws their own unknowns (a random id
// per browser kept in IndexedDB and shown in the notebook, or the teacher's ?seed=); the
// lesson's progress, answers, notebook and bench come back after a reload; "Start again" asks,
// then resets in the page, and the reset survives a reload. These pages run with the autosave
// on (no ?autosave=off), each under its own seed, so tests do not see each other's saves.
import { assert, report } from './harness.mjs';

async function open(context, url, query) {
  const page = await context.newPage();
  await page.setViewportSize({ width: 1024, height: 640 });
  await page.goto(url + query);
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  return page;
}

const lessonState = (page) => page.evaluate(() => window.meniscus.lesson());

async function until(page, fn, pred, ms) {
  const t0 = Date.now();
  let v = await fn(page);
  while (!pred(v) && Date.now() - t0 < ms) {
    await page.waitForTimeout(250);
    v = await fn(page);
  }
  return v;
}

export async function eachLearnerDrawsTheirOwnUnknowns({ context, url }) {
  const pHOf = async (query) => {
    const page = await open(context, url, query);
    const r = await report(page);
    const shown = await page.locator('.notebook-learner').textContent();
    await page.close();
    return { pH: r.containers.flask.pH, shown };
  };
  const a = await pHOf('?lesson=acid-base-titration&lang=en&seed=learner-a');
  const b = await pHOf('?lesson=acid-base-titration&lang=en&seed=learner-b');
  const a2 = await pHOf('?lesson=acid-base-titration&lang=en&seed=learner-a');
  console.log(`     flask pH: learner-a ${a.pH.toFixed(3)}, learner-b ${b.pH.toFixed(3)}, learner-a again ${a2.pH.toFixed(3)}`);
  assert(Math.abs(a.pH - b.pH) > 1e-3, 'two seeds give two unknown NaOH concentrations (the flask pH differs)');
  assert(a.pH === a2.pH, 'the same seed gives the same unknown');
  assert(a.shown.includes('learner-a'), `the notebook shows the teacher's seed (${a.shown})`);
  // no ?seed=: this browser's own id, the same on every visit
  const p1 = await pHOf('?lesson=acid-base-titration&lang=en');
  const p2 = await pHOf('?lesson=acid-base-titration&lang=en');
  const id = p1.shown.match(/[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}/)?.[0];
  console.log(`     this browser's learner id: ${id}`);
  assert(id && p2.shown.includes(id), `the per-browser id is shown and kept (${p1.shown} / ${p2.shown})`);
  assert(p1.pH === p2.pH, 'the per-browser id draws the same unknown on every visit');
}

export async function lessonResumesAfterReloadAndStartsAgainInThePage({ context, url }) {
  const seed = `resume-${Date.now()}`;
  const q = `?lesson=colour-mixing&lang=en&seed=${seed}`;
  const page = await open(context, url, `${q}&replay=8`);
  const done = await until(page, lessonState, (s) => s.steps.every((x) => x.done), 120_000);
  assert(done.steps.every((x) => x.done), 'the script did every step');
  const box = page.locator('.lesson-question[data-question="colour"]');
  await box.locator('input[type=radio][value="green"]').check();
  await box.locator('.lesson-answer').click();
  const answered = await until(page, lessonState, (s) => s.answers.colour?.correct, 5_000);
  assert(answered.answers.colour?.correct, 'the first question is answered');
  const savesThen = await page.evaluate(() => window.meniscusAutosave.status().saves);
  await until(page, (p) => p.evaluate(() => window.meniscusAutosave.status().saves), (n) => n > savesThen, 8_000);
  await page.waitForTimeout(700); // the notebook's debounced save
  const before = await report(page);
  const nbBefore = await page.evaluate(() => window.meniscus.notebook());

  // a reload without the script: everything is back
  await page.goto(url + q);
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  const back = await lessonState(page);
  const after = await report(page);
  const nbAfter = await page.evaluate(() => window.meniscus.notebook());
  console.log(`     after reload: ${back.steps.filter((x) => x.done).length} steps done, answers ${Object.keys(back.answers)}, ${nbAfter.length}/${nbBefore.length} notebook entries, blue ${after.containers.blue.volume_mL.toFixed(1)} mL (was ${before.containers.blue.volume_mL.toFixed(1)})`);
  assert(back.steps.every((x) => x.done), 'the steps done came back');
  assert(back.answers.colour?.value === 'green' && back.answers.colour.correct, 'the answer came back');
  assert(nbAfter.length >= nbBefore.length && nbAfter.some((e) => e.kind === 'answer'), 'the notebook came back');
  assert(Math.abs(after.containers.blue.volume_mL - before.containers.blue.volume_mL) < 1, 'the bench came back (what the blue beaker holds)');
  assert(after.containers.blue.volume_mL > 130, 'the poured yellow water is still in the blue beaker');
  assert((await page.locator('.notice').allTextContents()).some((t) => t.includes('progress was restored')), 'the learner is told the progress was restored');

  // Start again asks first: cancel keeps everything
  await page.locator('.lesson-reset').click();
  await page.locator('#confirm-cancel').click();
  assert((await lessonState(page)).steps.every((x) => x.done), 'cancel keeps the progress');
  await page.locator('.lesson-reset').click();
  assert((await page.locator('#confirm-text').textContent()).length > 10, 'the question is asked in the page');
  await page.locator('#confirm-ok').click();
  const fresh = await lessonState(page);
  const bench = await report(page);
  const nb = await page.evaluate(() => window.meniscus.notebook());
  assert(page.url().includes(seed), 'no reload: the same page');
  assert(fresh.steps.every((x) => !x.done) && Object.keys(fresh.answers).length === 0 && fresh.status === 'in-progress', `the lesson starts again (${JSON.stringify(fresh.steps)})`);
  assert(Math.abs(bench.containers.blue.volume_mL - 100) < 0.5 && Math.abs(bench.containers.yellow.volume_mL - 60) < 0.5, 'the bench is back as built');
  assert(!nb.some((e) => e.kind === 'step' || e.kind === 'answer' || e.kind === 'drop'), 'the notebook starts again');
  assert((await page.locator('.lesson-step-number').textContent()).includes('1'), 'the panel shows step 1 again');
  await page.waitForTimeout(800);

  // and the fresh start is what a reload brings back
  await page.reload();
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  const again = await lessonState(page);
  const bench2 = await report(page);
  assert(again.steps.every((x) => !x.done) && Object.keys(again.answers).length === 0, 'after a reload the lesson is still fresh');
  assert(Math.abs(bench2.containers.blue.volume_mL - 100) < 0.5, 'after a reload the bench is still as built');
  await page.close();
}
