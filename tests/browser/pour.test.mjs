// Pouring from the 250 mL beaker into the 100 mL beaker, with the mouse and with the
// emulated Quest 3 (IWER), asserted through window.meniscus.report().
import { join } from 'node:path';
import { assert, conserved, openLab, report, waitReport } from './harness.mjs';
import { carryRight, turnRight, untiltRight } from './xr.mjs';

/** Applies `step()` (a little more tilt) until the small beaker starts gaining, then waits for `target` mL. */
async function pourUntil(page, target, step, maxSteps) {
  let r = await report(page);
  const start = r.containers['beaker-100'].volume_mL;
  for (let i = 0; i < maxSteps && r.containers['beaker-100'].volume_mL < start + 0.5 && r.totals.in_flight_mL < 2; i++) {
    await step();
    await page.waitForTimeout(150);
    r = await report(page);
  }
  return waitReport(page, (x) => x.containers['beaker-100'].volume_mL >= target, 15_000);
}

const GRAB_H = 0.095 * 0.6; // beaker-250 grab point above its base, m (lab.ts: 0.6 × height)

export async function mousePour({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  const before = await report(page);
  const grab = await page.evaluate((h) => window.meniscus.clientPoint('beaker-250', h), GRAB_H - 0.01);
  const tgt = before.containers['beaker-100'];
  assert(tgt, 'beaker-100 exists');
  const b100 = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  // the pivot goes 7 cm left of the small beaker, at the lift height (0.12 m + grab height)
  const to = await page.evaluate(([x, z, h]) => window.meniscus.clientOf(x - 0.068, 0.12 + h, z), [b100.x, b100.z + 0.5, GRAB_H]);
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  assert((await page.evaluate(() => window.meniscus.held())) === 'beaker-250', 'the mouse picked up the 250 mL beaker');
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(grab.x + ((to.x - grab.x) * i) / 10, grab.y + ((to.y - grab.y) * i) / 10);
    await page.waitForTimeout(30);
  }
  await page.waitForTimeout(400);
  // tilt step by step until liquid flows, hold until 15 mL arrived, then tilt back
  const mid = await pourUntil(page, tgt.volume_mL + 15, () => page.mouse.wheel(0, 50), 14);
  await page.screenshot({ path: join(artifacts, 'mouse-pour.png') });
  for (let i = 0; i < 20; i++) {
    await page.mouse.wheel(0, -100);
    await page.waitForTimeout(30);
  }
  await page.waitForTimeout(800);
  await page.mouse.up();
  const after = await waitReport(page, (r) => r.totals.in_flight_mL < 0.05, 5_000);
  const gained = after.containers['beaker-100'].volume_mL - tgt.volume_mL;
  const lost = before.containers['beaker-250'].volume_mL - after.containers['beaker-250'].volume_mL;
  console.log(`     mouse pour: 250 mL beaker −${lost.toFixed(1)} mL, 100 mL beaker +${gained.toFixed(1)} mL, spilled ${after.totals.spilled_mL.toFixed(2)} mL, drift ${after.totals.drift_mL.toExponential(1)} mL`);
  assert(mid.containers['beaker-100'].volume_mL > tgt.volume_mL + 15, `the small beaker gained > 15 mL (got ${gained.toFixed(1)})`);
  assert(lost > gained - 0.01, 'what arrived left the big beaker');
  assert(conserved(after), `totals conserved (drift ${after.totals.drift_mL} mL)`);
}

export async function vrPour({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?xr=emulate');
  const before = await report(page);
  await page.click('#enter-vr');
  await page.waitForFunction(() => window.meniscus.xrPresenting(), null, { timeout: 15_000 });
  // stand at the bench and look down at it (pitch −40°)
  await page.evaluate(() => {
    const d = window.meniscus.xrDevice;
    d.position.set(0, 1.55, 0.05);
    d.quaternion.set(Math.sin(-0.35), 0, 0, Math.cos(-0.35));
  });
  // the controllers connect within a few XR frames (slower on a loaded CPU renderer)
  await page.waitForFunction(() => window.meniscus.xrHands().some((h) => h.handedness === 'right'), null, { timeout: 10_000 }).catch(() => undefined);
  const hands = await page.evaluate(() => window.meniscus.xrHands());
  assert(hands.some((h) => h.handedness === 'right'), `a right controller connected (${JSON.stringify(hands)})`);
  const g = await page.evaluate((h) => window.meniscus.worldPoint('beaker-250', h), GRAB_H);
  await page.evaluate((p) => window.meniscus.xrDevice.controllers.right.position.set(p.x, p.y, p.z), g);
  await page.waitForTimeout(300);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', 1));
  await page.waitForTimeout(300);
  assert((await page.evaluate(() => window.meniscus.held())) === 'beaker-250', 'the right controller grabbed the 250 mL beaker');
  const b = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  const over = { x: b.x - 0.068, y: b.y + 0.12 + GRAB_H, z: b.z };
  await carryRight(page, g, over);
  // turn the wrist step by step: about −z, so the beaker's top (and its spout, local +x)
  // tips toward +x; hold while 15 mL arrive, then turn back
  let angle = 0;
  const mid = await pourUntil(page, before.containers['beaker-100'].volume_mL + 15, () => turnRight(page, (angle -= 0.09)), 22);
  await page.screenshot({ path: join(artifacts, 'vr-pour.png') });
  await untiltRight(page, angle);
  await page.waitForTimeout(800);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', 0));
  const after = await waitReport(page, (r) => r.totals.in_flight_mL < 0.05, 5_000);
  const gained = after.containers['beaker-100'].volume_mL - before.containers['beaker-100'].volume_mL;
  console.log(`     VR pour: 100 mL beaker +${gained.toFixed(1)} mL, spilled ${after.totals.spilled_mL.toFixed(2)} mL, drift ${after.totals.drift_mL.toExponential(1)} mL`);
  assert(after.containers['beaker-250'].volume_mL < before.containers['beaker-250'].volume_mL - gained + 0.01, 'what arrived left the 250 mL beaker');
  assert(mid.containers['beaker-100'].volume_mL > before.containers['beaker-100'].volume_mL + 15, `the small beaker gained > 15 mL in VR (got ${gained.toFixed(1)})`);
  assert(conserved(after), `totals conserved (drift ${after.totals.drift_mL} mL)`);
}

export async function vrHandPinchGrabs({ context, url }) {
  const { page } = await openLab(context, url, '?xr=emulate');
  await page.evaluate(() => {
    window.meniscus.xrDevice.primaryInputMode = 'hand';
  });
  await page.click('#enter-vr');
  await page.waitForFunction(() => window.meniscus.xrPresenting(), null, { timeout: 15_000 });
  const g = await page.evaluate((h) => window.meniscus.worldPoint('beaker-250', h), GRAB_H);
  await page.evaluate((p) => window.meniscus.xrDevice.hands.right.position.set(p.x, p.y, p.z), g);
  await page.waitForTimeout(400);
  // the pinch point sits a few cm from the wrist: move the hand so that it lands on the beaker
  const hand = await page.evaluate(() => window.meniscus.xrHands().find((h) => h.handedness === 'right'));
  assert(hand, `a right hand connected (${JSON.stringify(await page.evaluate(() => window.meniscus.xrHands()))})`);
  await page.evaluate(() => window.meniscus.xrDevice.hands.right.updatePinchValue(1));
  await page.waitForTimeout(600);
  const held = await page.evaluate(() => window.meniscus.held());
  console.log(`     hand pinch: holds ${held}`);
  assert(held === 'beaker-250', `a pinch grabs the 250 mL beaker (holds ${held})`);
  await page.evaluate(() => window.meniscus.xrDevice.hands.right.updatePinchValue(0));
  await page.waitForTimeout(600);
  assert((await page.evaluate(() => window.meniscus.held())) === null, 'opening the pinch lets go');
}
