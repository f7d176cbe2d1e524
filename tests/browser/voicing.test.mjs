// Self-voicing in the emulated headset (IWER): the page's speechSynthesis is replaced by a
// recorder before the app loads (the boundary the lab speaks through), and the tests read what
// was said, in which language: the lab says it is on as the session starts, A says what the
// ray points at and what can be done with it, B says it again, a pour is said as it starts and
// when it ends, and a lesson's checks are said in Japanese when the lesson is in Japanese.
// And the captions of sounds: the running tap captioned on the strip in front of the eyes.
import { join } from 'node:path';
import { assert, openLab, report, waitReport } from './harness.mjs';
import { aimRight, carryRight, enterVR, frames, pressRight, turnRight, untiltRight } from './xr.mjs';

const GRAB_H = 0.095 * 0.6;

/** Runs in the page before its scripts: speech goes into window.__spoken. */
function recordSpeech() {
  window.__spoken = [];
  const engine = {
    speaking: false,
    pending: false,
    paused: false,
    speak(u) {
      window.__spoken.push({ text: u.text, lang: u.lang, rate: u.rate, volume: u.volume });
      setTimeout(() => u.onend?.(new Event('end')), 20);
    },
    cancel() {},
    pause() {},
    resume() {},
    getVoices: () => [],
    addEventListener() {},
    removeEventListener() {},
  };
  Object.defineProperty(window, 'speechSynthesis', { value: engine, configurable: true });
}

/** The lab with self-voicing on (as the preferences save it) and speech recorded. */
async function openVoiced(context, url, query) {
  const { page, errors } = await openLab(context, url, query);
  await page.evaluate(() => {
    const k = 'meniscus.preferences';
    localStorage.setItem(k, JSON.stringify({ ...JSON.parse(localStorage.getItem(k) ?? '{}'), selfVoicing: true, speechRate: 1.2 }));
  });
  await page.addInitScript(recordSpeech);
  await page.reload();
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  return { page, errors };
}

const spoken = (page) => page.evaluate(() => window.__spoken);

/** Leaves the preference as the other tests expect it (the browser profile is shared). */
const voicingOff = (page) =>
  page.evaluate(() => {
    const k = 'meniscus.preferences';
    localStorage.setItem(k, JSON.stringify({ ...JSON.parse(localStorage.getItem(k) ?? '{}'), selfVoicing: false, speechRate: 1 }));
  });

async function waitSaid(page, re, ms, what) {
  const t0 = Date.now();
  for (;;) {
    const s = await spoken(page);
    const hit = s.find((u) => re.test(u.text));
    if (hit) return hit;
    if (Date.now() - t0 > ms) throw new Error(`${what}: not said within ${ms} ms; said: ${JSON.stringify(s.map((u) => u.text))}`);
    await page.waitForTimeout(200);
  }
}

export async function vrSelfVoicingDescribesRepeatsAndSaysThePour({ context, url }) {
  const { page, errors } = await openVoiced(context, url, '?xr=emulate&lang=en');
  try {
    assert((await spoken(page)).length === 0, 'nothing is said before the session starts');
    const lift = await enterVR(page);
    await waitSaid(page, /Self-voicing is on/, 5000, 'the lab says self-voicing is on');
    // A, with the ray on the 250 mL beaker: what it is, what it holds, what can be done with it
    const at = await page.evaluate(() => window.meniscus.worldPoint('beaker-250', 0.04));
    await aimRight(page, at, lift);
    await pressRight(page, 'a-button');
    const said = await waitSaid(page, /^Beaker 250 mL/, 5000, 'A says what the ray points at');
    console.log(`     A: "${said.text}" (${said.lang}, rate ${said.rate}, volume ${said.volume})`);
    assert(/mL/.test(said.text) && /squeeze to lift it; turn your wrist to pour/.test(said.text), `the object, its contents and what to do with it (${said.text})`);
    assert(said.lang === 'en-GB' && Math.abs(said.rate - 1.2) < 1e-6 && said.volume > 0, `in English at the learner's rate (${JSON.stringify(said)})`);
    // B: again
    const n = (await spoken(page)).filter((u) => u.text === said.text).length;
    await pressRight(page, 'b-button');
    await page.waitForFunction(([t, k]) => window.__spoken.filter((u) => u.text === t).length > k, [said.text, n], { timeout: 5000 });
    // a pour into the 100 mL beaker, by the wrist: said as it starts and when it ends
    const before = await report(page);
    const g = await page.evaluate((h) => window.meniscus.worldPoint('beaker-250', h), GRAB_H);
    await page.evaluate(([p, l]) => {
      const c = window.meniscus.xrDevice.controllers.right;
      c.position.set(p.x, p.y - l, p.z);
      c.quaternion.set(0, 0, 0, 1);
    }, [g, lift]);
    await frames(page);
    await page.waitForTimeout(300);
    await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', 1));
    await page.waitForTimeout(300);
    assert((await page.evaluate(() => window.meniscus.held())) === 'beaker-250', 'the right controller grabbed the 250 mL beaker');
    const b = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
    const over = { x: b.x - 0.068, y: b.y + 0.12 + GRAB_H, z: b.z };
    await carryRight(page, g, over, lift);
    const target = before.containers['beaker-100'].volume_mL + 8;
    let angle = 0;
    // tip until it runs, then hold it there until 8 mL have arrived
    for (let i = 0, v = 0; i < 60 && (v = (await report(page)).containers['beaker-100'].volume_mL) < target; i++) {
      if (angle > -1.9 && v < before.containers['beaker-100'].volume_mL + 1) await turnRight(page, (angle -= 0.09));
      await page.waitForTimeout(150);
    }
    await waitSaid(page, /^pouring into Beaker 100 mL/, 5000, 'the pour is said as it starts');
    await untiltRight(page, angle);
    await waitReport(page, (r) => r.totals.in_flight_mL < 0.05, 5000);
    const end = await waitSaid(page, /poured [\d.]+ mL into Beaker 100 mL/, 8000, 'the pour is said when it ends');
    console.log(`     pour: "${end.text}"`);
    await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', 0));
    assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
  } finally {
    await voicingOff(page);
    await page.close();
  }
}

export async function vrSelfVoicingSaysALessonsChecksInJapanese({ context, url }) {
  const { page } = await openVoiced(context, url, '?lesson=colour-mixing&xr=emulate&replay=8&lang=ja');
  try {
    await enterVR(page);
    const on = await waitSaid(page, /読み上げがオン/, 5000, 'the lab says self-voicing is on, in Japanese');
    // the lesson's script plays at 8×: whichever steps pass once the session runs are said
    const step = await waitSaid(page, /ステップ \d が終わりました/, 60_000, 'a check is said as it passes');
    console.log(`     "${step.text}" (${step.lang})`);
    assert(on.lang === 'ja-JP' && step.lang === 'ja-JP', `spoken as Japanese (${on.lang}, ${step.lang})`);
    assert(/次は|問題に答えましょう/.test(step.text), `and what comes next (${step.text})`);
  } finally {
    await voicingOff(page);
    await page.close();
  }
}

export async function vrCaptionsSayTheRunningTap({ context, url, artifacts }) {
  const { page, errors } = await openLab(context, url, '?xr=emulate&lang=en');
  const captions = () => page.evaluate(() => window.meniscusAccess.captions());
  const panel = () => page.evaluate(() => window.meniscusAccess.vrPanel());
  try {
    // the tap turned on by its key before the session (in VR the keys are not the desktop's)
    await page.keyboard.press('t');
    await page.waitForTimeout(500);
    assert(!(await captions()).visible, 'no captions outside VR');
    const lift = await enterVR(page);
    const t0 = Date.now();
    let c = await captions();
    while (!/tap running/.test(c.text) && Date.now() - t0 < 8000) {
      await page.waitForTimeout(200);
      c = await captions();
    }
    console.log(`     captions: "${c.text}" (shown ${c.visible})`);
    assert(c.visible && /\[tap running\]/.test(c.text), `the running tap is captioned (${JSON.stringify(c)})`);
    await page.screenshot({ path: join(artifacts, 'vr-captions.png') });
    // Captions off on the VR panel: the strip goes, though the tap still runs
    await aimRight(page, (await panel()).points.open, lift);
    await pressRight(page, 'trigger');
    const off = (await panel()).points['toggle:captions'];
    assert(off, 'the VR panel has the captions toggle');
    await aimRight(page, off, lift);
    await pressRight(page, 'trigger');
    await page.waitForTimeout(300);
    const after = await captions();
    assert(!after.visible, `captions off: the strip is hidden (${JSON.stringify(after)})`);
    assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
  } finally {
    await page.evaluate(() => {
      const k = 'meniscus.preferences';
      localStorage.setItem(k, JSON.stringify({ ...JSON.parse(localStorage.getItem(k) ?? '{}'), captions: true }));
    });
    await page.close();
  }
}
