// IWER helpers shared by the VR browser tests: enter the emulated session with
// the head where a standing learner's is, count frames, and move the right controller's grip.

/** Enters VR with the head at `head` (learner space, m) looking down at the bench; returns the rig's lift (scene = own + lift). */
export async function enterVR(page, head = { x: 0, y: 1.6, z: 0.05 }) {
  await page.click('#enter-vr');
  await page.waitForFunction(() => window.meniscus.xrPresenting(), null, { timeout: 15_000 });
  await page.evaluate((h) => {
    const d = window.meniscus.xrDevice;
    d.position.set(h.x, h.y, h.z);
    d.quaternion.set(Math.sin(-0.35), 0, 0, Math.cos(-0.35));
  }, head);
  await page.waitForFunction(() => window.meniscus.xrHands().some((h) => h.handedness === 'right'), null, { timeout: 10_000 }).catch(() => undefined);
  await frames(page);
  await page.waitForTimeout(300);
  // IWER poses are in the learner's own space: scene = own + lift (the rig's bench-height fit)
  const v = (await page.evaluate(() => window.meniscus.xrPresence())).viewer;
  return v ? v.y - head.y : 0;
}

/** A few frames drawn (the XR inputs are read once a frame). */
export async function frames(page, n = 3) {
  const f0 = (await page.evaluate(() => window.meniscus.stats())).frames;
  await page.waitForFunction(([a, k]) => window.meniscus.stats().frames >= a + k, [f0, n], { timeout: 30_000 });
}

export const rightTo = (page, p, lift) => page.evaluate(([q, l]) => window.meniscus.xrDevice.controllers.right.position.set(q.x, q.y - l, q.z), [p, lift]);

export const moveBy = (page, d) =>
  page.evaluate((q) => {
    const p = window.meniscus.xrDevice.controllers.right.position;
    p.set(p.x + q.x, p.y + q.y, p.z + q.z);
  }, d);

/** The right controller's grip (where it reaches from) onto a scene point: the grip is offset from the controller's own pose. */
export async function gripTo(page, p, lift) {
  await rightTo(page, p, lift);
  for (let i = 0; i < 2; i++) {
    await page.waitForTimeout(250);
    const g = (await page.evaluate(() => window.meniscus.xrHands())).find((h) => h.handedness === 'right').reach;
    await moveBy(page, { x: p.x - g.x, y: p.y - g.y, z: p.z - g.z });
  }
  await page.waitForTimeout(250);
}

export const button = (page, name, v) => page.evaluate(([n, x]) => window.meniscus.xrDevice.controllers.right.updateButtonValue(n, x), [name, v]);

/** Aims the right controller's ray (−z) at a scene point from 45 cm in front of it (scene = own + `lift`). */
export async function aimRight(page, target, lift = 0) {
  const o = { x: target.x + 0.05, y: target.y + 0.1, z: target.z + 0.45 };
  const d = { x: target.x - o.x, y: target.y - o.y, z: target.z - o.z };
  const n = Math.hypot(d.x, d.y, d.z);
  const u = [d.x / n, d.y / n, d.z / n];
  // the rotation taking (0, 0, −1) onto u: axis (0,0,−1) × u, angle acos(−u_z)
  const ax = [u[1], -u[0], 0];
  const an = Math.hypot(...ax) || 1;
  const half = Math.acos(Math.max(-1, Math.min(1, -u[2]))) / 2;
  const q = [(ax[0] / an) * Math.sin(half), (ax[1] / an) * Math.sin(half), 0, Math.cos(half)];
  await page.evaluate(
    ([p, r, l]) => {
      const c = window.meniscus.xrDevice.controllers.right;
      c.position.set(p.x, p.y - l, p.z);
      c.quaternion.set(r[0], r[1], r[2], r[3]);
    },
    [o, q, lift],
  );
  await page.waitForTimeout(400);
}

/** Presses and lets go a button of the right controller ('trigger', 'a-button', 'b-button'). */
export async function pressRight(page, name) {
  await button(page, name, 1);
  await page.waitForTimeout(300);
  await button(page, name, 0);
  await page.waitForTimeout(400);
}

/** Moves the right controller from scene point `from` to `to` in ten steps of 40 ms (scene = own + `lift`). */
export async function carryRight(page, from, to, lift = 0) {
  for (let i = 1; i <= 10; i++) {
    await page.evaluate(([a, o, t, l]) => window.meniscus.xrDevice.controllers.right.position.set(a.x + (o.x - a.x) * t, a.y + (o.y - a.y) * t - l, a.z + (o.z - a.z) * t), [from, to, i / 10, lift]);
    await page.waitForTimeout(40);
  }
}

/** Turns the right wrist to `angle` rad about the controller's −z: negative tips a held beaker's spout (local +x) down. */
export const turnRight = (page, angle) => page.evaluate((h) => window.meniscus.xrDevice.controllers.right.quaternion.set(0, 0, Math.sin(h / 2), Math.cos(h / 2)), angle);

/** Turns the right wrist back from `angle` (< 0) to upright, 0.2 rad every 40 ms. */
export async function untiltRight(page, angle) {
  while (angle < 0) {
    angle = Math.min(0, angle + 0.2);
    await turnRight(page, angle);
    await page.waitForTimeout(40);
  }
}
