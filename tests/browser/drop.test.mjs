// A dropper bottle dragged over the 100 mL beaker and clicked: drops fall as particles and
// tint the liquid (the report's colour changes; totals stay conserved, the drops counted as a source).
import { join } from 'node:path';
import { assert, conserved, openLab, report, waitReport } from './harness.mjs';

export async function dropperAddsDrops({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  const before = await report(page);
  const d = await page.evaluate(() => window.meniscus.clientPoint('dropper-red', 0.03));
  const b = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  const over = await page.evaluate(([x, z]) => window.meniscus.clientOf(x, 0.18, z), [b.x, b.z + 0.5]);
  await page.mouse.move(d.x, d.y);
  await page.mouse.down();
  assert((await page.evaluate(() => window.meniscus.held())) === 'dropper-red', 'picked up the red dropper');
  await page.mouse.move(over.x, over.y, { steps: 8 });
  await page.waitForTimeout(300);
  await page.mouse.up(); // it stays hanging over the beaker
  const hang = await page.evaluate(() => window.meniscus.clientPoint('dropper-red', 0.03));
  for (let i = 0; i < 6; i++) {
    await page.mouse.click(hang.x, hang.y);
    await page.waitForTimeout(120);
  }
  const after = await waitReport(page, (r) => r.totals.in_flight_mL < 1e-6 && r.totals.sourced_mL > 0.25, 8000);
  await page.waitForTimeout(1500);
  await page.screenshot({ path: join(artifacts, 'drops.png') });
  const c0 = before.containers['beaker-100'].color;
  const c1 = after.containers['beaker-100'].color;
  console.log(`     drops: sourced ${after.totals.sourced_mL.toFixed(2)} mL, 100 mL beaker ${c0} → ${c1}`);
  assert(after.totals.sourced_mL >= 0.25, `six drops were released (${after.totals.sourced_mL} mL)`);
  assert(after.containers['beaker-100'].volume_mL > before.containers['beaker-100'].volume_mL + 0.2, 'the drops landed in the beaker');
  assert(c1 !== c0, 'the beaker changed colour');
  assert(conserved(after), `totals conserved (drift ${after.totals.drift_mL} mL)`);
}
