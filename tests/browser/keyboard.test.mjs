// Keyboard-only use of the lab, as a learner without a pointer: only Tab, Enter,
// Space, the arrows and the tool keys (page.keyboard; no mouse or touch event anywhere).
// - keyboardTitration: the titration lesson end to end — phenolphthalein into the flask from
//   the dropper (Enter, arrows, D), then the acid from the burette over the flask: its stopcock
//   opened with O, closed with C and single drops with D, read off its button ("reads 12.34
//   mL", and what the flask under it holds) until the flask is no longer pink (a dropper
//   burette: D, counted by the live region); the readings and the concentration typed in, the
//   choice by arrows and Space, hand in: passed.
// - shortcutsStayOutOfFields: "1.0", Backspace, "T" (and "H") typed in the answer box change
//   nothing on the bench; with Ctrl held T does nothing; turned off in the preferences T does
//   nothing, turned back on it runs the tap.
// - liveRegionSaysPourAndColour: a keyboard pour of the blue copper sulfate into the colourless
//   100 mL beaker; the live region says the pour (once) and the colour change; the Describe
//   button's scene summary says what is where.
import { assert, openLab, report, waitReport } from './harness.mjs';
import { arrowOver, focusedText, recordLive, tabTo, tiltUntilGained } from './keys.mjs';

/** Tab until `pred(activeElement)` (evaluated in the page) holds. */
async function tabUntil(page, pred, what, max = 80, arg = null) {
  for (let i = 0; i < max; i++) {
    if (await page.evaluate(pred, arg)) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached ${what}`);
}

/** The flask's part of a label read with the burette over it ("— it holds 10 mL, pink, pH 12.9"). */
const flaskPart = (label) => /it holds (.*)$/.exec(label)?.[1] ?? '';
const flaskPH = (label) => Number(/pH ([\d.]+)/.exec(flaskPart(label))?.[1] ?? Number.NaN);
const reading = (label) => Number(/reads ([\d.]+) mL/.exec(label)?.[1] ?? Number.NaN);

/** Polls the focused button's label until `pred(label)`; returns it. */
async function waitLabel(page, pred, ms, what) {
  const t0 = Date.now();
  let l = await focusedText(page);
  while (!pred(l) && Date.now() - t0 < ms) {
    await page.waitForTimeout(150);
    l = await focusedText(page);
  }
  assert(pred(l), `${what} (${l})`);
  return l;
}

/** Types a numeric answer as a learner: Tab to its box, type, Tab to Answer, Enter; the feedback says Correct. */
async function answerNumeric(page, q, value) {
  await tabUntil(page, (id) => document.activeElement?.matches(`.lesson-question[data-question="${id}"] .lesson-input`), `the ${q} box`, 80, q);
  await page.keyboard.type(value);
  await page.keyboard.press('Tab');
  assert(await page.evaluate((id) => document.activeElement?.matches(`[data-question="${id}"] .lesson-answer`), q), `Tab goes from the ${q} box to its Answer button`);
  await page.keyboard.press('Enter');
  await page.waitForTimeout(200);
  const feedback = await page.textContent(`[data-question="${q}"] .lesson-feedback`);
  assert(/Correct/.test(feedback), `${q}: ${value} was right (${feedback})`);
  assert(await page.evaluate((id) => document.activeElement?.matches(`[data-question="${id}"] .lesson-feedback`), q), `focus stayed in the ${q} question (on its feedback) after the panel updated`);
}

export async function keyboardTitration({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=acid-base-titration&lang=en&speed=3');
  const said = await recordLive(page);
  const flask = 'Erlenmeyer 250 mL';
  // phenolphthalein: two drops into the flask
  await tabTo(page, 'php');
  await page.keyboard.press('Enter');
  assert((await page.evaluate(() => window.meniscus.held())) === 'php', 'Enter picked up the phenolphthalein dropper');
  await arrowOver(page, flask);
  for (let i = 0; i < 2; i++) {
    await page.keyboard.press('d');
    await page.waitForTimeout(400);
  }
  await page.keyboard.press('Enter');
  await tabTo(page, 'burette');
  const answers = {};
  if (/stopcock/.test(await focusedText(page))) {
    // a burette on its stand over the flask: its button reads the scale and says what the flask holds
    let l = await waitLabel(page, (x) => /pink/.test(flaskPart(x)), 8000, 'the flask is pink before the acid');
    const initial = reading(l);
    for (let i = 0; i < 4; i++) await page.keyboard.press('o');
    await waitLabel(page, (x) => flaskPH(x) < 12, 90_000, 'fully open, the flask came down to pH 12');
    await page.keyboard.press('c');
    await page.keyboard.press('o');
    await page.keyboard.press('o');
    await waitLabel(page, (x) => flaskPH(x) < 11 || !/pink/.test(flaskPart(x)), 90_000, 'dripping fast, the flask came down to pH 11');
    await page.keyboard.press('c');
    let drops = 0;
    l = await focusedText(page);
    while (/pink/.test(flaskPart(l)) && drops < 60) {
      const r0 = reading(l);
      await page.keyboard.press('d');
      drops++;
      await waitLabel(page, (x) => reading(x) > r0, 15_000, 'one drop left the burette');
      await page.waitForTimeout(900);
      l = await focusedText(page);
    }
    assert(!/pink/.test(flaskPart(l)), `the pink went after ${drops} single drops (${l})`);
    await page.waitForTimeout(800);
    const final = reading(await focusedText(page));
    const V = final - initial;
    console.log(`     keyboard titration (burette): ${initial.toFixed(2)} → ${final.toFixed(2)} mL, V = ${V.toFixed(2)} mL after ${drops} single drops`);
    answers.initial = initial.toFixed(2);
    answers.final = final.toFixed(2);
    answers.conc = ((0.1 * V) / 10).toFixed(4);
  } else {
    // a dropper burette: drop by drop, until the flask's description (read with it held over the flask) is no longer pink
    await page.keyboard.press('Enter');
    await arrowOver(page, flask);
    await waitLabel(page, (x) => /pink/.test(flaskPart(x)), 8000, 'the flask is pink before the acid');
    let drops = 0;
    while (drops < 80) {
      await page.keyboard.press('d');
      drops++;
      await page.waitForTimeout(drops < 16 ? 250 : 650);
      if (!/pink/.test(flaskPart(await focusedText(page)))) break;
    }
    const at = await focusedText(page);
    assert(!/pink/.test(flaskPart(at)), `the pink went after ${drops} drops (${at})`);
    await page.keyboard.press('Enter'); // leave the burette over the flask
    // the live region counted the drops and their volume; the learner works out c = 0.100 × V ÷ 10
    await page.waitForFunction(() => window.__said.some((t) => /mL in all/.test(t)), null, { timeout: 10_000 });
    const counts = (await said()).flatMap((t) => [...t.matchAll(/drop (\d+), ([\d.]+) mL in all/g)].map((m) => ({ n: Number(m[1]), mL: Number(m[2]) })));
    const last = counts.reduce((a, b) => (b.n > a.n ? b : a), { n: 0, mL: 0 });
    assert(last.n === drops, `the live region counted ${last.n} acid drops (pressed D ${drops} times)`);
    console.log(`     keyboard titration (dropper): end point after ${drops} drops = ${last.mL} mL`);
    answers.conc = ((0.1 * last.mL) / 10).toFixed(4);
  }
  await page.waitForTimeout(600);
  const steps = await page.evaluate(() => window.meniscus.lesson());
  assert(steps.steps.every((s) => s.done), `both steps done (${JSON.stringify(steps.steps.map((s) => s.done))})`);
  // the numeric answers, typed; then the choice, by keyboard; then hand in
  for (const q of ['initial', 'final', 'conc']) if (answers[q] && (await page.locator(`[data-question="${q}"]`).count())) await answerNumeric(page, q, answers[q]);
  await tabUntil(page, () => document.activeElement?.matches('[data-question="why"] input[type=radio]'), 'the first choice');
  // arrows move within the radio group; the right answer is "ph"
  for (let i = 0; i < 4 && !(await page.evaluate(() => document.activeElement?.value === 'ph')); i++) await page.keyboard.press('ArrowDown');
  await page.keyboard.press('Space');
  await tabUntil(page, () => document.activeElement?.matches('[data-question="why"] .lesson-answer'), 'the last Answer button');
  await page.keyboard.press('Enter');
  await page.waitForTimeout(300);
  // the last right answer may finish the lesson by itself; otherwise hand in
  if (!(await page.evaluate(() => window.meniscus.lesson())).finished) {
    await tabUntil(page, () => document.activeElement?.matches('.lesson-finish'), 'Hand in');
    await page.keyboard.press('Enter');
  }
  const st = await page.evaluate(() => window.meniscus.lesson());
  assert(st.finished && st.status === 'passed', `the lesson is passed (${st.status}, score ${JSON.stringify(st.score)})`);
  assert(/Passed/.test(await page.textContent('.lesson-status')), 'the panel says Passed');
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}

export async function shortcutsStayOutOfFields({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=acid-base-titration&lang=en');
  const before = await report(page);
  await tabUntil(page, () => document.activeElement?.matches('.lesson-input'), 'the answer box');
  await page.keyboard.type('1.0');
  await page.keyboard.press('Backspace');
  await page.keyboard.type('T');
  await page.keyboard.type('H');
  await page.keyboard.press('Space');
  await page.waitForTimeout(600);
  const value = await page.inputValue('.lesson-input');
  assert(value === '1.TH ', `the box holds what was typed (${JSON.stringify(value)})`);
  const tapOn = (r) => r.totals.sourced_mL > before.totals.sourced_mL + 1;
  const after = await report(page);
  assert(!tapOn(after), 'T in the box did not run the tap');
  assert(!(await page.isVisible('.confirm-box')), 'Backspace in the box did not open the reset dialog');
  assert(await page.evaluate(() => document.querySelector('.hud-help').classList.contains('hidden')), 'H in the box did not open Help');
  assert(after.containers.flask.volume_mL === before.containers.flask.volume_mL, 'nothing changed on the bench');
  // out of the box: Ctrl+T does nothing on the bench; the shortcut off in the preferences, T does nothing; on again, T runs the tap
  await page.keyboard.press('Escape');
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('Control+t').catch(() => undefined);
  await page.waitForTimeout(400);
  assert(!tapOn(await report(page)), 'Ctrl+T did not run the tap');
  await tabUntil(page, () => document.activeElement?.id === 'preferences', 'the Preferences button');
  await page.keyboard.press('Enter');
  await tabUntil(page, () => document.activeElement?.id === 'pref-shortcuts', 'the shortcuts checkbox');
  await page.keyboard.press('Space');
  await page.keyboard.press('Escape');
  assert(!(await page.isVisible('#preferences-dialog')), 'Escape closed the preferences');
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('t');
  await page.waitForTimeout(800);
  assert(!tapOn(await report(page)), 'with shortcuts off, T did not run the tap');
  await page.evaluate(() => document.getElementById('preferences-dialog').showModal());
  await page.focus('#pref-shortcuts');
  await page.keyboard.press('Space');
  await page.keyboard.press('Escape');
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('t');
  const ran = await waitReport(page, tapOn, 5000);
  assert(tapOn(ran), 'with shortcuts on again, T ran the tap');
  await page.keyboard.press('t');
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}

export async function liveRegionSaysPourAndColour({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lang=en');
  const said = await recordLive(page);
  const before = await report(page);
  await tabTo(page, 'beaker-250');
  const label = await focusedText(page);
  assert(/Beaker 250 mL, 150 mL, blue/.test(label), `the beaker's button names it and its state (${label})`);
  await page.keyboard.press('Enter');
  await arrowOver(page, 'Beaker 100 mL');
  // tilt a step at a time until the small beaker gains 12 mL, then tilt back and set it down
  const r = (await tiltUntilGained(page, 'beaker-100', 12)).after;
  for (let i = 0; i < 18; i++) await page.keyboard.press('q');
  await page.waitForTimeout(1200);
  await page.keyboard.press('Enter');
  const gained = r.containers['beaker-100'].volume_mL - before.containers['beaker-100'].volume_mL;
  assert(gained >= 12, `the keyboard pour moved liquid (+${gained.toFixed(1)} mL)`);
  // the region says at most one update per 1.2 s: the pour, the colour and the set-down may come in different updates
  await page.waitForFunction(() => window.__said.some((t) => /poured [\d.]+ mL into Beaker 100 mL/.test(t)) && window.__said.some((t) => /Beaker 100 mL: the solution turned [a-z -]*blue/.test(t)) && window.__said.some((t) => /set Beaker 250 mL down in its place/.test(t)), null, { timeout: 15_000 }).catch(() => undefined);
  const all = (await said()).join(' | ');
  console.log(`     live region: ${all.slice(0, 400)}`);
  assert(/poured [\d.]+ mL into Beaker 100 mL/.test(all), 'the live region said the pour');
  assert(/Beaker 100 mL: the solution turned [a-z -]*blue/.test(all), 'the live region said the colour change');
  assert(/set Beaker 250 mL down in its place/.test(all), 'the live region said where it was set down');
  assert((all.match(/poured [\d.]+ mL into/g) ?? []).length === 1, 'one pour was said once, not once per frame');
  // the scene summary on demand: the Describe button, reached with Tab
  await tabUntil(page, () => document.activeElement?.id === 'describe', 'the Describe button');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => window.__said.some((t) => /things on the bench, from left to right/.test(t)), null, { timeout: 10_000 });
  const summary = (await said()).find((t) => /from left to right/.test(t));
  console.log(`     summary: ${summary.slice(0, 300)}…`);
  assert(/Beaker 100 mL, [\d.]+ mL, [a-z -]*blue/.test(summary) && /Glass rod/.test(summary) && /The tap is off/.test(summary), 'the summary says what is where and what each glass holds');
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}
