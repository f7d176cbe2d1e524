// Faults: a hidden (frozen) tab, WebGL context loss and restore, and the XR session
// ended by the runtime. Each asserts the lab carries on with its state continuous and in place.
import { join } from 'node:path';
import { readPng } from './png.mjs';
import { assert, conserved, openLab, report, waitReport } from './harness.mjs';

const HIDDEN_S = Number(process.env.MENISCUS_HIDDEN_S ?? 12);

const poses = (page) =>
  page.evaluate(() => Object.fromEntries(['beaker-250', 'beaker-100', 'flask', 'rod'].map((id) => [id, window.meniscus.worldPoint(id, 0)])));

function samePlace(a, b, tol = 1e-9) {
  return Object.keys(a).every((id) => Math.hypot(a[id].x - b[id].x, a[id].y - b[id].y, a[id].z - b[id].z) <= tol);
}

/** The tab is frozen (a backgrounded tab: no frames, no timers) for HIDDEN_S and comes back. */
export async function hiddenTabClampsTheStep({ context, url }) {
  const { page, errors } = await openLab(context, url, '?ea&autosave=off');
  await page.waitForTimeout(500);
  const p0 = await poses(page);
  const r0 = await report(page);
  await page.evaluate(() => {
    Object.defineProperty(document, 'visibilityState', { value: 'hidden', configurable: true });
    Object.defineProperty(document, 'hidden', { value: true, configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  // a background tab gets no animation frames: stall the main thread for HIDDEN_S, so the
  // next frame comes HIDDEN_S late (headless Chromium keeps a frozen lifecycle state drawing)
  const t0 = Date.now();
  await page.evaluate((s) => {
    const end = performance.now() + s * 1000;
    while (performance.now() < end);
  }, HIDDEN_S);
  await page.evaluate(() => {
    delete document.visibilityState;
    delete document.hidden;
    document.dispatchEvent(new Event('visibilitychange'));
  });
  const r1 = await report(page);
  await page.waitForTimeout(1500);
  const r2 = await report(page);
  const p2 = await poses(page);
  const frozenFor = (Date.now() - t0) / 1000;
  const dt01 = r1.time_s - r0.time_s;
  const maxFrame = await page.evaluate(() => window.meniscus.stats().frame_ms_max ?? null);
  console.log(`     hidden ${frozenFor.toFixed(0)} s: model time +${dt01.toFixed(3)} s across the gap, +${(r2.time_s - r1.time_s).toFixed(2)} s in the 1.5 s after; drift ${r2.totals.drift_mL.toExponential(1)} mL${maxFrame ? `; longest frame ${maxFrame.toFixed(0)} ms` : ''}`);
  // the model advanced at most one clamped frame (0.1 s) plus the frames around the freeze
  assert(dt01 < 1.0, `the step was clamped: model time moved ${dt01} s while the tab was hidden ${frozenFor} s`);
  assert(r2.time_s > r1.time_s + 0.1, 'the lab runs again after the tab comes back');
  assert(samePlace(p0, p2), 'nothing moved or teleported');
  for (const id of Object.keys(r0.containers)) {
    assert(Math.abs(r2.containers[id].volume_mL - r0.containers[id].volume_mL) < 1e-6, `${id} kept its volume`);
  }
  assert(r2.totals.in_flight_mL < 1e-9 && r2.totals.spilled_mL === r0.totals.spilled_mL, 'nothing exploded out of the glassware');
  const st = await page.evaluate(() => window.meniscusDebug.status());
  assert(!st.failure && st.checks > 0, `?ea held through it (${JSON.stringify(st.failure)})`);
  assert(errors.length === 0, `no console errors: ${errors}`);
}

async function colours(page, file) {
  await page.screenshot({ path: file });
  const png = readPng(file);
  const probe = async (id) => {
    const lv = (await report(page)).containers[id].level_mm / 1000;
    const p = await page.evaluate(([i, h]) => window.meniscus.clientPoint(i, h), [id, lv * 0.5 + 0.002]);
    return png.mean(p.x, p.y, 3).map(Math.round);
  };
  return { blue: await probe('beaker-250'), yellow: await probe('flask') };
}

/** WEBGL_lose_context: the picture goes, a notice shows, the model runs on; restored, the scene comes back. */
export async function webglContextLossAndRestore({ context, url, artifacts }) {
  const { page, errors } = await openLab(context, url, '?ea&autosave=off');
  await page.waitForTimeout(400);
  const before = await colours(page, join(artifacts, 'context-before.png'));
  const r0 = await report(page);
  const p0 = await poses(page);
  await page.evaluate(() => {
    const gl = document.querySelector('#app > canvas').getContext('webgl2');
    window.__lose = gl.getExtension('WEBGL_lose_context');
    window.__lose.loseContext();
  });
  await page.waitForFunction(() => document.querySelector('#app > canvas').getContext('webgl2').isContextLost(), null, { timeout: 5000 });
  await page.waitForTimeout(800);
  const notice = await page.evaluate(() => document.querySelector('[data-notice="context"]')?.textContent ?? null);
  const r1 = await report(page);
  assert(notice, 'a notice says the picture is being restored');
  assert(r1.time_s > r0.time_s + 0.2, `the model kept running while the context was lost (${r0.time_s} → ${r1.time_s})`);
  await page.evaluate(() => window.__lose.restoreContext());
  await page.waitForFunction(() => !document.querySelector('#app > canvas').getContext('webgl2').isContextLost(), null, { timeout: 5000 });
  await page.waitForTimeout(1200);
  const after = await colours(page, join(artifacts, 'context-restored.png'));
  const r2 = await report(page);
  const gone = await page.evaluate(() => document.querySelector('[data-notice="context"]') === null);
  console.log(`     context loss: before ${JSON.stringify(before)}, restored ${JSON.stringify(after)}, model ${r0.time_s.toFixed(1)} → ${r2.time_s.toFixed(1)} s`);
  assert(gone, 'the notice went away');
  assert(after.blue[2] > after.blue[0] + 60, `the blue beaker is drawn again (${after.blue})`);
  assert(after.yellow[0] > after.yellow[2] + 50, `the yellow flask is drawn again (${after.yellow})`);
  assert(samePlace(p0, await poses(page)), 'the lab state is untouched: everything in place');
  for (const id of Object.keys(r0.containers)) assert(Math.abs(r2.containers[id].volume_mL - r0.containers[id].volume_mL) < 1e-6, `${id} kept its volume`);
  assert(conserved(r2, 1e-9), 'totals conserved');
  const st = await page.evaluate(() => window.meniscusDebug.status());
  assert(!st.failure, `?ea held (${JSON.stringify(st.failure)})`);
  assert(errors.length === 0, `no console errors: ${errors}`);
}

const GRAB_H = 0.095 * 0.6;

/** The runtime ends the session (the headset taken off) while a beaker is held: back to desktop, all in place. */
export async function xrSessionEndsUnexpectedly({ context, url }) {
  const { page, errors } = await openLab(context, url, '?xr=emulate&ea&autosave=off');
  const r0 = await report(page);
  await page.click('#enter-vr');
  await page.waitForFunction(() => window.meniscus.xrPresenting(), null, { timeout: 15_000 });
  await page.evaluate(() => {
    const d = window.meniscus.xrDevice;
    d.position.set(0, 1.55, 0.05);
    d.quaternion.set(Math.sin(-0.35), 0, 0, Math.cos(-0.35));
  });
  const g = await page.evaluate((h) => window.meniscus.worldPoint('beaker-250', h), GRAB_H);
  await page.evaluate((p) => window.meniscus.xrDevice.controllers.right.position.set(p.x, p.y, p.z), g);
  await page.waitForTimeout(300);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', 1));
  await page.waitForTimeout(300);
  assert((await page.evaluate(() => window.meniscus.held())) === 'beaker-250', 'the controller holds the beaker');
  await page.evaluate((p) => window.meniscus.xrDevice.controllers.right.position.set(p.x + 0.05, p.y + 0.1, p.z), g);
  await page.waitForTimeout(400);
  // the headset is taken off (visibility hidden), then the runtime ends the session
  await page.evaluate(async () => {
    const d = window.meniscus.xrDevice;
    d.updateVisibilityState('hidden');
    await new Promise((r) => setTimeout(r, 300));
    await d.activeSession.end();
  });
  await page.waitForFunction(() => !window.meniscus.xrPresenting(), null, { timeout: 5000 });
  await page.waitForTimeout(600);
  const held = await page.evaluate(() => window.meniscus.held());
  const b = await page.evaluate(() => window.meniscus.worldPoint('beaker-250', 0));
  const r1 = await waitReport(page, (r) => r.totals.in_flight_mL < 1e-9, 5000);
  const canvasVisible = await page.evaluate(() => {
    const c = document.querySelector('#app > canvas');
    const r = c.getBoundingClientRect();
    return { w: r.width, h: r.height, inPage: document.body.contains(c), parent: c.parentElement?.id ?? c.parentElement?.className };
  });
  console.log(`     canvas after: ${JSON.stringify(canvasVisible)}`);
  console.log(`     XR ended by the runtime: held ${held}, beaker-250 at y ${(b.y - 0.9).toFixed(4)} m above the bench, tilt ${r1.containers['beaker-250'].tilt_deg.toFixed(1)}°`);
  assert(held === null, 'nothing is left held');
  assert(Math.abs(b.y - 0.9) < 1e-6 && r1.containers['beaker-250'].tilt_deg < 1e-6, 'the beaker was set down upright on the bench');
  assert(canvasVisible.w > 100 && canvasVisible.h > 100 && canvasVisible.inPage, 'the canvas is back in the page at full size');
  assert(Math.abs(r1.totals.in_containers_mL - r0.totals.in_containers_mL) < 1e-6, 'no liquid lost');
  // desktop input works again: the mouse picks the beaker up
  const grab = await page.evaluate((h) => window.meniscus.clientPoint('beaker-250', h), GRAB_H - 0.01);
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  const heldByMouse = await page.evaluate(() => window.meniscus.held());
  await page.mouse.up();
  assert(heldByMouse === 'beaker-250', `the mouse takes over (held ${heldByMouse})`);
  const st = await page.evaluate(() => window.meniscusDebug.status());
  assert(!st.failure, `?ea held (${JSON.stringify(st.failure)})`);
  assert(errors.length === 0, `no console errors: ${errors}`);
}
