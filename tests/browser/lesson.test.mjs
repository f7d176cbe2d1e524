// Lessons in the browser: every shipped lesson loaded with ?lesson=<id> and its own
// script replayed (?replay=N: the script's poses through Grabbables.setPose before each fixed
// step, its drips through the dropper path) until the LessonPlayer — fed by the LabTracker from
// the live lab, the same checks as headless — reports it completed. Along the way: the side
// panel shows the step, the notebook logs drops and pH readings and plots the titration curve,
// the precipitate shows turbid on screen, and both languages render with no missing keys.
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { readPng } from './png.mjs';
import { assert, openLab, report } from './harness.mjs';
import { aimRight, pressRight } from './xr.mjs';

const LESSON_DIR = new URL('../../lessons/', import.meta.url);
const FILES = Object.fromEntries(
  readdirSync(LESSON_DIR)
    .filter((f) => f.endsWith('.json'))
    .sort()
    .map((f) => JSON.parse(readFileSync(new URL(f, LESSON_DIR), 'utf8')))
    .map((d) => [d.id, d]),
);
/** every shipped lesson, in file order (lessons/*.json); MENISCUS_LESSONS=id,id narrows a local run */
const LESSONS = process.env.MENISCUS_LESSONS ? process.env.MENISCUS_LESSONS.split(',') : Object.keys(FILES);

/** The steepest point of a container's pH readings (the notebook's titration curve): added mL there. */
function equivalence_mL(entries, container) {
  const c = entries.filter((e) => e.kind === 'pH' && e.container === container);
  let best = -1;
  let at = null;
  for (let i = 1; i < c.length; i++) {
    const dv = c[i].added_mL - c[i - 1].added_mL;
    if (!(dv > 1e-9)) continue;
    const slope = Math.abs(c[i].pH - c[i - 1].pH) / dv;
    if (slope > best) {
      best = slope;
      at = (c[i].added_mL + c[i - 1].added_mL) / 2;
    }
  }
  return at;
}

/**
 * Answers every question through the side panel as a learner: choices from the lesson's script, the
 * titration's concentration from the curve; the permanganate titration's from the notebook: the volume
 * that had run into the flask when its end-point step was done.
 */
async function answerInPanel(page, lesson) {
  for (const a of lesson.script.answers ?? []) {
    const box = page.locator(`.lesson-question[data-question="${a.question}"]`);
    if (typeof a.value === 'object' && 'reading' in a.value) {
      // A burette or cylinder read as a learner reads it, to 0.01 mL: now, or before any liquid
      // moved (at_start, or at a first step that comes before): from the lesson's own contents and
      // the scale seen now (a scale reading down has reading + volume = its 0 mark's volume).
      const now = (await page.evaluate(() => window.meniscus.report())).containers[a.value.reading];
      let v = now.reading_mL;
      const v0 = lesson.apparatus.containers.find((c) => c.id === a.value.reading).contents?.volume_mL;
      if ((a.value.at_step || a.value.at_start) && v0 !== undefined) {
        v = Math.abs(now.reading_mL - now.volume_mL) < 1e-6 ? v0 : now.reading_mL + now.volume_mL - v0;
      } else if (a.value.at_step) {
        // a glass filled during the lesson (lesson 13's burette, through the funnel): its reading at
        // the step is now's less what it has let out since, the notebook's moves into other glasses
        const nb = await page.evaluate(() => window.meniscus.notebook());
        const tStep = nb.find((e) => e.kind === 'step' && e.detail === a.value.at_step)?.t_s ?? Number.POSITIVE_INFINITY;
        const out = nb.filter((e) => e.kind === 'moved' && e.container !== a.value.reading && e.t_s > tStep && e.volume_mL > 0).reduce((s, e) => s + e.volume_mL, 0);
        v = now.reading_mL - out;
      }
      console.log(`       ${a.question}: ${a.value.reading} reads ${v.toFixed(2)} mL`);
      await box.locator('.lesson-input').fill(v.toFixed(2));
    } else if (typeof a.value === 'object' && lesson.id === 'permanganate-titration') {
      // MnO4- + 5 Fe2+: c = 5 × 0.0200 × V / 20 mL, V what had run in by the end point (notebook)
      const nb = await page.evaluate(() => window.meniscus.notebook());
      const tEnd = nb.find((e) => e.kind === 'step' && e.detail === 'endpoint')?.t_s ?? Number.POSITIVE_INFINITY;
      const V = nb.filter((e) => e.kind === 'moved' && e.container === 'flask' && e.t_s <= tEnd && e.volume_mL > 0).reduce((v, e) => v + e.volume_mL, 0);
      const c = (5 * 0.02 * V) / 20;
      console.log(`       ${a.question}: end point at ${V.toFixed(2)} mL → ${c.toFixed(4)} mol/L`);
      await box.locator('.lesson-input').fill(c.toFixed(4));
    } else if (typeof a.value === 'object' && 'temperature_rise' in a.value) {
      // the rise the thermometer shows: every liquid starts at the room's 25 °C
      const T = (await page.evaluate(() => window.meniscus.report())).containers[a.value.temperature_rise].temperature_C;
      console.log(`       ${a.question}: ${a.value.temperature_rise} at ${T.toFixed(2)} °C → ΔT ${(T - 25).toFixed(1)} °C`);
      await box.locator('.lesson-input').fill((T - 25).toFixed(1));
    } else if (typeof a.value === 'object') {
      const V = equivalence_mL(await page.evaluate(() => window.meniscus.notebook()), lesson.apparatus.containers[0].id);
      const c = (0.1 * V) / 10;
      console.log(`       ${a.question}: end point at ${V?.toFixed(2)} mL → ${c.toFixed(4)} mol/L`);
      await box.locator('.lesson-input').fill(c.toFixed(4));
    } else if (typeof a.value === 'number') {
      // a number read off an instrument (the pH meter's display), typed as the learner reads it
      const m = (await page.evaluate(() => window.meniscus.report())).instruments?.ph_meters ?? {};
      console.log(`       ${a.question}: ${a.value} (meters: ${JSON.stringify(Object.fromEntries(Object.entries(m).map(([k, v]) => [k, v.pH])))})`);
      await box.locator('.lesson-input').fill(String(a.value));
    } else await box.locator(`input[type=radio][value="${a.value}"]`).check();
    await box.locator('.lesson-answer').click();
    await page.waitForTimeout(150);
  }
  if (await page.locator('.lesson-finish').count()) await page.locator('.lesson-finish').click();
}

const lessonState = (page) => page.evaluate(() => window.meniscus.lesson());

async function waitLesson(page, pred, ms) {
  const t0 = Date.now();
  let s = await lessonState(page);
  while (!pred(s) && Date.now() - t0 < ms) {
    await page.waitForTimeout(400);
    s = await lessonState(page);
  }
  return s;
}

/** Visible text that looks like an untranslated locale key ("lesson.step", "hud.button.reset"). */
async function keyLikeText(page) {
  return page.evaluate(() => {
    const out = [];
    const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walk.nextNode(); n; n = walk.nextNode()) {
      const s = n.textContent.trim();
      if (/^[a-z]+(\.[A-Za-z0-9]+)+$/.test(s)) out.push(s);
    }
    const b = window.meniscus.board();
    for (const v of b ? Object.values(b.content) : []) if (typeof v === 'string' && /^[a-z]+(\.[A-Za-z0-9]+)+$/.test(v)) out.push(v);
    return out;
  });
}

export async function everyLessonRunsInTheBrowser({ context, url, artifacts }) {
  for (const id of LESSONS) {
    const t0 = Date.now();
    const { page } = await openLab(context, url, `?lesson=${id}&replay=8&lang=en`);
    const first = await lessonState(page);
    assert(first && first.lessonId === id && !first.completed, `${id}: the lesson loaded and is in progress`);
    assert((await page.textContent('.lesson-panel')).length > 20, `${id}: the side panel shows the lesson`);
    const done = await waitLesson(page, (x) => x.steps.every((st) => st.done), 120_000);
    assert(done.steps.every((st) => st.done), `${id}: every step done in the browser (${JSON.stringify(done.steps)})`);
    // answer at the script's end, as the headless play-through does (a burette may still be running)
    const until = FILES[id].script?.until_s ?? 0;
    for (const t0 = Date.now(); (await page.evaluate(() => window.meniscus.report().time_s)) < until && Date.now() - t0 < 60_000; ) await page.waitForTimeout(300);
    await answerInPanel(page, FILES[id]);
    const s = await waitLesson(page, (x) => x.completed && x.finished, 5_000);
    await page.screenshot({ path: join(artifacts, `lesson-${id}.png`) });
    const nb = await page.evaluate(() => window.meniscus.notebook());
    console.log(`     ${id}: ${s.steps.filter((x) => x.done).length}/${s.steps.length} steps, score ${s.score.raw}/${s.score.max}, ${s.status}, ${nb.length} notebook entries (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
    assert(s.completed, `${id}: completed in the browser (steps ${JSON.stringify(s.steps)})`);
    assert(s.status === 'passed', `${id}: passed with the script's answers (${s.status})`);
    await page.close();
  }
}

export async function titrationNotebookAndCurve({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?lesson=acid-base-titration&replay=8&lang=en');
  const s = await waitLesson(page, (x) => x.steps.every((st) => st.done), 120_000);
  assert(s.steps.every((st) => st.done), 'titration steps done');
  const nb = await page.evaluate(() => window.meniscus.notebook());
  const drops = nb.filter((e) => e.kind === 'drop').length;
  const pH = nb.filter((e) => e.kind === 'pH' && e.container === 'flask');
  const added = pH.at(-1)?.added_mL ?? 0;
  console.log(`     notebook: ${drops} indicator drops, ${pH.length} pH readings of the flask over ${added} mL from the burette (pH ${pH[0]?.pH} → ${pH.at(-1)?.pH})`);
  assert(drops >= 1 && pH.length >= 10 && added > 5, 'the notebook logged the indicator drops and pH readings as the burette ran');
  assert(pH[0].pH > 11 && pH.at(-1).pH < 8.2, 'the pH readings go from basic to past the end point');
  const file = join(artifacts, 'lesson-titration-panel.png');
  await page.locator('.notebook-curve').scrollIntoViewIfNeeded();
  await page.waitForTimeout(200);
  await page.screenshot({ path: file });
  // the live titration curve: the canvas, on screen, holds drawn lines (not blank)
  const box = await page.locator('.notebook-curve').boundingBox();
  assert(box && box.y >= 0 && box.y + box.height <= 640, `the curve is on screen (${JSON.stringify(box)})`);
  const png = readPng(file);
  let dark = 0;
  let line = 0;
  for (let y = Math.round(box.y) + 4; y < box.y + box.height - 4; y += 2) for (let x = Math.round(box.x) + 4; x < box.x + box.width - 4; x += 2) {
      const c = png.mean(x, y, 0);
      if (Math.min(...c) < 180) dark++;
      if (c[0] > c[1] + 60) line++;
    }
  console.log(`     curve: ${dark} drawn samples in the plot, ${line} of them the curve's colour`);
  assert(dark > 100 && line > 20, 'the titration curve is drawn');
  const csv = await page.evaluate(() => document.querySelector('.notebook-export-csv')?.textContent);
  assert(csv && csv.length > 0, 'CSV export offered');
}

export async function precipitateShowsTurbid({ context, url, artifacts }) {
  const probe = async (page, file) => {
    const r = (await report(page)).containers.salt;
    await page.waitForTimeout(300);
    const p = await page.evaluate(([h]) => window.meniscus.clientPoint('salt', h), [(r.level_mm / 1000) * 0.5]);
    await page.screenshot({ path: file });
    return { px: readPng(file).mean(p.x, p.y, 2), r };
  };
  // the clear salt solution (no replay: nothing has happened yet), then after the silver nitrate
  const clear = (await openLab(context, url, '?lesson=precipitation&lang=en')).page;
  await clear.waitForTimeout(500);
  const a = await probe(clear, join(artifacts, 'precipitate-before.png'));
  await clear.close();
  const { page } = await openLab(context, url, '?lesson=precipitation&replay=2&lang=en');
  await waitLesson(page, (x) => x.steps[0]?.done, 60_000);
  await page.waitForTimeout(600);
  const b = await probe(page, join(artifacts, 'precipitate-after.png'));
  const lum = (c) => (c[0] + c[1] + c[2]) / 3;
  console.log(`     salt: turbidity ${a.r.turbidity.toFixed(2)} → ${b.r.turbidity.toFixed(2)}, AgCl ${JSON.stringify(b.r.solids_mg)}; pixels ${a.px.map(Math.round)} → ${b.px.map(Math.round)}`);
  assert(b.r.turbidity > 0.3, 'the report shows turbidity');
  assert(lum(b.px) > lum(a.px) + 25, `the liquid turns cloudy white on screen (${a.px} → ${b.px})`);
}

export async function bothLanguagesRender({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?lesson=acid-base-titration&lang=ja');
  assert((await page.evaluate(() => window.meniscus.language())) === 'ja', 'Japanese from ?lang=ja');
  const ja = await page.textContent('body');
  await page.screenshot({ path: join(artifacts, 'lang-ja.png') });
  assert(/ステップ/.test(ja) && /実験台をリセット/.test(ja), 'the panel and HUD are in Japanese');
  const board = await page.evaluate(() => window.meniscus.board());
  assert(/ステップ/.test(board.content.step), `the VR board is in Japanese (${board.content.step})`);
  assert((await keyLikeText(page)).length === 0, `no missing keys in Japanese: ${await keyLikeText(page)}`);
  await page.selectOption('.language-select', 'en');
  await page.waitForTimeout(300);
  const en = await page.textContent('body');
  await page.screenshot({ path: join(artifacts, 'lang-en.png') });
  assert(/Step 1 of/.test(en) && /Reset bench/.test(en) && !/ステップ/.test(en), 'switched to English at runtime');
  const board2 = await page.evaluate(() => window.meniscus.board());
  assert(/Step/.test(board2.content.step), 'the VR board follows the switch');
  assert((await keyLikeText(page)).length === 0, `no missing keys in English: ${await keyLikeText(page)}`);
  // free bench: the lesson picker links only shipped lessons
  const free = (await openLab(context, url, '?lang=ja&lesson=../../etc')).page;
  assert((await free.evaluate(() => window.meniscus.lesson())) === null, 'an unknown ?lesson is ignored');
  // names on the bench follow the language: hover the phenolphthalein bottle, switch, hover again
  const hoverName = async () => {
    const p = await free.evaluate(() => window.meniscus.clientPoint('dropper-php', 0.03));
    await free.mouse.move(p.x + 40, p.y + 60);
    await free.waitForTimeout(200);
    await free.mouse.move(p.x, p.y);
    await free.waitForTimeout(400);
    return free.textContent('.hud-info');
  };
  const nameJa = await hoverName();
  await free.click('#panel');
  await free.selectOption('.language-select', 'en');
  await free.waitForTimeout(300);
  const nameEn = await hoverName();
  console.log(`     dropper: ${nameJa} → ${nameEn}`);
  assert(/フェノールフタレイン/.test(nameJa) && /Phenolphthalein/.test(nameEn), 'the bottle names follow the language switch');
  await free.screenshot({ path: join(artifacts, 'free-picker-en.png') });
  const links = await free.$$eval('.lesson-picker a', (as) => as.map((a) => a.dataset.lesson));
  assert(links.length === LESSONS.length && LESSONS.every((id) => links.includes(id)), `the picker lists every shipped lesson (${links})`);
}

/** Aims the IWER right controller's ray (−z) at a scene point from 45 cm in front and pulls the trigger. */
async function pointAndPull(page, target) {
  await aimRight(page, target);
  await pressRight(page, 'trigger');
}

async function enterVR(page) {
  await page.click('#enter-vr');
  await page.waitForFunction(() => window.meniscus.xrPresenting(), null, { timeout: 15_000 });
  await page.evaluate(() => {
    const d = window.meniscus.xrDevice;
    d.position.set(0, 1.55, 0.05);
    d.quaternion.set(Math.sin(-0.1), 0, 0, Math.cos(-0.1));
  });
  await page.waitForFunction(() => window.meniscus.xrHands().some((h) => h.handedness === 'right'), null, { timeout: 10_000 });
}

export async function vrBoardPointAndHint({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?lesson=acid-base-titration&xr=emulate&lang=en');
  await enterVR(page);
  const board = await page.evaluate(() => window.meniscus.board());
  assert(board?.points.hint, 'the VR board is in the scene with a hint button');
  const before = await lessonState(page);
  await pointAndPull(page, board.points.hint);
  const after = await lessonState(page);
  const b2 = await page.evaluate(() => window.meniscus.board());
  await page.screenshot({ path: join(artifacts, 'vr-board.png') });
  console.log(`     hints ${JSON.stringify(before.hints)} → ${JSON.stringify(after.hints)}; board hints ${JSON.stringify(b2.content.hints)}`);
  assert((after.hints.indicator ?? 0) === (before.hints.indicator ?? 0) + 1, 'pointing at Hint and pulling the trigger showed a hint');
  assert(b2.content.hints.length === 1, 'the board shows the hint');
}

export async function vrBoardAnswersChoices({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?lesson=btb-household&xr=emulate&replay=8&lang=ja');
  await enterVR(page);
  await waitLesson(page, (x) => x.steps.every((st) => st.done), 60_000);
  await page.waitForTimeout(300);
  for (const a of FILES['btb-household'].script.answers) {
    const board = await page.evaluate(() => window.meniscus.board());
    const id = `choice:${a.question}:${a.value}`;
    await page.screenshot({ path: join(artifacts, `vr-board-${a.question}.png`) });
    assert(board.points[id], `the board offers ${id} (${Object.keys(board.points)})`);
    await pointAndPull(page, board.points[id]);
    const s = await lessonState(page);
    assert(s.answers[a.question]?.correct, `answered ${a.question} by pointing (${JSON.stringify(s.answers)})`);
  }
  const board = await page.evaluate(() => window.meniscus.board());
  await pointAndPull(page, board.points.finish);
  const s = await lessonState(page);
  await page.screenshot({ path: join(artifacts, 'vr-board-done.png') });
  console.log(`     VR: ${s.status}, score ${s.score.raw}/${s.score.max}; board: ${board.content.status}`);
  assert(s.finished && s.status === 'passed', `handed in from VR and passed (${s.status})`);
}

export async function settledPrecipitateAtTheBottom({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?lesson=precipitation&replay=8&lang=en');
  const t0 = Date.now();
  let r = await report(page);
  // wait until most of it has settled: the liquid above clears
  while (!((r.containers.lead.solids_settled_mg?.PbI2 ?? 0) > 10 && r.containers.lead.turbidity < 0.2) && Date.now() - t0 < 90_000) {
    await page.waitForTimeout(500);
    r = await report(page);
  }
  const file = join(artifacts, 'precipitate-settled.png');
  const p = await page.evaluate(() => window.meniscus.clientPoint('lead', 0.0035));
  await page.screenshot({ path: file });
  const m = await page.evaluate(([h]) => window.meniscus.clientPoint('lead', h), [(r.containers.lead.level_mm / 1000) * 0.7]);
  const png = readPng(file);
  const px = png.mean(Math.round(p.x), Math.round(p.y), 1);
  const above = png.mean(Math.round(m.x), Math.round(m.y), 1);
  const yellowness = (c) => (c[0] + c[1]) / 2 - c[2];
  console.log(`     lead tube: PbI2 settled ${JSON.stringify(r.containers.lead.solids_settled_mg)}, turbidity ${r.containers.lead.turbidity.toFixed(2)}; bottom ${px.map(Math.round)}, above ${above.map(Math.round)}`);
  assert((r.containers.lead.solids_settled_mg?.PbI2 ?? 0) > 10 && r.containers.lead.turbidity < 0.2, 'the lead(II) iodide settled and the liquid cleared');
  assert(yellowness(px) > 35, `a yellow layer of PbI2 lies at the bottom (${px})`);
  assert(yellowness(px) > yellowness(above) + 20, `the liquid above is clearer than the layer (${above} vs ${px})`);
}
