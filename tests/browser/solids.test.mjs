// Solids in the browser (docs/model.md "Beyond the paper: solids in the liquid"): an ice
// cube on the free bench picked up with the keyboard and let go over the 250 mL beaker falls in,
// floats with about 92 % of it under the surface (ρ_ice/ρ_water) and melts at the documented rate
// dm/dt = h·A·T/L (within 30 %, A its wetted area, T the glass's temperature), the liquid conserved
// with the ice counted as its water; the scene is shot to docs' artifacts.
import { join } from 'node:path';
import { assert, openLab, report, waitReport } from './harness.mjs';

const H = 250; // W/(m²·K), src/liquid/solids/melt.ts MELT_H
const L = 334e3; // J/kg

export async function anIceCubeDroppedInFloatsAndMelts({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?speed=4');
  await page.screenshot({ path: join(artifacts, 'solids-bench.png') });
  // by the keyboard (docs/accessibility.md): Tab to the cube, Enter picks it up, the arrows carry
  // it over the 250 mL beaker, Enter lets it go there and it falls in
  const focused = () => page.evaluate(() => document.activeElement?.dataset?.object ?? null);
  for (let i = 0; i < 80 && (await focused()) !== 'ice-2'; i++) await page.keyboard.press('Tab');
  assert((await focused()) === 'ice-2', 'Tab reached the ice cube');
  await page.keyboard.press('Enter');
  // the model (on its worker) reports the hold a frame or two later
  assert((await waitReport(page, (x) => x.solids['ice-2'].held, 3000)).solids['ice-2'].held, 'Enter picked the ice cube up');
  let over = false;
  for (let i = 0; i < 24 && !over; i++) {
    await page.keyboard.press('ArrowRight');
    await page.waitForTimeout(300);
    over = (await page.evaluate(() => document.activeElement?.textContent ?? '')).includes('over Beaker 250 mL');
  }
  assert(over, 'the arrows carried it over the 250 mL beaker');
  await page.keyboard.press('Enter');
  let r = await waitReport(page, (x) => x.solids['ice-2'].in === 'beaker-250' && x.solids['ice-2'].submerged_fraction > 0.5, 8000);
  assert(r.solids['ice-2'].in === 'beaker-250', `the cube fell into the beaker (in ${r.solids['ice-2'].in})`);
  // let it settle, then average its floating fraction and time its melting
  await page.waitForTimeout(2500);
  r = await report(page);
  const t0 = r.time_s;
  const m0 = r.solids['ice-2'].mass_g;
  let frac = 0;
  let area = 0;
  let n = 0;
  while ((await report(page)).time_s < t0 + 15) {
    const s = (await report(page)).solids['ice-2'];
    frac += s.submerged_fraction;
    area += s.wetted_area_mm2;
    n++;
    await page.waitForTimeout(200);
  }
  r = await report(page);
  const shot = join(artifacts, 'solids-ice-in-beaker.png');
  await page.screenshot({ path: shot });
  const ice = r.solids['ice-2'];
  frac /= n;
  area /= n;
  const T = r.containers['beaker-250'].temperature_C ?? 25;
  const dt = r.time_s - t0;
  const rate = ((m0 - ice.mass_g) * 1e-3) / dt;
  const closed = (H * area * 1e-6 * T) / L;
  console.log(`     floating ${(100 * frac).toFixed(1)} % under; melted ${(m0 - ice.mass_g).toFixed(3)} g in ${dt.toFixed(1)} s: ${(rate * 1e6).toFixed(1)} mg/s against h·A·T/L ${(closed * 1e6).toFixed(1)} mg/s (T ${T.toFixed(2)} °C); all of it in ${(((ice.mass_g * 1e-3) / rate) / 60).toFixed(1)} min more`);
  assert(frac > 0.85 && frac < 0.97, `floats about 92 % under (${(100 * frac).toFixed(1)} %)`);
  assert(rate > 0.7 * closed && rate < 1.3 * closed, `melts at h·A·T/L within 30 % (${rate} against ${closed} kg/s)`);
  assert(Math.abs(r.totals.drift_mL) < 1e-6, `conserved (drift ${r.totals.drift_mL} mL)`);
}

/** With the mouse, as a sighted learner does: press on the ice cube, lift it, let go, and it falls back onto the bench. */
export async function theMousePicksUpAnIceCube({ context, url }) {
  const { page } = await openLab(context, url);
  await page.waitForTimeout(800);
  const p = await page.evaluate(() => window.meniscus.clientPoint('ice-1', 0.004));
  await page.mouse.move(p.x, p.y);
  await page.waitForTimeout(200);
  await page.mouse.down();
  await page.mouse.move(p.x + 40, p.y - 120, { steps: 10 });
  const held = await waitReport(page, (r) => r.solids?.['ice-1']?.held === true && r.solids['ice-1'].position_mm[1] > 30, 5000);
  const lifted = held.solids['ice-1'];
  assert(lifted.held && lifted.position_mm[1] > 30, `the cube is in the hand, lifted (${JSON.stringify(lifted.position_mm)} mm)`);
  await page.mouse.up();
  const down = await waitReport(page, (r) => r.solids['ice-1'].held === false && r.solids['ice-1'].position_mm[1] < 12, 8000);
  const s = down.solids['ice-1'];
  console.log(`     ice-1 lifted to ${lifted.position_mm.map((v) => v.toFixed(0)).join(', ')} mm, let go: ${s.position_mm.map((v) => v.toFixed(0)).join(', ')} mm`);
  assert(!s.held && s.position_mm[1] < 12, `let go, it falls back to the bench (${s.position_mm[1].toFixed(1)} mm)`);
}
