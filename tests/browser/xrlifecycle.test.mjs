// The XR session's lifecycle and hand input in the emulated Quest 3 (IWER): the
// headset's visibility going 'hidden' and back, the page hidden (visibilitychange), the session
// ending and a session granted by navigation (`sessiongranted`, as a browser sends it when a VR
// page leads to another) each keep the lab: every glass's volume (against the report before),
// the lesson's step, and what was held is set down upright, not left pouring. And a hand's pinch
// (IWER hand input, no controller) picks a glass up, a turn of the wrist pours from it, and
// letting go sets it down upright.
import { assert, openLab, report } from './harness.mjs';
import { enterVR, frames } from './xr.mjs';

/** the liquid in each glass and on its inner wall (a held glass that sloshes wets its wall: docs/model.md "The inner film") */
const volumes = (r) => Object.fromEntries(Object.entries(r.containers).map(([id, c]) => [id, c.volume_mL + (c.inner_film_mL ?? 0)]));
const tiltOf = (r, id) => r.containers[id].tilt_deg ?? 0;

/** the right controller's grip onto a scene point and squeeze: holds `id` */
async function grab(page, id) {
  const gp = (await page.evaluate(() => window.meniscus.xrPresence())).grabPoints.find((g) => g.id === id);
  await page.evaluate((p) => window.meniscus.xrDevice.controllers.right.position.set(p.x, p.y, p.z), gp);
  for (let i = 0; i < 2; i++) {
    await frames(page, 2);
    const g = (await page.evaluate(() => window.meniscus.xrHands())).find((h) => h.handedness === 'right').reach;
    await page.evaluate(([p, q]) => {
      const c = window.meniscus.xrDevice.controllers.right.position;
      c.set(c.x + p.x - q.x, c.y + p.y - q.y, c.z + p.z - q.z);
    }, [gp, g]);
  }
  await frames(page, 2);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', 1));
  await frames(page, 3);
  assert((await page.evaluate(() => window.meniscus.held())) === id, `the grip holds ${id}`);
  // lift it 5 cm and tilt it a little (not yet pouring)
  await page.evaluate(() => {
    const c = window.meniscus.xrDevice.controllers.right;
    c.position.set(c.position.x, c.position.y + 0.05, c.position.z);
    c.quaternion.set(0, 0, Math.sin(-0.15), Math.cos(-0.15));
  });
  await frames(page, 3);
}

/** The lab kept: volumes as before (nothing poured while held), nothing held, `id` upright, the lesson's step. */
async function kept(page, before, stepBefore, id, what) {
  await frames(page, 4);
  const r = await report(page);
  const v = volumes(r);
  for (const [k, mL] of Object.entries(volumes(before))) assert(Math.abs(v[k] - mL) < 0.05, `${what}: ${k} keeps ${mL.toFixed(2)} mL (${v[k].toFixed(2)})`);
  assert((await page.evaluate(() => window.meniscus.held())) === null, `${what}: nothing is held`);
  assert(tiltOf(r, id) < 2, `${what}: ${id} set down upright (${tiltOf(r, id)}°)`);
  const st = await page.evaluate(() => window.meniscus.lesson());
  assert(st.stepIndex === stepBefore, `${what}: the lesson's step kept (${st.stepIndex})`);
  // the controller back to rest for the next grab
  await page.evaluate(() => {
    const c = window.meniscus.xrDevice.controllers.right;
    c.updateButtonValue('squeeze', 0);
    c.quaternion.set(0, 0, 0, 1);
  });
  await frames(page, 2);
  console.log(`     ${what}: kept (${Object.entries(v).map(([k, x]) => `${k} ${x.toFixed(2)}`).join(', ')}; step ${st.stepIndex})`);
}

export async function vrLifecycleKeepsTheLab({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=colour-mixing&xr=emulate&lang=en');
  await enterVR(page);
  const r0 = await report(page);
  const glass = Object.keys(r0.containers).find((k) => r0.containers[k].volume_mL > 10);
  assert(glass, 'a glass with liquid in it');
  const step = (await page.evaluate(() => window.meniscus.lesson())).stepIndex;
  // the headset's visibility: hidden (the system menu) and back
  await grab(page, glass);
  let before = await report(page);
  await page.evaluate(() => window.meniscus.xrDevice.updateVisibilityState('hidden'));
  await page.waitForTimeout(600);
  await page.evaluate(() => window.meniscus.xrDevice.updateVisibilityState('visible'));
  await kept(page, before, step, glass, 'XR visibility hidden → visible');
  // the page hidden (another tab) and shown again
  await grab(page, glass);
  before = await report(page);
  await page.evaluate(() => {
    Object.defineProperty(document, 'visibilityState', { value: 'hidden', configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  await page.waitForTimeout(300);
  await page.evaluate(() => {
    Object.defineProperty(document, 'visibilityState', { value: 'visible', configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  await kept(page, before, step, glass, 'page hidden → visible');
  // the session ended while holding
  await grab(page, glass);
  before = await report(page);
  await page.evaluate(() => window.meniscus.xrDevice.activeSession?.end());
  await page.waitForFunction(() => !window.meniscus.xrPresenting(), null, { timeout: 15_000 });
  await kept(page, before, step, glass, 'session ended');
  // a session granted by navigation starts at once, on the same lab
  before = await report(page);
  await page.evaluate(() => navigator.xr.dispatchEvent(new Event('sessiongranted')));
  await page.waitForFunction(() => window.meniscus.xrPresenting(), null, { timeout: 15_000 });
  await kept(page, before, step, glass, 'sessiongranted');
  assert(errors.length === 0, `no console errors (${errors.join(' | ')})`);
}

export async function vrHandPinchGrabsAndPours({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=colour-mixing&xr=emulate&lang=en');
  await enterVR(page);
  await page.evaluate(() => {
    window.meniscus.xrDevice.primaryInputMode = 'hand';
  });
  await page.waitForFunction(() => window.meniscus.xrHands().some((h) => h.handedness === 'right'), null, { timeout: 10_000 });
  const r0 = await report(page);
  const glass = Object.keys(r0.containers).sort((a, b) => r0.containers[b].volume_mL - r0.containers[a].volume_mL)[0];
  const hand = (p) => page.evaluate((q) => window.meniscus.xrDevice.hands.right.position.set(q.x, q.y, q.z), p);
  const pinch = (v) => page.evaluate((x) => window.meniscus.xrDevice.hands.right.updatePinchValue(x), v);
  // the pinch point's offset from the hand's origin, measured away from the bench
  await page.evaluate(() => window.meniscus.xrDevice.hands.right.quaternion.set(0, 0, 0, 1));
  const away = { x: 0.3, y: 1.75, z: 0.3 };
  await hand(away);
  await pinch(1);
  await frames(page, 4);
  const rh = (await page.evaluate(() => window.meniscus.xrHands())).find((h) => h.handedness === 'right');
  const off = { x: rh.reach.x - away.x, y: rh.reach.y - away.y, z: rh.reach.z - away.z };
  await pinch(0);
  await frames(page, 4);
  const gp = (await page.evaluate(() => window.meniscus.xrPresence())).grabPoints.find((g) => g.id === glass);
  await hand({ x: gp.x - off.x, y: gp.y - off.y, z: gp.z - off.z });
  await frames(page);
  await pinch(1);
  await frames(page, 4);
  assert((await page.evaluate(() => window.meniscus.held())) === glass, `the pinch picked up ${glass} (held ${await page.evaluate(() => window.meniscus.held())})`);
  // lift it and turn the wrist 110° to pour over the bench
  await hand({ x: gp.x - off.x, y: gp.y - off.y + 0.12, z: gp.z - off.z });
  await page.evaluate((a) => window.meniscus.xrDevice.hands.right.quaternion.set(0, 0, Math.sin(a / 2), Math.cos(a / 2)), (-110 * Math.PI) / 180);
  const t0 = Date.now();
  let r = await report(page);
  while (r.containers[glass].volume_mL > r0.containers[glass].volume_mL - 5 && Date.now() - t0 < 60_000) {
    await page.waitForTimeout(500);
    r = await report(page);
  }
  const tiltHeld = tiltOf(r, glass);
  console.log(`     ${glass}: ${r0.containers[glass].volume_mL.toFixed(1)} → ${r.containers[glass].volume_mL.toFixed(1)} mL at ${tiltHeld.toFixed(0)}°`);
  assert(tiltHeld > 60, `the turned wrist tilts it (${tiltHeld}°)`);
  assert(r.containers[glass].volume_mL < r0.containers[glass].volume_mL - 5, 'it pours');
  await pinch(0);
  await frames(page, 4);
  const r2 = await report(page);
  assert((await page.evaluate(() => window.meniscus.held())) === null && tiltOf(r2, glass) < 2, `let go, set down upright (${tiltOf(r2, glass)}°)`);
  assert(Math.abs(r2.totals.drift_mL) < 0.05, `volume conserved (drift ${r2.totals.drift_mL} mL)`);
  assert(errors.length === 0, `no console errors (${errors.join(' | ')})`);
}
