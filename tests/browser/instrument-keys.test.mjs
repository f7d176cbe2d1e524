// The instruments by keyboard in the browser (the pH meter and strips,
// src/input/instrument-keys.ts): lesson 08 with only Tab and the instrument keys — P puts the
// probe in the pH 6.86 buffer, K calibrates once the reading has settled, the same in the 4.01
// buffer, P in the acetic acid and M reads it aloud, U dips a strip in the sodium carbonate. The
// live region says each (read back from it), the report agrees (two calibration points, the
// probe in the vinegar, the display said to 0.01 as the report has it, the strip in the soda),
// and the lesson's calibration steps are done. Nothing but keys.
import { assert, openLab, report } from './harness.mjs';
import { recordLive, tabTo } from './keys.mjs';

/** Lab seconds pass (the meter's ~2 s response settles) */
async function waitLab(page, s) {
  const t0 = (await report(page)).time_s;
  await page.waitForFunction(([a, d]) => window.meniscus.report().time_s >= a + d, [t0, s], { timeout: 120_000 });
}

export async function instrumentKeysCalibrateReadAndDip({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=ph-meter&lang=en&speed=4');
  const said = await recordLive(page);
  for (const [glass, pH] of [['b7', '6.86'], ['b4', '4.01']]) {
    await tabTo(page, glass);
    await page.keyboard.press('p');
    await waitLab(page, 12);
    await page.keyboard.press('k');
    await page.waitForFunction((p) => window.__said.some((t) => t.includes(`calibrated at pH ${p}`)), pH, { timeout: 10_000 });
  }
  await tabTo(page, 'vinegar');
  await page.keyboard.press('p');
  await waitLab(page, 12);
  await page.keyboard.press('m');
  await page.waitForFunction(() => window.__said.some((t) => t.includes('the pH meter reads')), null, { timeout: 10_000 });
  const r = await report(page);
  const m = r.instruments.ph_meters.meter;
  const all = (await said()).join(' | ');
  console.log(`     live region: ${all.slice(0, 500)}`);
  assert(m.calibrated === 2 && m.in === 'vinegar', `two calibration points, the probe in the vinegar (${JSON.stringify(m)})`);
  const readAloud = /the pH meter reads (\d+\.\d\d)/.exec(all);
  assert(readAloud && Math.abs(Number(readAloud[1]) - m.pH) <= 0.02, `M said the display (${readAloud?.[1]} vs ${m.pH})`);
  await tabTo(page, 'soda');
  await page.keyboard.press('u');
  await page.waitForFunction(() => window.__said.some((t) => t.includes('a pH strip dipped in')), null, { timeout: 10_000 });
  const s = (await report(page)).instruments.ph_strips.strips;
  const dipped = (await said()).find((t) => t.includes('a pH strip dipped in'));
  console.log(`     ${dipped}`);
  assert(s.in === 'soda' && dipped.includes(`pH ${s.chart_pH}`), `the strip in the soda, its chart pH said (${JSON.stringify(s)})`);
  const st = await page.evaluate(() => window.meniscus.lesson());
  assert(st.steps[0].done && st.steps[1].done, `the lesson's calibration steps are done (${JSON.stringify(st.steps.map((x) => x.done))})`);
  assert(errors.length === 0, `no console errors (${errors.join(' | ')})`);
}
