// Liquid outside the glass, in the browser (docs/model.md "Beyond the paper: films,
// dribbling and puddles"): pouring slowly shows a rivulet running down the outside of the glass
// (a pixel check: the film's sleeve against the same frame with it hidden), and a spill leaves a
// visible puddle on the bench that the paper towel soaks up and is wrung out of in the sink (the
// puddle's pixels go back to the dry bench's; the report's accounts move from the bench to the sink);
// a keyboard pour leaves the poured glass's inner wall wet, drawn, and draining back (the inner film).
import { join } from 'node:path';
import { assert, openLab, report, waitReport } from './harness.mjs';
import { arrowOver, tabTo, tiltUntilGained } from './keys.mjs';
import { readPng } from './png.mjs';

const GRAB_H = 0.095 * 0.6; // beaker-250's grab point above its base, m
const LIFT = 0.12;

const diff = (a, b) => Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]);

/** Drags object `id` (grabbed `grabDy` m above its pose) to model (x, z) and lets go there. */
async function dragTo(page, id, grabDy, x, z, steps = 12) {
  const from = await page.evaluate(([i, h]) => window.meniscus.clientPoint(i, h), [id, grabDy]);
  const to = await page.evaluate(([px, h, pz]) => window.meniscus.clientOf(px, h, pz), [x, LIFT + grabDy, z]);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  assert((await page.evaluate(() => window.meniscus.held())) === id, `picked up ${id}`);
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
    await page.waitForTimeout(40);
  }
  await page.waitForTimeout(400);
}

/** Tilts the held glass with the wheel until its lip stream carries at least `mLs` mL/s. */
async function tiltToFlow(page, mLs, wheel, maxSteps = 40) {
  let s = await page.evaluate(() => window.meniscus.stream(0));
  for (let i = 0; i < maxSteps && !((s.flows_mL_s['0'] ?? 0) >= mLs); i++) {
    await page.mouse.wheel(0, wheel);
    await page.waitForTimeout(250);
    s = await page.evaluate(() => window.meniscus.stream(0));
  }
  return s.flows_mL_s['0'] ?? 0;
}

export async function slowPourShowsARivuletOnTheOutsideOfTheGlass({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  const b100 = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  // held over the bench, its lip turned toward the camera (R turns the pouring direction by 90°),
  // tipped a little at a time until it just runs: a slow pour dribbles down the side we see
  await dragTo(page, 'beaker-250', GRAB_H - 0.01, b100.x - 0.12, b100.z + 0.5 - 0.04);
  for (let i = 0; i < Number(process.env.FILMS_R ?? 1); i++) await page.keyboard.press('r');
  const flow = await tiltToFlow(page, 0.05, 20);
  console.log(`     pouring toward azimuth ${(await report(page)).containers['beaker-250'].tilt_azimuth_deg.toFixed(0)}°`);
  let r = await waitReport(page, (x) => x.containers['beaker-250'].film_mL > 0.15, 12000);
  const film = r.containers['beaker-250'];
  // back upright, still held: what ran over the lip runs down the side facing us
  for (let i = 0; i < 24; i++) {
    await page.mouse.wheel(0, -120);
    await page.waitForTimeout(25);
  }
  await page.waitForTimeout(500);
  const w = await page.evaluate(() => window.meniscus.wet());
  const cells = w.films['beaker-250'].cells.filter((c) => c.h_um > 20);
  const withFilm = join(artifacts, 'film-on.png');
  const without = join(artifacts, 'film-off.png');
  await page.screenshot({ path: withFilm });
  await page.evaluate(() => window.meniscus.wet(false));
  await page.waitForTimeout(60);
  await page.screenshot({ path: without });
  await page.evaluate(() => window.meniscus.wet(true));
  const a = readPng(withFilm);
  const b = readPng(without);
  const brighter = cells.filter((c) => diff(a.mean(c.cx, c.cy, 1), b.mean(c.cx, c.cy, 1)) > 12).length;
  console.log(`     flow ${flow.toFixed(2)} mL/s, dribbling ${film.dribbling.toFixed(2)}; film ${film.film_mL.toFixed(3)} mL, ${film.drips} drops fell; ${cells.length} cells over 20 µm, ${brighter} of them drawn brighter; peak ${w.films['beaker-250'].peak.toFixed(2)}`);
  assert(film.film_mL > 0.15, `the slow pour ran down the outside of the glass (${film.film_mL.toFixed(3)} mL on it)`);
  assert(cells.length >= 3, `a rivulet: at least 3 cells of film thicker than 20 µm (${cells.length})`);
  assert(brighter >= Math.ceil(cells.length / 3), `the rivulet is drawn: ${brighter} of ${cells.length} of its cells differ from the frame without it`);
  r = await report(page);
  assert(Math.abs(r.totals.drift_mL) < 1e-6, `conserved (drift ${r.totals.drift_mL} mL)`);
  await page.mouse.up();
}

export async function aSpillLeavesAPuddleThatTheTowelRemoves({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  // the quality level held at medium: on a loaded machine the automatic choice drops to low during
  // the pour (no environment light), and the bench would then look different for that reason alone
  await page.evaluate(() => {
    const k = 'meniscus.preferences';
    localStorage.setItem(k, JSON.stringify({ ...JSON.parse(localStorage.getItem(k) ?? '{}'), quality: 'medium' }));
  });
  await page.reload();
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  // the dry bench as it will be lit later: after the room's IBL, made once after the first frame
  await page.waitForFunction(() => window.meniscus.quality().environment || window.meniscus.quality().level === 'low', null, { timeout: 10_000 }).catch(() => {});
  await page.waitForTimeout(500);
  const dry = join(artifacts, 'puddle-before.png');
  await page.screenshot({ path: dry });
  // out over the bench, well away from the glasses: a short pour (less than the towel holds), then upright
  const b100 = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  await dragTo(page, 'beaker-250', GRAB_H - 0.01, b100.x - 0.3, b100.z + 0.5);
  await tiltToFlow(page, 3, 60);
  await page.waitForTimeout(300);
  for (let i = 0; i < 30; i++) {
    await page.mouse.wheel(0, -120);
    await page.waitForTimeout(30);
  }
  await waitReport(page, (x) => x.totals.in_flight_mL < 0.05, 6000);
  // the beaker back where it stood (set down within 3 cm of its place, it goes there)
  await page.mouse.up();
  const rest = { x: -0.16, z: 0.06 };
  await dragTo(page, 'beaker-250', GRAB_H - 0.01, rest.x, rest.z);
  await page.mouse.up();
  await page.waitForTimeout(1500);
  const spilled = await report(page);
  const w0 = await page.evaluate(() => window.meniscus.wet());
  const wetCells = w0.puddle.cells.filter((c) => c.wet > 0.5);
  const wetShot = join(artifacts, 'puddle.png');
  await page.screenshot({ path: wetShot });
  const p0 = readPng(dry);
  const p1 = readPng(wetShot);
  const shown = wetCells.filter((c) => diff(p0.mean(c.cx, c.cy, 1), p1.mean(c.cx, c.cy, 1)) > 15);
  console.log(`     spilled ${spilled.totals.spilled_mL.toFixed(2)} mL: puddle ${spilled.puddle.volume_mL.toFixed(2)} mL over ${spilled.puddle.area_cm2.toFixed(0)} cm² (pH ${spilled.puddle.pH}), ${wetCells.length} wet cells, ${shown.length} drawn`);
  assert(spilled.totals.on_bench_mL > 2, `the spill lies on the bench (${spilled.totals.on_bench_mL.toFixed(2)} mL)`);
  assert(wetCells.length >= 3 && shown.length >= Math.ceil(wetCells.length / 2), `the puddle is visible (${shown.length} of ${wetCells.length} wet cells differ from the dry bench)`);
  // the towel pressed on the puddle's middle, then dropped into the sink
  const mid = { x: wetCells.reduce((s, c) => s + c.x, 0) / wetCells.length, z: wetCells.reduce((s, c) => s + c.z, 0) / wetCells.length };
  await dragTo(page, 'towel', 0.01, mid.x, mid.z);
  await page.mouse.up();
  const soaked = await waitReport(page, (x) => x.towels.towel.held_mL > 0.8 * Math.min(15, spilled.puddle.volume_mL), 5000);
  await dragTo(page, 'towel', 0.01, 0.75, 0.0);
  await page.mouse.up();
  const wrung = await waitReport(page, (x) => x.towels.towel.held_mL < 0.01, 5000);
  const cleanShot = join(artifacts, 'puddle-wiped.png');
  await page.waitForTimeout(300);
  // the glasses' films hidden for this frame: the poured beaker's wet inner wall (the inner film)
  // stands in front of some of the puddle's cells, and this compares the bench, not the glass
  await page.evaluate(() => window.meniscus.wet(false));
  await page.waitForTimeout(60);
  await page.screenshot({ path: cleanShot });
  await page.evaluate(() => window.meniscus.wet(true));
  const p2 = readPng(cleanShot);
  const still = wetCells.filter((c) => diff(p0.mean(c.cx, c.cy, 1), p2.mean(c.cx, c.cy, 1)) > 15);
  const t = wrung.totals;
  console.log(`     towel soaked ${soaked.towels.towel.soaked_mL.toFixed(2)} mL, wrung ${wrung.towels.towel.wrung_mL.toFixed(2)} mL; bench ${t.on_bench_mL.toFixed(2)}, sink ${t.in_sink_mL.toFixed(2)}, floor ${t.on_floor_mL.toFixed(2)} mL; ${still.length} of the puddle's cells still differ`);
  assert(soaked.towels.towel.soaked_mL > 0.8 * Math.min(15, spilled.puddle.volume_mL), `the towel soaked up the puddle (${soaked.towels.towel.soaked_mL.toFixed(2)} mL)`);
  assert(t.in_sink_mL > 0.8 * soaked.towels.towel.soaked_mL, `and was wrung out in the sink (${t.in_sink_mL.toFixed(2)} mL)`);
  assert(Math.abs(t.on_bench_mL + t.on_floor_mL + t.in_sink_mL - t.spilled_mL) < 1e-6, 'spilled = bench + floor + sink');
  assert(still.length <= Math.floor(wetCells.length / 4), `the bench looks dry again where the puddle was (${still.length} of ${wetCells.length} cells still differ)`);
  // leave the preference as the other tests expect it
  await page.evaluate(() => {
    const k = 'meniscus.preferences';
    localStorage.setItem(k, JSON.stringify({ ...JSON.parse(localStorage.getItem(k) ?? '{}'), quality: 'auto' }));
  });
}

export async function aPourLeavesTheInnerWallWetAndItDrainsBack({ context, url, artifacts }) {
  // the keyboard pours about 60 mL of the 250 mL beaker's 150 mL into the 100 mL beaker and sets it down
  const { page } = await openLab(context, url, '?lang=en');
  await tabTo(page, 'beaker-250');
  await page.keyboard.press('Enter');
  await arrowOver(page, 'Beaker 100 mL');
  await tiltUntilGained(page, 'beaker-100', 30, 20_000);
  for (let i = 0; i < 18; i++) await page.keyboard.press('q');
  await page.waitForTimeout(1500);
  await page.keyboard.press('Enter');
  await page.waitForTimeout(800);
  const w0 = await page.evaluate(() => window.meniscus.wet());
  const inner0 = w0.films['beaker-250'].inner;
  const t0 = (await report(page)).time_s;
  await page.screenshot({ path: join(artifacts, 'inner-film.png') });
  console.log(`     the 250 mL beaker's inner wall after the pour: ${inner0.film_mL.toFixed(3)} mL, strongest texel ${inner0.peak.toFixed(2)}, drawn ${inner0.drawn}`);
  assert(inner0.film_mL > 0.02, `the pour left the inner wall wet (${inner0.film_mL.toFixed(3)} mL)`);
  assert(inner0.drawn && inner0.peak > 0.05, 'the wet inner wall is drawn');
  // it drains back into the liquid: thinner 15 s of lab time later, the liquid conserved
  await page.waitForFunction((t) => window.meniscus.report().time_s > t + 15, t0, { timeout: 60_000 });
  const inner1 = (await page.evaluate(() => window.meniscus.wet())).films['beaker-250'].inner;
  const end = await report(page);
  console.log(`     15 s later: ${inner1.film_mL.toFixed(3)} mL on the inner wall`);
  assert(inner1.film_mL < inner0.film_mL, 'the film drains back');
  assert(Math.abs(end.totals.drift_mL) < 1e-6, `conserved (drift ${end.totals.drift_mL} mL)`);
  await page.close();
}
