// The preferences beyond the page: a lesson that locks the HUD readouts hides the
// volume readout and the dialog says the lesson set it (a lesson that does not leaves the
// learner's choice, and the readout shows); reduced motion draws a shaken glass's waves smaller
// than the model's (read off the surface mesh's height texture through window.meniscusAccess)
// while the model's own are not calmed; high contrast outlines every glass, and a glass's edge
// stands out more from the bench in a screenshot, and a focused dropper is outlined in yellow; in VR (IWER) the preferences panel opened
// from its sign on the bench turns sound off and seated mode on with the controller ray; the
// language chosen in the preferences is the one the next start (without ?lang) picks.
import { join } from 'node:path';
import { assert, openLab } from './harness.mjs';
import { aimRight, pressRight } from './xr.mjs';
import { readPng } from './png.mjs';

/** Focuses the first glass's bench button and returns the HUD readout (after it has had time to show). */
async function readoutOnFocus(page) {
  const id = await page.evaluate(() => Object.keys(window.meniscus.report().containers)[0]);
  await page.focus(`.bench-object[data-object="${id}"]`);
  // the readout follows the focused object; wait on the bench caption as the sign a frame has drawn
  await page.waitForFunction((i) => document.activeElement?.dataset?.object === i, id, { timeout: 10_000 });
  await page.waitForTimeout(600);
  return page.evaluate(() => {
    const el = document.querySelector('.hud-info');
    return { text: el.textContent, shown: el.getBoundingClientRect().height > 0 && getComputedStyle(el).display !== 'none' };
  });
}

export async function lessonLocksTheHudReadouts({ context, url }) {
  // a lesson that does not lock it: the learner's choice (on), the volume shows
  const free = await openLab(context, url, '?lesson=colour-mixing&lang=en');
  await free.page.evaluate(() => localStorage.removeItem('meniscus.preferences'));
  const open = await readoutOnFocus(free.page);
  assert(open.shown && /mL/.test(open.text), `without a lock the HUD shows the focused glass's volume (${JSON.stringify(open)})`);
  await free.page.click('#preferences');
  assert(!(await free.page.isDisabled('#pref-hudReadouts')), 'without a lock the HUD readouts can be changed');
  // the titration lesson locks them off (show_volume: false)
  const { page, errors } = await openLab(context, url, '?lesson=acid-base-titration&lang=en');
  const locked = await readoutOnFocus(page);
  assert(!locked.shown && !/mL/.test(locked.text), `the locked lesson hides the volume readout (${JSON.stringify(locked)})`);
  await page.click('#preferences');
  assert(await page.isDisabled('#pref-hudReadouts'), 'the HUD readouts control is disabled');
  assert(!(await page.isChecked('#pref-hudReadouts')), 'and shows them off');
  const note = await page.textContent('#pref-hudReadouts-note');
  assert(note === 'set by this lesson', `the dialog says the lesson set it (${note})`);
  const describedBy = await page.getAttribute('#pref-hudReadouts', 'aria-describedby');
  assert(describedBy === 'pref-hudReadouts-note', 'the note is the control’s description');
  // the lock is not the learner's choice: nothing saved says off
  const saved = await page.evaluate(() => JSON.parse(localStorage.getItem('meniscus.preferences') ?? '{}'));
  assert(saved.hudReadouts !== false, 'the lock is not saved as the learner’s choice');
  assert(errors.length === 0 && free.errors.length === 0, `no console errors: ${[...errors, ...free.errors].join(' | ')}`);
}

/** Sets preferences through the dialog's own controls (as a learner would), then closes it. */
async function setInDialog(page, checks) {
  await page.click('#preferences');
  for (const [key, on] of Object.entries(checks)) await page.setChecked(`#pref-${key}`, on);
  await page.keyboard.press('Escape');
  await page.waitForFunction(() => !document.getElementById('preferences-dialog').open, null, { timeout: 5_000 });
}

/** Leaves the shared browser context's preferences as the other tests expect them. */
async function restorePrefs(page) {
  await page.evaluate(() => {
    const k = 'meniscus.preferences';
    const p = JSON.parse(localStorage.getItem(k) ?? '{}');
    localStorage.setItem(k, JSON.stringify({ ...p, reducedMotion: false, highContrast: false, sound: true, seatedVR: false, benchHeight_m: 0.9, volume: 0.6, shortcuts: true }));
  });
}

const GRAB_H = 0.095 * 0.6; // beaker-250's grab point above its base, m

/** Shakes the 250 mL beaker side to side with the mouse; samples the drawn and the model's waves. */
async function shakeAndSample(page) {
  const grab = await page.evaluate((h) => window.meniscus.clientPoint('beaker-250', h), GRAB_H - 0.01);
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  assert((await page.evaluate(() => window.meniscus.held())) === 'beaker-250', 'picked up the 250 mL beaker');
  const samples = [];
  for (let i = 0; i < 16; i++) {
    await page.mouse.move(grab.x + (i % 2 ? 70 : -70), grab.y - 30, { steps: 2 });
    await page.waitForTimeout(90);
    samples.push(await page.evaluate(() => window.meniscusAccess.surface('beaker-250')));
  }
  await page.mouse.up();
  // a few frames after the shake, the glass set down, the waves still running
  for (let i = 0; i < 6; i++) {
    await page.waitForTimeout(120);
    samples.push(await page.evaluate(() => window.meniscusAccess.surface('beaker-250')));
  }
  const wavy = samples.filter((s) => s && s.model_mm > 0.2);
  const shown = Math.max(0, ...samples.map((s) => s?.shown_mm ?? 0));
  const model = Math.max(0, ...samples.map((s) => s?.model_mm ?? 0));
  const ratio = wavy.length ? Math.max(...wavy.map((s) => s.shown_mm / s.model_mm)) : Number.NaN;
  return { shown, model, ratio, n: wavy.length };
}

export async function reducedMotionDrawsCalmerWaves({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lang=en');
  try {
    await setInDialog(page, { reducedMotion: false });
    const plain = await shakeAndSample(page);
    await page.waitForTimeout(2500); // the glass settles back
    await setInDialog(page, { reducedMotion: true });
    const calm = await shakeAndSample(page);
    console.log(`     drawn / model waves: plain ${plain.shown.toFixed(2)} / ${plain.model.toFixed(2)} mm, reduced motion ${calm.shown.toFixed(2)} / ${calm.model.toFixed(2)} mm`);
    assert(plain.n > 2 && calm.n > 2, `the shake made waves in the model both times (${plain.n}, ${calm.n} wavy samples)`);
    assert(plain.ratio > 0.95, `without reduced motion the surface draws the model's waves (${plain.ratio.toFixed(2)})`);
    assert(calm.ratio < 0.5, `with reduced motion the drawn surface moves less than the model's (${calm.ratio.toFixed(2)})`);
    assert(calm.shown < plain.shown * 0.7, `the drawn waves are calmer than without (${calm.shown.toFixed(2)} < ${plain.shown.toFixed(2)} mm)`);
    // the model is the same either way: its waves are as big as without
    assert(calm.model > plain.model * 0.4, `the model's own waves are not calmed (${calm.model.toFixed(2)} vs ${plain.model.toFixed(2)} mm)`);
  } finally {
    await restorePrefs(page);
  }
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}

const diff = (a, b) => Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2]));

/**
 * The colour step at a glass's edge on row y: the bench 28–32 px outside the expected edge is
 * the background; walking in from there, the first pixel that differs from it by more than 20
 * is the edge (a wide-angle view moves the silhouette off the expected point), and the step is
 * the strongest difference over the next 6 px.
 */
function edgeStep(png, x, y, dir) {
  const bg = [0, 0, 0];
  for (let k = 28; k <= 32; k++) {
    const c = png.mean(x + dir * k, y, 0);
    for (let i = 0; i < 3; i++) bg[i] += c[i] / 5;
  }
  for (let k = 27; k >= -14; k--) {
    if (diff(png.mean(x + dir * k, y, 0), bg) <= 20) continue;
    let best = 0;
    for (let m = k; m >= k - 6; m--) best = Math.max(best, diff(png.mean(x + dir * m, y, 0), bg));
    return best;
  }
  return 0;
}

async function glassEdges(page, file, id) {
  await page.waitForTimeout(600);
  await page.screenshot({ path: file });
  const png = readPng(file);
  const rOut = 0.0425 + 0.0018; // the waste beaker's outer radius, m
  let left = 0;
  let right = 0;
  for (const h of [0.03, 0.05, 0.07]) {
    const w = await page.evaluate(([i, y]) => window.meniscus.worldPoint(i, y), [id, h]);
    const at = (dx) => page.evaluate(([x, y, z]) => window.meniscus.clientOf(x, y, z), [w.x + dx, w.y - 0.9, w.z + 0.5]);
    const [c, r, l] = [await at(0), await at(rOut), await at(-rOut)];
    right += edgeStep(png, Math.round(r.x), Math.round(c.y), 1) / 3;
    left += edgeStep(png, Math.round(l.x), Math.round(c.y), -1) / 3;
  }
  return { left, right };
}

export async function highContrastOutlinesTheGlassware({ context, url, artifacts }) {
  const { page, errors } = await openLab(context, url, '?lang=en');
  try {
    await setInDialog(page, { highContrast: false });
    const plain = await glassEdges(page, join(artifacts, 'contrast-plain.png'), 'waste');
    assert((await page.evaluate(() => window.meniscusAccess.outlines().shown)) === 0, 'no outlines without high contrast');
    await setInDialog(page, { highContrast: true });
    const strong = await glassEdges(page, join(artifacts, 'contrast-high.png'), 'waste');
    const n = await page.evaluate(() => window.meniscusAccess.outlines().shown);
    const glasses = await page.evaluate(() => Object.keys(window.meniscus.report().containers).length);
    console.log(`     waste beaker edge against the bench: plain ${plain.left.toFixed(0)} / ${plain.right.toFixed(0)}, high contrast ${strong.left.toFixed(0)} / ${strong.right.toFixed(0)}; ${n} of ${glasses} glasses outlined`);
    assert(n === glasses, `every glass is outlined (${n} of ${glasses})`);
    for (const side of ['left', 'right']) {
      assert(strong[side] > plain[side] + 40 && strong[side] > 120, `high contrast makes the ${side} edge stand out from the bench (${plain[side].toFixed(0)} → ${strong[side].toFixed(0)})`);
    }
    // a focused dropper gets a yellow outline in the 3-D view
    const dropper = await page.evaluate(() => document.querySelector('.bench-object[data-object^="dropper"]')?.dataset.object);
    assert(dropper, 'a dropper on the bench');
    const yellowNear = async (file) => {
      // the page's own focus ring (a yellow DOM ring over the object) is hidden: only the 3-D view counts here
      await page.evaluate(() => {
        for (const r of document.querySelectorAll('.focus-ring')) r.style.visibility = 'hidden';
      });
      await page.screenshot({ path: file });
      const png = readPng(file);
      const c = await page.evaluate((id) => window.meniscus.clientPoint(id, 0.03), dropper);
      let n = 0;
      for (let y = Math.round(c.y) - 45; y <= Math.round(c.y) + 45; y++) {
        for (let x = Math.round(c.x) - 30; x <= Math.round(c.x) + 30; x++) {
          const [r, g, b] = png.mean(x, y, 0);
          if (r > 200 && g > 150 && b < 90) n++;
        }
      }
      return n;
    };
    const before = await yellowNear(join(artifacts, 'contrast-dropper-before.png'));
    await page.focus(`.bench-object[data-object="${dropper}"]`);
    await page.waitForFunction((id) => window.meniscusAccess.outlines().prop === id, dropper, { timeout: 10_000 });
    await page.waitForTimeout(300);
    const after = await yellowNear(join(artifacts, 'contrast-dropper-focused.png'));
    console.log(`     ${dropper}: yellow pixels around it ${before} → ${after} when focused`);
    assert(after > before + 20, `the focused dropper is outlined in yellow (${before} → ${after} yellow pixels)`);
  } finally {
    await restorePrefs(page);
  }
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}

/** Aims the IWER right controller's ray (−z) at a scene point from 45 cm in front and pulls the trigger. */
async function pointAndPull(page, target, lift = 0) {
  await aimRight(page, target, lift);
  await pressRight(page, 'trigger');
}

const savedPrefs = (page) => page.evaluate(() => JSON.parse(localStorage.getItem('meniscus.preferences') ?? '{}'));
const panel = (page) => page.evaluate(() => window.meniscusAccess.vrPanel());
const row = (st, id) => st.rows.find((r) => r.buttons.some((b) => b.id === id));

export async function vrPreferencesPanelTurnsSoundOffAndSeatedOn({ context, url, artifacts }) {
  const { page, errors } = await openLab(context, url, '?xr=emulate&lang=en');
  try {
    await restorePrefs(page);
    await page.reload();
    await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
    await page.evaluate(() => window.meniscus.ready);
    const before = await panel(page);
    assert(!before.presenting, 'outside VR the panel is not in view');
    await page.click('#enter-vr');
    await page.waitForFunction(() => window.meniscus.xrPresenting(), null, { timeout: 15_000 });
    await page.evaluate(() => {
      const d = window.meniscus.xrDevice;
      d.position.set(0, 1.55, 0.05);
      d.quaternion.set(Math.sin(-0.1), 0, 0, Math.cos(-0.1));
    });
    await page.waitForFunction(() => window.meniscus.xrHands().some((h) => h.handedness === 'right'), null, { timeout: 10_000 });
    let st = await panel(page);
    assert(st.presenting && !st.open && st.points.open, 'in VR the Preferences sign stands on the bench, the panel closed');
    // the sign opens the panel
    await pointAndPull(page, st.points.open);
    st = await panel(page);
    assert(st.open, 'pointing at the sign and pulling the trigger opened the panel');
    for (const id of ['lang', 'toggle:sound', 'volume:down', 'volume:up', 'toggle:seatedVR', 'toggle:reducedMotion', 'toggle:highContrast', 'toggle:shortcuts', 'toggle:hudReadouts', 'bench:down', 'bench:up', 'quality', 'close']) assert(st.points[id], `the panel has ${id}`);
    // the volume down a step and the single-key shortcuts off, saved (the desktop's keys follow the store)
    await pointAndPull(page, st.points['volume:down']);
    await pointAndPull(page, st.points['toggle:shortcuts']);
    const p0 = await savedPrefs(page);
    st = await panel(page);
    console.log(`     VR panel: volume ${p0.volume} (${row(st, 'volume:down').value}), shortcuts ${p0.shortcuts}`);
    assert(Math.abs(p0.volume - 0.5) < 1e-9 && row(st, 'volume:down').value === '50%', `the ray on Volume − took it from 60% to 50% (${p0.volume})`);
    assert(p0.shortcuts === false && row(st, 'toggle:shortcuts').buttons[0].label === 'Off', 'the ray on the shortcuts turned them off');
    assert(row(st, 'toggle:hudReadouts').buttons[0].enabled, 'the free bench leaves the HUD readouts to the learner');
    assert(row(st, 'toggle:sound').buttons[0].label === 'On', 'sound shows On');
    // sound off
    await pointAndPull(page, st.points['toggle:sound']);
    st = await panel(page);
    const p1 = await savedPrefs(page);
    assert(p1.sound === false, `the ray on Sound turned it off and saved it (${JSON.stringify(p1)})`);
    assert(row(st, 'toggle:sound').buttons[0].label === 'Off', 'the panel shows sound Off');
    // seated mode on: the rig lowers the bench for the learner
    const standing = await page.evaluate(() => window.meniscus.xrPresence());
    await pointAndPull(page, st.points['toggle:seatedVR']);
    await page.waitForTimeout(400);
    const p2 = await savedPrefs(page);
    const seated = await page.evaluate(() => window.meniscus.xrPresence());
    console.log(`     VR panel: sound ${p1.sound}, seated ${p2.seatedVR}; viewer y ${standing.viewer.y.toFixed(3)} → ${seated.viewer.y.toFixed(3)} m`);
    assert(p2.seatedVR === true, 'the ray on Seated turned seated mode on');
    assert(seated.viewer.y > standing.viewer.y + 0.1, 'seated, the bench comes down to the learner (the rig lifts the view)');
    await page.screenshot({ path: join(artifacts, 'vr-preferences.png') });
    // the panel closes (its buttons now at the lifted rig's offset)
    st = await panel(page);
    await pointAndPull(page, st.points.close, seated.viewer.y - 1.55);
    assert(!(await panel(page)).open, 'Close closes the panel');
  } finally {
    await restorePrefs(page);
  }
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}

/** A lesson that locks the HUD readouts (the titration: show_volume false) shows them disabled, "set by this lesson", on the VR panel too. */
export async function vrPreferencesPanelHonoursTheLessonsHudLock({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=acid-base-titration&xr=emulate&lang=en');
  await page.click('#enter-vr');
  await page.waitForFunction(() => window.meniscus.xrPresenting(), null, { timeout: 15_000 });
  const st = await panel(page);
  const r = row(st, 'toggle:hudReadouts');
  console.log(`     VR panel under the titration lesson: ${JSON.stringify(r)}`);
  assert(r && r.buttons[0].enabled === false && r.note === 'set by this lesson' && r.buttons[0].label === 'Off', `the HUD readouts locked off by the lesson (${JSON.stringify(r)})`);
  assert(row(st, 'toggle:sound').buttons[0].enabled, 'the other preferences stay the learner\'s');
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}

export async function preferencesLanguageIsTheNextStartsLanguage({ context, url }) {
  const { page, errors } = await openLab(context, url);
  const startLang = () => page.evaluate(() => document.documentElement.lang);
  // from a start with no saved language (earlier tests may have used the switcher): the browser's
  await page.evaluate(() => localStorage.removeItem('meniscus.lang'));
  await page.reload();
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  const first = await startLang();
  const other = first === 'ja' ? 'en' : 'ja';
  try {
    await page.click('#preferences');
    await page.selectOption('#pref-lang', other);
    await page.keyboard.press('Escape');
    await page.waitForFunction((l) => document.documentElement.lang === l, other, { timeout: 10_000 });
    // a new start with no ?lang: the preferences' language
    await page.reload();
    await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
    await page.evaluate(() => window.meniscus.ready);
    assert((await startLang()) === other, `the next start is in the language chosen in the preferences (${await startLang()})`);
    // Automatic: the next start follows the browser again
    await page.click('#preferences');
    await page.selectOption('#pref-lang', '');
    await page.keyboard.press('Escape');
    await page.reload();
    await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
    await page.evaluate(() => window.meniscus.ready);
    assert((await startLang()) === first, `Automatic gives the browser's language back (${await startLang()})`);
  } finally {
    await page.evaluate(() => {
      localStorage.removeItem('meniscus.lang');
      const k = 'meniscus.preferences';
      localStorage.setItem(k, JSON.stringify({ ...JSON.parse(localStorage.getItem(k) ?? '{}'), lang: null }));
    });
  }
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}
