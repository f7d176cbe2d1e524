// Filling a burette through a funnel in the browser (lesson 13), from the keyboard: the
// funnel stands in the empty burette's top; the beaker of acid picked up (Enter), taken over the
// funnel by the arrows (the keyboard lifts it above the funnel's rim, 0.8 m up) and tilted (E);
// the acid runs through the funnel into the burette, under 3 % spilled (a screenshot of the
// pour, the camera stepped back by the wheel); the funnel picked up,
// nudged to a free part of the bench (Shift+arrows) and set down there: it no longer stands in
// the burette, and the lesson's first two steps are done.
import { join } from 'node:path';
import { assert, openLab, report, waitReport } from './harness.mjs';
import { arrowOver, tabTo } from './keys.mjs';

export async function funnelFillsTheBuretteFromTheKeyboard({ context, url, artifacts }) {
  const { page, errors } = await openLab(context, url, '?lesson=filling-a-burette&lang=en');
  const r0 = await report(page);
  assert(r0.containers.funnel.stands_in === 'burette', `the funnel starts in the burette's top (${r0.containers.funnel.stands_in})`);
  assert(r0.containers.burette.volume_mL < 0.01, 'the burette starts empty');
  const acid0 = r0.containers.acid.volume_mL;

  await tabTo(page, 'acid');
  await page.keyboard.press('Enter');
  assert((await page.evaluate(() => window.meniscus.held())) === 'acid', 'Enter picked up the beaker of acid');
  await arrowOver(page, 'Funnel');
  for (let i = 0; i < 12; i++) {
    await page.keyboard.press('e');
    await page.waitForTimeout(120);
  }
  const pouring = await waitReport(page, (r) => r.containers.burette.volume_mL > 5, 60_000);
  assert(pouring.containers.burette.volume_mL > 5, `the acid runs through the funnel into the burette (${pouring.containers.burette.volume_mL.toFixed(2)} mL)`);
  // for the picture only: the wheel over the floor steps the camera back, so the funnel 0.8 m up is in view
  await page.mouse.move(200, 600);
  for (let i = 0; i < 10; i++) await page.mouse.wheel(0, 100);
  await page.waitForTimeout(400);
  await page.screenshot({ path: join(artifacts, 'funnel-pour.png') });
  const full = await waitReport(page, (r) => r.containers.acid.volume_mL < 3 && r.containers.funnel.volume_mL < 0.5, 90_000);
  await page.keyboard.press('Enter');
  const b = full.containers.burette.volume_mL;
  console.log(`     funnel: ${(acid0 - full.containers.acid.volume_mL).toFixed(2)} mL poured, ${b.toFixed(2)} mL in the burette, ${full.totals.spilled_mL.toFixed(2)} mL spilled`);
  assert(b > 45, `the burette filled (${b.toFixed(2)} mL)`);
  // the keyboard holds the lip just outside the near rim (KeyboardInput.poseAt): the last trickle
  // runs down the beaker's outside, as from a beaker, under 3 % of the pour
  assert(full.totals.spilled_mL < 0.03 * (acid0 - full.containers.acid.volume_mL), `next to nothing spilled (${full.totals.spilled_mL.toFixed(2)} mL)`);

  // the funnel out: picked up, nudged towards the learner onto a free part of the bench, set down
  await tabTo(page, 'funnel');
  await page.keyboard.press('Enter');
  assert((await page.evaluate(() => window.meniscus.held())) === 'funnel', 'Enter picked up the funnel');
  for (let i = 0; i < 12; i++) await page.keyboard.press('Shift+ArrowDown');
  await page.keyboard.press('Enter');
  const out = await waitReport(page, (r) => r.containers.funnel.stands_in === null, 5_000);
  assert(out.containers.funnel.stands_in === null, `set down on the bench, the funnel is out of the burette (${out.containers.funnel.stands_in})`);
  assert(out.containers.funnel.position_mm[1] < 1, 'it stands on the bench top');
  // the lesson's panel is on its third step, the delivery
  await page.waitForFunction(() => /Open the stopcock/.test(document.querySelector('.lesson-instructions')?.textContent ?? ''), null, { timeout: 10_000 });
  const stepText = await page.textContent('.lesson-step-number');
  console.log(`     lesson: ${stepText}`);
  assert(/Step 3 of/.test(stepText), `the lesson moved on to step 3 (${stepText})`);
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
  await page.close();
}
