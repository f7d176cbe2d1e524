// Touch is a first-class mode: one finger drags the 250 mL beaker over the 100 mL one, a
// second finger dragged sideways tilts it to pour (CDP touch events → pointer events).
import { assert, conserved, openLab, report, waitReport } from './harness.mjs';

export async function touchDragAndTiltPour({ context, url }) {
  const { page } = await openLab(context, url);
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
  const before = await report(page);
  const g = await page.evaluate(() => window.meniscus.clientPoint('beaker-250', 0.047));
  const b = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  const to = await page.evaluate(([x, z]) => window.meniscus.clientOf(x - 0.068, 0.177, z), [b.x, b.z + 0.5]);
  await touch('touchStart', [[g.x, g.y]]);
  for (let i = 1; i <= 10; i++) {
    await touch('touchMove', [[g.x + ((to.x - g.x) * i) / 10, g.y + ((to.y - g.y) * i) / 10]]);
    await page.waitForTimeout(30);
  }
  assert((await page.evaluate(() => window.meniscus.held())) === 'beaker-250', 'one finger picked up the beaker');
  await page.waitForTimeout(300);
  // a second finger lands beside it and slides right: tilt
  const f2 = [to.x + 150, to.y + 100];
  await touch('touchStart', [[to.x, to.y], f2]);
  let r = await report(page);
  for (let i = 1; i <= 30 && r.containers['beaker-100'].volume_mL < before.containers['beaker-100'].volume_mL + 0.5 && r.totals.in_flight_mL < 2; i++) {
    await touch('touchMove', [[to.x, to.y], [f2[0] + i * 8, f2[1]]]);
    await page.waitForTimeout(120);
    r = await report(page);
  }
  const mid = await waitReport(page, (x) => x.containers['beaker-100'].volume_mL > before.containers['beaker-100'].volume_mL + 10, 10_000);
  await touch('touchEnd', []);
  const after = await waitReport(page, (x) => x.totals.in_flight_mL < 0.05, 6000);
  const gained = mid.containers['beaker-100'].volume_mL - before.containers['beaker-100'].volume_mL;
  console.log(`     touch pour: 100 mL beaker +${gained.toFixed(1)} mL, held after lift-off: ${await page.evaluate(() => window.meniscus.held())}`);
  assert(gained > 10, `touch pour moved > 10 mL (got ${gained.toFixed(1)})`);
  assert((await page.evaluate(() => window.meniscus.held())) === null, 'lifting the fingers sets it down');
  assert(conserved(after), `totals conserved (drift ${after.totals.drift_mL} mL)`);
}
