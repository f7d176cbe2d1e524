// The glassware's tools in the emulated Quest 3 (IWER; src/input/xr-tools.ts): the
// burette's stopcock opened from a controller (the thumbstick, the trigger's pressure, a twist of
// the grip) and from a hand (a pinch at the handle and a twist of the wrist), and the volumetric
// pipettes' fillers worked by the trigger: 10 mL and then 25 mL transferred into the volumetric
// flask, each delivery against the pipette's nominal volume (class A: ±0.02 mL at 10 mL,
// ±0.03 mL at 25 mL) and the stock's loss against the delivery plus the tip's residue.
import { assert, openLab, report, waitReport } from './harness.mjs';
import { button, enterVR, frames, gripTo, moveBy } from './xr.mjs';

const tools = (page) => page.evaluate(() => window.meniscus.tools());
/** the stopcock's opening once `pred` holds of it or `ms` passed (frames are slow on a loaded machine) */
async function openWhen(page, pred, ms = 8000) {
  const t0 = Date.now();
  let o = (await tools(page)).stopcocks.burette.open;
  while (!pred(o) && Date.now() - t0 < ms) {
    await page.waitForTimeout(100);
    o = (await tools(page)).stopcocks.burette.open;
  }
  return o;
}
/** the right controller turned by `a` rad about its own z (negative: clockwise as the learner sees it) */
const rightRoll = (page, a) => page.evaluate((x) => window.meniscus.xrDevice.controllers.right.quaternion.set(0, 0, Math.sin(x / 2), Math.cos(x / 2)), a);
const stick = (page, x, y) => page.evaluate(([a, b]) => window.meniscus.xrDevice.controllers.right.updateAxes('thumbstick', a, b), [x, y]);

export async function vrStopcockByThumbstickTriggerAndTwist({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=acid-base-titration&xr=emulate&lang=en');
  const lift = await enterVR(page);
  const r0 = await report(page);
  let t = await tools(page);
  const handle = t.stopcocks.burette.handle;
  assert(handle && t.stopcocks.burette.open === 0, `a closed stopcock with its handle drawn (${JSON.stringify(t.stopcocks)})`);
  await rightRoll(page, 0);
  await gripTo(page, handle, lift);
  // the thumbstick pushed forward opens it, and it stays where it is left
  await stick(page, 0, -1);
  await openWhen(page, (o) => o > 0.1);
  await stick(page, 0, 0);
  await frames(page);
  const bySick = (await tools(page)).stopcocks.burette.open;
  await frames(page);
  t = await tools(page);
  console.log(`     thumbstick: open ${bySick.toFixed(3)}, ${t.xr.stick} turns`);
  assert(bySick > 0.1 && bySick < 0.6 && t.xr.stick > 0, `the thumbstick opens the stopcock (${bySick})`);
  assert(Math.abs(t.stopcocks.burette.open - bySick) < 1e-9, 'it stays where the thumbstick left it');
  // the trigger's pressure: 0.8 opens to 0.64 while pressed, back to the thumbstick's setting when let go
  await button(page, 'trigger', 0.8);
  const pressed = await openWhen(page, (o) => o > 0.6);
  await button(page, 'trigger', 0);
  const after = await openWhen(page, (o) => o < 0.6);
  console.log(`     trigger 0.8: open ${pressed.toFixed(3)}, let go ${after.toFixed(3)}`);
  assert(Math.abs(pressed - 0.64) < 0.01, `the trigger's pressure sets the opening (${pressed})`);
  assert(Math.abs(after - bySick) < 1e-9, `let go, back to the set opening (${after})`);
  // pulled back, it closes
  await stick(page, 0, 1);
  await openWhen(page, (o) => o === 0);
  await stick(page, 0, 0);
  await frames(page);
  assert((await tools(page)).stopcocks.burette.open === 0, 'the thumbstick pulled back closes it');
  // squeeze at the handle takes it (not the burette); a twist 45° to the right opens it half way
  await button(page, 'squeeze', 1);
  await frames(page);
  const hands = await page.evaluate(() => window.meniscus.xrHands());
  assert(hands.some((h) => h.turning === 'burette') && (await page.evaluate(() => window.meniscus.held())) === null, `the grip took the handle, not the burette (${JSON.stringify(hands.map((h) => [h.held, h.turning]))})`);
  await rightRoll(page, -Math.PI / 4);
  const twisted = await openWhen(page, (o) => o > 0.45);
  await button(page, 'squeeze', 0);
  await frames(page);
  console.log(`     twist 45° right: open ${twisted.toFixed(3)}`);
  assert(Math.abs(twisted - 0.5) < 0.02, `a quarter turn is fully open: 45° half (${twisted})`);
  // it runs: the burette's reading goes up and the flask under it fills
  const r1 = await waitReport(page, (r) => r.containers.burette.reading_mL > r0.containers.burette.reading_mL + 1, 15_000);
  console.log(`     burette ${r0.containers.burette.reading_mL.toFixed(2)} → ${r1.containers.burette.reading_mL.toFixed(2)} mL, flask ${r0.containers.flask.volume_mL.toFixed(2)} → ${r1.containers.flask.volume_mL.toFixed(2)} mL`);
  assert(r1.containers.burette.reading_mL > r0.containers.burette.reading_mL + 1, 'the burette runs');
  assert(r1.containers.flask.volume_mL > r0.containers.flask.volume_mL + 0.5, 'into the flask under it');
  // grip again and turn back 45° to the left: closed
  await button(page, 'squeeze', 1);
  await frames(page);
  await rightRoll(page, 0);
  await openWhen(page, (o) => o === 0);
  await button(page, 'squeeze', 0);
  await frames(page);
  t = await tools(page);
  assert(t.stopcocks.burette.open === 0 && t.xr.twist > 0, `twisted back, closed (${t.stopcocks.burette.open})`);
  assert(errors.length === 0, `no console errors (${errors.join(' | ')})`);
}

export async function vrHandPinchesAndTwistsTheStopcock({ context, url }) {
  const { page } = await openLab(context, url, '?lesson=acid-base-titration&xr=emulate&lang=en');
  const lift = await enterVR(page);
  await page.evaluate(() => {
    window.meniscus.xrDevice.primaryInputMode = 'hand';
  });
  await page.waitForFunction(() => window.meniscus.xrHands().some((h) => h.handedness === 'right'), null, { timeout: 10_000 });
  const handle = (await tools(page)).stopcocks.burette.handle;
  const hand = (p) => page.evaluate(([q, l]) => window.meniscus.xrDevice.hands.right.position.set(q.x, q.y - l, q.z), [p, lift]);
  const pinch = (v) => page.evaluate((x) => window.meniscus.xrDevice.hands.right.updatePinchValue(x), v);
  // the pinch point's offset from the hand's origin, measured in the pinch pose away from the bench
  await page.evaluate(() => window.meniscus.xrDevice.hands.right.quaternion.set(0, 0, 0, 1));
  const away = { x: 0.3, y: 1.7, z: 0.3 };
  await hand(away);
  await pinch(1);
  await frames(page, 4);
  const rh = (await page.evaluate(() => window.meniscus.xrHands())).find((h) => h.handedness === 'right');
  const off = { x: rh.reach.x - away.x, y: rh.reach.y - away.y, z: rh.reach.z - away.z };
  await pinch(0);
  await frames(page, 4);
  await hand({ x: handle.x - off.x, y: handle.y - off.y, z: handle.z - off.z });
  await frames(page);
  await pinch(1);
  await frames(page, 4);
  const hands = await page.evaluate(() => window.meniscus.xrHands());
  assert(hands.some((h) => h.turning === 'burette'), `the pinch took the stopcock's handle (${JSON.stringify(hands.map((h) => [h.handedness, h.turning, h.reach]))}, handle ${JSON.stringify(handle)})`);
  // the wrist turned 60° to the right about the forearm
  await page.evaluate((a) => window.meniscus.xrDevice.hands.right.quaternion.set(0, 0, Math.sin(a / 2), Math.cos(a / 2)), -Math.PI / 3);
  const open = await openWhen(page, (o) => o > 0.4);
  await pinch(0);
  await frames(page, 4);
  const t = await tools(page);
  console.log(`     the hand's 60° twist: open ${open.toFixed(3)}, let go ${t.stopcocks.burette.open.toFixed(3)}`);
  assert(open > 0.4 && open <= 1, `a hand's twist opens the stopcock (${open})`);
  assert(Math.abs(t.stopcocks.burette.open - open) < 0.05, 'and it stays open when the pinch lets go');
}

export async function vrPipetteTransfersTenAndTwentyFiveMillilitres({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=volumetric-pipette&xr=emulate&lang=en&speed=8');
  const lift = await enterVR(page);
  await rightRoll(page, 0);
  const grabPoints = async () => Object.fromEntries((await page.evaluate(() => window.meniscus.xrPresence())).grabPoints.map((g) => [g.id, g]));
  let flaskGot = 0;
  for (const [id, nominal, tol] of [['pip10', 10, 0.02], ['pip25', 25, 0.03]]) {
    const r0 = await report(page);
    const gp = (await grabPoints())[id];
    const rest = await page.evaluate((x) => window.meniscus.worldPoint(x, 0), id);
    await gripTo(page, gp, lift);
    await button(page, 'squeeze', 1);
    await page.waitForTimeout(300);
    assert((await page.evaluate(() => window.meniscus.held())) === id, `the grip holds ${id}`);
    // the grab point sits grabHeight above the tip (the pose's origin): the tip into the stock, 15 mm off its floor
    const tipTo = async (p) => {
      for (let i = 0; i < 2; i++) {
        const tip = await page.evaluate((x) => window.meniscus.worldPoint(x, 0), id);
        await moveBy(page, { x: p.x - tip.x, y: p.y - tip.y, z: p.z - tip.z });
        await page.waitForTimeout(350);
      }
    };
    const stock = await page.evaluate(() => window.meniscus.worldPoint('stock', 0));
    await tipTo({ x: stock.x, y: stock.y + 0.015, z: stock.z });
    await button(page, 'trigger', 1);
    await page.waitForTimeout(200);
    await button(page, 'trigger', 0);
    await page.waitForTimeout(100);
    // let go at once the filler holds; pressed again (to-mark) it draws until the mark
    await button(page, 'trigger', 1);
    const filled = await waitReport(page, (r) => r.containers[id].volume_mL > nominal, 40_000);
    const held = await page.waitForFunction((i) => window.meniscus.tools().pipettes[i].mode === 'hold', id, { timeout: 20_000 }).catch(() => null);
    assert(held, `${id}'s filler stops at the mark`);
    await button(page, 'trigger', 0);
    const atMark = (await report(page)).containers[id].volume_mL;
    // over the flask: the tip 25 mm down its neck
    const f = (await grabPoints()).flask;
    const fb = await page.evaluate(() => window.meniscus.worldPoint('flask', 0));
    const height = (f.y - fb.y) / 0.6;
    await tipTo({ x: fb.x, y: fb.y + height - 0.025, z: fb.z });
    await button(page, 'trigger', 1);
    await page.waitForTimeout(200);
    await button(page, 'trigger', 0);
    assert((await tools(page)).pipettes[id].mode === 'release', 'pressed when filled, the filler lets it deliver');
    // free delivery to the tip's residue, and everything in flight landed
    const r1 = await waitReport(page, (r) => r.containers[id].volume_mL < 0.3 && r.totals.in_flight_mL < 1e-6 && r.containers.flask.volume_mL > r0.containers.flask.volume_mL + nominal - 0.5, 90_000);
    await page.waitForTimeout(1500);
    const r2 = await report(page);
    const delivered = r2.containers.flask.volume_mL - r0.containers.flask.volume_mL;
    const residue = r2.containers[id].volume_mL;
    const stockLoss = r0.containers.stock.volume_mL - r2.containers.stock.volume_mL;
    console.log(`     ${id}: filled ${filled.containers[id].volume_mL.toFixed(3)} → mark ${atMark.toFixed(3)} mL, delivered ${delivered.toFixed(3)} mL (nominal ${nominal} ± ${tol}), residue ${residue.toFixed(3)} mL, stock lost ${stockLoss.toFixed(3)} mL, spilled ${r2.totals.spilled_mL.toFixed(3)} mL`);
    assert(r1.containers[id].volume_mL < 0.3, `${id} ran out to its residue`);
    assert(Math.abs(delivered - nominal) <= tol, `${id} delivered ${delivered} mL, class A ${nominal} ± ${tol}`);
    assert(Math.abs(stockLoss - (delivered + residue)) < 0.01, `the stock lost what was delivered plus the residue (${stockLoss} vs ${delivered + residue})`);
    flaskGot += delivered;
    // back to its place and let go
    await tipTo({ x: rest.x, y: rest.y + 0.01, z: rest.z });
    await button(page, 'squeeze', 0);
    await page.waitForTimeout(300);
  }
  const st = await page.evaluate(() => window.meniscus.lesson());
  console.log(`     the flask holds ${flaskGot.toFixed(3)} mL; lesson ${JSON.stringify(st).slice(0, 160)}`);
  assert(Math.abs(flaskGot - 35) <= 0.05, `10 + 25 mL in the flask (${flaskGot})`);
  const x = (await tools(page)).xr;
  assert(x.filler >= 8, `the trigger worked the fillers (${x.filler})`);
  assert(errors.length === 0, `no console errors (${errors.join(' | ')})`);
}
