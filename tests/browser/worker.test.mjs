// The model on its own thread, in the running app. By default the lab model runs in a module
// worker and the page draws a replica of it; a worker that stops (as a browser ends one under
// memory pressure) is noticed, the learner is told, and the worker starts again from its last
// snapshot with every input since, so the drops a learner made before and after are all in the
// glass. ?worker=off keeps the model in the page, and the lab works the same.
import { assert, conserved, openLab, report, waitReport } from './harness.mjs';

/** Hangs the NaOH dropper over the 100 mL beaker; returns where to click it. */
async function hangDropper(page) {
  const d = await page.evaluate(() => window.meniscus.clientPoint('dropper-naoh', 0.03));
  const b = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  const over = await page.evaluate(([x, z]) => window.meniscus.clientOf(x, 0.18, z), [b.x, b.z + 0.5]);
  await page.mouse.move(d.x, d.y);
  await page.mouse.down();
  await page.mouse.move(over.x, over.y, { steps: 8 });
  await page.waitForTimeout(300);
  await page.mouse.up();
  return page.evaluate(() => window.meniscus.clientPoint('dropper-naoh', 0.03));
}

async function drops(page, at, n) {
  for (let i = 0; i < n; i++) {
    await page.mouse.click(at.x, at.y);
    await page.waitForTimeout(150);
  }
}

export async function aStoppedWorkerIsRestartedWithNothingLost({ context, url }) {
  const { page } = await openLab(context, url);
  assert((await page.evaluate(() => window.meniscus.modelThread())) === 'worker', 'the model runs on its worker');
  const before = await report(page);
  const at = await hangDropper(page);
  await drops(page, at, 3);
  const three = await waitReport(page, (r) => r.totals.in_flight_mL < 1e-6 && r.totals.sourced_mL > 0.1, 8000);
  const drop_mL = three.totals.sourced_mL / 3;
  // the worker stops; the inputs of the next seconds go on being made
  await page.evaluate(() => window.meniscus.crashModel());
  await drops(page, at, 3);
  await page.waitForFunction(() => window.meniscus.modelRestarts() === 1, null, { timeout: 30_000 });
  // once the new worker is up, the learner is told
  await page.waitForFunction(() => /restart/i.test(document.body.textContent), null, { timeout: 15_000 });
  await drops(page, at, 2);
  const after = await waitReport(page, (r) => r.totals.in_flight_mL < 1e-6 && r.totals.sourced_mL > 7.5 * drop_mL, 15000);
  console.log(`     restarted worker: ${(after.totals.sourced_mL / drop_mL).toFixed(2)} drops of ${drop_mL.toFixed(3)} mL; beaker ${before.containers['beaker-100'].volume_mL.toFixed(2)} → ${after.containers['beaker-100'].volume_mL.toFixed(2)} mL`);
  assert(Math.abs(after.totals.sourced_mL - 8 * drop_mL) < 0.5 * drop_mL, `all eight drops, before, during and after the stop, were made (${(after.totals.sourced_mL / drop_mL).toFixed(2)})`);
  assert(after.containers['beaker-100'].volume_mL > before.containers['beaker-100'].volume_mL + 7.5 * drop_mL, 'and landed in the beaker');
  assert(conserved(after), `totals conserved (drift ${after.totals.drift_mL} mL)`);
  assert((await page.evaluate(() => window.meniscus.modelThread())) === 'worker', 'the model is back on a worker');
}

export async function workerOffKeepsTheModelInThePage({ context, url }) {
  const { page } = await openLab(context, url, '?worker=off');
  assert((await page.evaluate(() => window.meniscus.modelThread())) === 'main', 'the model runs in the page');
  const before = await report(page);
  const at = await hangDropper(page);
  await drops(page, at, 4);
  const after = await waitReport(page, (r) => r.totals.in_flight_mL < 1e-6 && r.totals.sourced_mL > 0.15, 8000);
  assert(after.containers['beaker-100'].volume_mL > before.containers['beaker-100'].volume_mL + 0.15, 'the drops landed in the beaker');
  assert(after.containers['beaker-100'].pH > before.containers['beaker-100'].pH, 'the base raised the pH');
}
