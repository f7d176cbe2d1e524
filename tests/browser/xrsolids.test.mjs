// The solids and the towel in the emulated Quest 3 (IWER): the right controller's grip
// takes an ice cube off the bench (squeeze), carries it over the 250 mL beaker of copper sulfate
// and lets go: it falls in and floats (the report: in that glass, most of it under); then it
// takes the paper towel and sets it down somewhere else on the bench: the model's towel is where
// the hand left it, lying flat on the bench top.
import { assert, openLab, report, waitReport } from './harness.mjs';
import { button, enterVR, gripTo, moveBy } from './xr.mjs';

const grabPoint = async (page, id) => (await page.evaluate(() => window.meniscus.xrPresence())).grabPoints.find((g) => g.id === id);
const reach = async (page) => (await page.evaluate(() => window.meniscus.xrHands())).find((h) => h.handedness === 'right').reach;

/** Moves the held object's grip, in a few steps, to the scene point p. */
async function carryTo(page, p) {
  for (let i = 0; i < 3; i++) {
    const g = await reach(page);
    await moveBy(page, { x: (p.x - g.x) / (3 - i), y: (p.y - g.y) / (3 - i), z: (p.z - g.z) / (3 - i) });
    await page.waitForTimeout(250);
  }
}

export async function vrGripDropsIceIntoABeakerAndMovesTheTowel({ context, url }) {
  const { page, errors } = await openLab(context, url, '?xr=emulate&lang=en');
  const lift = await enterVR(page);
  // the ice cube: taken by the grip
  await gripTo(page, await grabPoint(page, 'ice-1'), lift);
  await button(page, 'squeeze', 1);
  await page.waitForTimeout(300);
  assert((await page.evaluate(() => window.meniscus.held())) === 'ice-1', `the grip holds the ice cube (${await page.evaluate(() => window.meniscus.held())})`);
  const r0 = await report(page);
  assert(r0.solids['ice-1'].held, 'the model holds the cube as the hand does');
  // over the 250 mL beaker, 6 cm above its rim, and let go
  const top = await page.evaluate(() => window.meniscus.worldPoint('beaker-250', 0.095 + 0.06));
  await carryTo(page, top);
  await button(page, 'squeeze', 0);
  const r0b = await waitReport(page, (r) => r.solids['ice-1'].in === 'beaker-250' && r.solids['ice-1'].submerged_fraction > 0.5, 10_000);
  // it bobs after the splash: read it once it has settled, 4 s of lab time later
  await page.waitForFunction((t) => window.meniscus.report().time_s > t + 4, r0b.time_s, { timeout: 30_000 });
  const r1 = await report(page);
  const ice = r1.solids['ice-1'];
  console.log(`     ice-1 let go over the beaker: in ${ice.in}, ${(100 * ice.submerged_fraction).toFixed(0)} % under, held ${ice.held}`);
  assert(!ice.held && ice.in === 'beaker-250', `let go, the cube fell into the beaker (${ice.in})`);
  assert(ice.submerged_fraction > 0.8 && ice.submerged_fraction < 1, `it floats, most of it under (${ice.submerged_fraction.toFixed(2)})`);

  // the towel: taken and set down 15 cm to its left, on the bench
  const t0 = r1.towels.towel.position_mm;
  await gripTo(page, await grabPoint(page, 'towel'), lift);
  await button(page, 'squeeze', 1);
  await page.waitForTimeout(300);
  assert((await page.evaluate(() => window.meniscus.held())) === 'towel', 'the grip holds the towel');
  const g = await reach(page);
  await carryTo(page, { x: g.x - 0.15, y: g.y + 0.05, z: g.z });
  await button(page, 'squeeze', 0);
  await page.waitForTimeout(600);
  const t1 = (await report(page)).towels.towel.position_mm;
  console.log(`     towel: ${t0.map((v) => v.toFixed(0)).join(', ')} → ${t1.map((v) => v.toFixed(0)).join(', ')} mm`);
  assert(t1[0] < t0[0] - 100, `the towel is where the hand left it (${t1[0].toFixed(0)} mm, from ${t0[0].toFixed(0)})`);
  assert(t1[1] < 10, `set down, it lies on the bench (y ${t1[1].toFixed(1)} mm)`);
  assert(errors.length === 0, `no console errors (${errors.join(' | ')})`);
  await page.close();
}
