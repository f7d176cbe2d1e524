// VR presence in the emulated Quest 3 (IWER): controller and hand models from the
// vendored profiles, the ray's reticle, haptic pulses, snap turn and recentring, and seated
// mode with everything on the bench in reach.
import { assert, openLab } from './harness.mjs';
import { enterVR } from './xr.mjs';

const GRAB_H = 0.095 * 0.6;

const presence = (page) => page.evaluate(() => window.meniscus.xrPresence());

/** IWER keeps the last pulse on each actuator behind a symbol: read it without patching anything. */
const lastPulse = (page, hand) =>
  page.evaluate((h) => {
    const c = window.meniscus.xrDevice.controllers[h];
    const src = c.inputSource ?? Object.getOwnPropertySymbols(c).map((s) => c[s]).find((v) => v?.inputSource)?.inputSource;
    const a = src?.gamepad?.hapticActuators?.[0];
    if (!a) return null;
    for (const s of Object.getOwnPropertySymbols(a)) if (a[s] && 'lastPulse' in a[s]) return a[s].lastPulse;
    return null;
  }, hand);

export async function vrControllerAndHandModelsLoad({ context, url }) {
  const { page, errors } = await openLab(context, url, '?xr=emulate');
  await enterVR(page);
  await page.waitForFunction(() => window.meniscus.xrPresence().models.controllers >= 2, null, { timeout: 20_000 }).catch(() => undefined);
  let p = await presence(page);
  assert(p.models.controllers >= 2, `both controller models loaded (${JSON.stringify(p.models)})`);
  // the right controller points at the 250 mL beaker from 40 cm: the reticle shows
  const g = await page.evaluate((h) => window.meniscus.worldPoint('beaker-250', h), GRAB_H);
  await page.evaluate((t) => {
    const c = window.meniscus.xrDevice.controllers.right;
    c.position.set(t.x, t.y + 0.25, t.z + 0.3);
    // look down at it: the ray is −z of the controller, pitched down by atan(0.25/0.3)
    const a = -Math.atan2(0.25, 0.3) / 2;
    c.quaternion.set(Math.sin(a), 0, 0, Math.cos(a));
  }, g);
  await page.waitForTimeout(500);
  p = await presence(page);
  assert(p.reticles >= 1, `the ray's reticle is shown (${p.reticles})`);
  // hands: the hand models load from the vendored generic-hand profile
  await page.evaluate(() => {
    window.meniscus.xrDevice.primaryInputMode = 'hand';
  });
  await page.waitForFunction(() => window.meniscus.xrPresence().models.hands >= 1, null, { timeout: 20_000 }).catch(() => undefined);
  p = await presence(page);
  console.log(`     models ${JSON.stringify(p.models)}, reticles ${p.reticles}`);
  assert(p.models.hands >= 1, `hand models loaded (${JSON.stringify(p.models)})`);
  assert(errors.length === 0, `no console errors (${errors.join(' | ')})`);
}

export async function vrHapticPulsesOnGrabSetDownAndDrop({ context, url }) {
  const { page } = await openLab(context, url, '?xr=emulate');
  await enterVR(page);
  const g = await page.evaluate((h) => window.meniscus.worldPoint('beaker-250', h), GRAB_H);
  await page.evaluate((p) => window.meniscus.xrDevice.controllers.right.position.set(p.x, p.y, p.z), g);
  await page.waitForTimeout(300);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', 1));
  await page.waitForTimeout(300);
  assert((await page.evaluate(() => window.meniscus.held())) === 'beaker-250', 'grabbed the beaker');
  const onGrab = await lastPulse(page, 'right');
  assert(onGrab && onGrab.value > 0 && onGrab.duration > 0, `the controller's actuator got a pulse on grab (${JSON.stringify(onGrab)})`);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', 0));
  await page.waitForTimeout(300);
  const onSet = await lastPulse(page, 'right');
  assert(onSet && onSet.startTime > onGrab.startTime, 'another pulse on set-down');
  // a dropper: grab it, pull the trigger twice: a pulse per drop
  const d = (await presence(page)).grabPoints.find((x) => x.id.startsWith('dropper'));
  assert(d, 'a dropper on the bench');
  await page.evaluate((p) => window.meniscus.xrDevice.controllers.right.position.set(p.x, p.y, p.z), d);
  await page.waitForTimeout(300);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', 1));
  await page.waitForTimeout(300);
  for (let i = 0; i < 2; i++) {
    await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('trigger', 1));
    await page.waitForTimeout(200);
    await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateButtonValue('trigger', 0));
    await page.waitForTimeout(200);
  }
  const p = await presence(page);
  console.log(`     pulses ${JSON.stringify(p.pulses)}, last ${JSON.stringify(await lastPulse(page, 'right'))}`);
  assert(p.pulses.grab >= 2 && p.pulses.setDown >= 1 && p.pulses.drop >= 2, `pulses on grab, set-down and each drop (${JSON.stringify(p.pulses)})`);
}

export async function vrSnapTurnAndRecentre({ context, url }) {
  const { page } = await openLab(context, url, '?xr=emulate');
  await enterVR(page, { x: 0.3, y: 1.6, z: 0.4 });
  await page.waitForTimeout(300);
  const before = await presence(page);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateAxes('thumbstick', 1, 0));
  await page.waitForTimeout(300);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.right.updateAxes('thumbstick', 0, 0));
  await page.waitForTimeout(300);
  const turned = await presence(page);
  assert(turned.turns === before.turns + 1, `one snap turn per push (${before.turns} → ${turned.turns})`);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.left.updateButtonValue('thumbstick', 1));
  await page.waitForTimeout(300);
  await page.evaluate(() => window.meniscus.xrDevice.controllers.left.updateButtonValue('thumbstick', 0));
  await page.waitForTimeout(300);
  const back = await presence(page);
  console.log(`     viewer ${JSON.stringify(before.viewer)} → turned ${JSON.stringify(turned.viewer)} → recentred ${JSON.stringify(back.viewer)}`);
  assert(back.recentres === 1, 'a thumbstick click recentres');
  // (the camera the hook reads is the left eye: half the IPD off the centre)
  assert(Math.hypot(back.viewer.x, back.viewer.z) < 0.04, `recentred at the bench's standing spot (${JSON.stringify(back.viewer)})`);
}

/** Seated: the bench comes down to a seated learner and every grab point is within a seated arm's reach. */
export async function vrSeatedModeLowersBenchAndAllIsReachable({ context, url }) {
  const { page } = await openLab(context, url, '?xr=emulate');
  await enterVR(page);
  await page.waitForTimeout(300);
  const standing = await presence(page);
  try {
    await seatedChecks(page, standing);
  } finally {
    // the browser context is shared by the tests: leave the preferences as they were
    await page.evaluate(() => {
      const k = 'meniscus.preferences';
      const p = JSON.parse(localStorage.getItem(k) ?? '{}');
      localStorage.setItem(k, JSON.stringify({ ...p, seatedVR: false }));
    });
  }
}

async function seatedChecks(page, standing) {
  // seated mode from the preferences store (as the preferences dialog saves it), then reload
  await page.evaluate(() => {
    const k = 'meniscus.preferences';
    const p = JSON.parse(localStorage.getItem(k) ?? '{}');
    localStorage.setItem(k, JSON.stringify({ ...p, seatedVR: true }));
  });
  await page.reload();
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  const SEATED_HEAD = { x: 0, y: 1.2, z: 0.1 };
  await enterVR(page, SEATED_HEAD);
  await page.waitForTimeout(400);
  const seated = await presence(page);
  // the bench top stands at scene y 0.9: above the learner's floor it is 0.9 − (viewer.y − head.y)
  const benchAboveFloor = (p, headY) => 0.9 - (p.viewer.y - headY);
  const hs = benchAboveFloor(standing, 1.6);
  const hz = benchAboveFloor(seated, SEATED_HEAD.y);
  console.log(`     bench above the floor: standing ${hs.toFixed(3)} m, seated ${hz.toFixed(3)} m (store says ${seated.benchHeight_m})`);
  assert(Math.abs(hs - 0.9) < 0.01, `standing: the bench at 0.9 m (${hs})`);
  assert(hz < hs - 0.15 && Math.abs(hz - seated.benchHeight_m) < 0.01, `seated: the bench comes down (${hz} m)`);
  // a seated learner's shoulder ~0.25 m under the eyes; the hand reaches 0.58 m from it, and
  // grabs what is within a further 0.12 m (REACH is 0.14 m from the grip): 0.70 m by hand,
  // farther by the seated ray grab
  const sh = { x: seated.viewer.x, y: seated.viewer.y - 0.25, z: seated.viewer.z };
  const ARM = 0.7;
  const all = seated.grabPoints.map((g) => ({ ...g, d: Math.hypot(g.x - sh.x, g.y - sh.y, g.z - sh.z) })).sort((a, b) => b.d - a.d);
  const lift = seated.viewer.y - SEATED_HEAD.y; // IWER poses are in the learner's own space: scene = own + lift
  const right = (p) => page.evaluate(([q, l]) => window.meniscus.xrDevice.controllers.right.position.set(q.x, q.y - l, q.z), [p, lift]);
  const squeeze = (v) => page.evaluate((x) => window.meniscus.xrDevice.controllers.right.updateButtonValue('squeeze', x), v);
  const reached = [];
  // every grabbable: in arm's reach, the hand goes to it; beyond, the hand stays at arm's length and points at it
  for (const g of all) {
    const t = Math.min(1, 0.58 / g.d);
    let at = { x: sh.x + (g.x - sh.x) * t, y: sh.y + (g.y - sh.y) * t, z: sh.z + (g.z - sh.z) * t };
    if (g.d > ARM) {
      // point from high up, at eye height and 30 cm out towards it, so the ray clears the glassware in front
      const h = Math.hypot(g.x - sh.x, g.z - sh.z);
      at = { x: sh.x + ((g.x - sh.x) * 0.3) / h, y: seated.viewer.y, z: sh.z + ((g.z - sh.z) * 0.3) / h };
      // aim the controller's −z at the grab point
      const dx = g.x - at.x;
      const dy = g.y - at.y;
      const dz = g.z - at.z;
      const yaw = Math.atan2(-dx, -dz);
      const pitch = Math.atan2(dy, Math.hypot(dx, dz));
      await page.evaluate(([y, p]) => {
        const q = window.meniscus.xrDevice.controllers.right.quaternion;
        // yaw about y, then pitch about the turned x
        const cy = Math.cos(y / 2), sy = Math.sin(y / 2), cp = Math.cos(p / 2), sp = Math.sin(p / 2);
        q.set(cy * sp, sy * cp, -sy * sp, cy * cp);
      }, [yaw, pitch]);
    } else await page.evaluate(() => window.meniscus.xrDevice.controllers.right.quaternion.set(0, 0, 0, 1));
    await right(at);
    await page.waitForTimeout(350);
    await squeeze(1);
    await page.waitForTimeout(250);
    const held = await page.evaluate(() => window.meniscus.held());
    await squeeze(0);
    await page.waitForTimeout(250);
    reached.push(`${g.id}${g.d > ARM ? ' (ray)' : ''}: ${held === g.id ? 'ok' : `held ${held}`}`);
  }
  console.log(`     seated, from ${all[0].d.toFixed(2)} m down: ${reached.join(', ')}`);
  assert(reached.every((r) => r.endsWith('ok')), `everything on the bench is grabbed from the seat (${reached.filter((r) => !r.endsWith('ok')).join(', ')})`);
}
