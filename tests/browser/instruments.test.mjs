// The instruments drawn: lesson 08 replayed until the calibrated meter has measured
// the soda and a strip has been dipped in it; the strip on the bench shows the strip's colour
// from the model's report (sampled off the screenshot where the strip is), and the screenshot of
// the meter, its display and the chart is kept in artifacts/.
import { join } from 'node:path';
import { assert, openLab, report } from './harness.mjs';
import { readPng } from './png.mjs';

const hex = (h) => [1, 3, 5].map((i) => Number.parseInt(h.slice(i, i + 2), 16));

export async function instrumentsAreDrawn({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?lesson=ph-meter&replay=8&lang=en');
  const t0 = Date.now();
  let r = await report(page);
  while (!(r.instruments.ph_strips.strips.used > 0) && Date.now() - t0 < 90_000) {
    await page.waitForTimeout(500);
    r = await report(page);
  }
  const strip = r.instruments.ph_strips.strips;
  assert(strip.used === 1 && strip.in === 'soda', `a strip was dipped in the soda (${JSON.stringify(strip)})`);
  const meter = r.instruments.ph_meters.meter;
  assert(meter.calibrated === 2 && Math.abs(meter.pH - r.containers.soda.pH) < 0.05, `the calibrated meter shows the soda's pH (${meter.pH} vs ${r.containers.soda.pH})`);
  await page.waitForTimeout(300);
  const file = join(artifacts, 'instruments.png');
  await page.screenshot({ path: file });
  // the last strip lies at INSTRUMENTS_AT − (one meter's 0.13 m) in x, 0.02 m behind, on the bench
  const p = await page.evaluate(() => window.meniscus.clientOf(0.09, 0.011, 0.18));
  const px = readPng(file).mean(p.x, p.y, 1);
  const want = hex(strip.color);
  const d = Math.max(...want.map((w, i) => Math.abs(w - px[i])));
  console.log(`     strip ${strip.color} (pH ${strip.pH}, chart ${strip.chart_pH}) on screen at (${p.x.toFixed(0)}, ${p.y.toFixed(0)}): ${px.map((v) => v.toFixed(0)).join(',')}`);
  assert(d < 60, `the strip on screen is its colour (${want} vs ${px.map((v) => v.toFixed(0))})`);
  await page.close();
}

/** Lesson 08 by mouse: the probe into the 6.86 buffer, calibrate; into the 4.01 buffer, calibrate; into the vinegar; a strip dipped. */
export async function phMeterByMouse({ context, url }) {
  const { page } = await openLab(context, url, '?lesson=ph-meter&lang=en&speed=4');
  const at = (x, y, z) => page.evaluate(([a, b, c]) => window.meniscus.clientOf(a, b, c), [x, y, z]);
  const click = async (p) => page.mouse.click(p.x, p.y);
  const meter = async () => (await report(page)).instruments.ph_meters.meter;
  // the probe lies in its holder in front of the box, along +x
  const holder = await at(0.22, 0.007, 0.26);
  const box = await at(0.22, 0.03, 0.2);
  const measure = async (glass, x) => {
    // the probe from its holder into the glass (a click on the glass's side, below its rim)
    await click(holder);
    // as a learner does: the probe taken, then the glass (two clicks in one frame lost the second)
    await page.waitForTimeout(300);
    await click(await page.evaluate((id) => window.meniscus.clientPoint(id, 0.03), glass));
    const t0 = Date.now();
    while ((await meter()).in !== glass && Date.now() - t0 < 3000) await page.waitForTimeout(100);
    assert((await meter()).in === glass, `the probe is in ${glass} (${JSON.stringify(await meter())})`);
    // 12 s of lab time, not of the wall: on a loaded machine the frames (and the lab) run slow, and
    // a calibration taken before the ~2 s response has settled is off
    const lab0 = (await report(page)).time_s;
    await page.waitForFunction((t) => window.meniscus.report().time_s >= t + 12, lab0, { timeout: 180_000 });
    return async () => {
      // back to the holder: a click on the probe above the glass's rim
      await click(await at(x, 0.12, 0));
      await page.waitForTimeout(200);
    };
  };
  let out = await measure('b7', -0.18);
  await click(box);
  await page.waitForTimeout(200);
  assert((await meter()).calibrated === 1, `calibrated at one point (${JSON.stringify(await meter())})`);
  await out();
  assert((await meter()).in === null, 'the probe is back in its holder');
  out = await measure('b4', -0.09);
  await click(box);
  await page.waitForTimeout(200);
  const m2 = await meter();
  assert(m2.calibrated === 2 && m2.buffers.join() === '6.86,4.01', `calibrated at 6.86 and 4.01 (${JSON.stringify(m2)})`);
  await out();
  await measure('vinegar', 0);
  const r = await report(page);
  const m = r.instruments.ph_meters.meter;
  console.log(`     vinegar: the meter shows ${m.pH} (the glass ${r.containers.vinegar.pH.toFixed(3)}), raw ${m.raw_pH}`);
  assert(Math.abs(m.pH - r.containers.vinegar.pH) < 0.05, `the calibrated meter reads the vinegar (${m.pH} vs ${r.containers.vinegar.pH})`);
  const s = await page.evaluate(() => window.meniscus.lesson());
  assert(s.steps.slice(0, 3).every((x) => x.done), `the first three steps are done by mouse (${JSON.stringify(s.steps)})`);
  await page.close();
}
