// The NaOH dropper bottle dragged over the 100 mL beaker (dilute HCl with phenolphthalein) and
// clicked: drops fall as particles, the base tips the acid over and the liquid turns pink — in
// the report (pH, colour) and on screen (pixels); totals stay conserved, drops counted as a source.
import { join } from 'node:path';
import { readPng } from './png.mjs';
import { assert, conserved, openLab, report, waitReport } from './harness.mjs';

export async function dropperAddsDrops({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  const before = await report(page);
  const d = await page.evaluate(() => window.meniscus.clientPoint('dropper-naoh', 0.03));
  const b = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  const over = await page.evaluate(([x, z]) => window.meniscus.clientOf(x, 0.18, z), [b.x, b.z + 0.5]);
  await page.mouse.move(d.x, d.y);
  await page.mouse.down();
  assert((await page.evaluate(() => window.meniscus.held())) === 'dropper-naoh', 'picked up the NaOH dropper');
  await page.mouse.move(over.x, over.y, { steps: 8 });
  await page.waitForTimeout(300);
  await page.mouse.up(); // it stays hanging over the beaker
  const hang = await page.evaluate(() => window.meniscus.clientPoint('dropper-naoh', 0.03));
  for (let i = 0; i < 6; i++) {
    await page.mouse.click(hang.x, hang.y);
    await page.waitForTimeout(120);
  }
  const after = await waitReport(page, (r) => r.totals.in_flight_mL < 1e-6 && r.totals.sourced_mL > 0.25, 8000);
  await page.waitForTimeout(1500);
  const file = join(artifacts, 'drops.png');
  await page.screenshot({ path: file });
  const c0 = before.containers['beaker-100'].color;
  const c1 = after.containers['beaker-100'].color;
  console.log(`     drops: sourced ${after.totals.sourced_mL.toFixed(2)} mL, 100 mL beaker ${c0} → ${c1}`);
  assert(after.totals.sourced_mL >= 0.25, `six drops were released (${after.totals.sourced_mL} mL)`);
  assert(after.containers['beaker-100'].volume_mL > before.containers['beaker-100'].volume_mL + 0.2, 'the drops landed in the beaker');
  assert(c1 !== c0, 'the beaker changed colour');
  assert(conserved(after), `totals conserved (drift ${after.totals.drift_mL} mL)`);
  const pH0 = before.containers['beaker-100'].pH;
  const pH1 = after.containers['beaker-100'].pH;
  console.log(`     pH ${pH0.toFixed(2)} → ${pH1.toFixed(2)}`);
  assert(pH0 < 5 && pH1 > 9, `NaOH made the acidic phenolphthalein basic (pH ${pH0} → ${pH1})`);
  // on screen: the middle of the liquid column is pink (phenolphthalein's base form)
  const lv = after.containers['beaker-100'].level_mm / 1000;
  const p = await page.evaluate(([h]) => window.meniscus.clientPoint('beaker-100', h), [lv * 0.5 + 0.002]);
  const px = readPng(file).mean(p.x, p.y, 3);
  console.log(`     pixels: 100 mL beaker ${px.map(Math.round)}`);
  assert(px[0] > px[1] + 40 && px[2] > px[1] + 10, `the beaker shows pink (${px})`);
  // the HUD's pH meter reads the held/hovered container
  await page.mouse.move(p.x, p.y);
  await page.waitForTimeout(400);
  const info = await page.textContent('.hud-info');
  console.log(`     HUD: ${info}`);
  assert(/pH \d+\.\d\d/.test(info ?? ''), `the HUD shows the beaker's pH (${info})`);
}
