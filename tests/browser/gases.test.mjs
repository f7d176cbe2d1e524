// Gases in the browser (docs/kinetics.md): lesson 10 (carbonate + acid with the
// limewater test) replayed from its script — the acid tube fizzes (the report's bubbles and gas
// accounts), the delivery tube carries the CO2 into the limewater, which turns milky (CaCO3,
// turbid, a paler colour than at the start); shots of the fizz and of the milky limewater go to
// artifacts/ (docs/img/gases-limewater.png is one of them).
import { join } from 'node:path';
import { assert, openLab, report, waitReport } from './harness.mjs';

export async function carbonateAcidFizzesAndTurnsLimewaterMilky({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?lesson=carbonate-limewater&replay=2&lang=en');
  const start = await report(page);
  assert(start.containers.lime.turbidity < 0.05 || (start.containers.acid.gas_released_mol?.CO2 ?? 0) > 0, `the limewater starts clear (turbidity ${start.containers.lime.turbidity} at ${start.time_s} s)`);
  // closer to the acid tube and the limewater
  await page.mouse.move(480, 320);
  for (let i = 0; i < 9; i++) {
    await page.mouse.wheel(0, -100);
    await page.waitForTimeout(30);
  }
  let r = await waitReport(page, (x) => (x.containers.acid.bubbles_mL_s ?? 0) > 0.5, 60000);
  assert((r.containers.acid.bubbles_mL_s ?? 0) > 0.5, `the acid tube fizzes (${r.containers.acid.bubbles_mL_s} mL/s at ${r.time_s} s)`);
  await page.waitForTimeout(1500);
  r = await report(page);
  await page.screenshot({ path: join(artifacts, 'gases-fizz.png') });
  console.log(`     at ${r.time_s.toFixed(1)} s: the acid tube bubbles ${r.containers.acid.bubbles_mL_s?.toFixed(2)} mL/s, released ${(1e3 * (r.containers.acid.gas_released_mol?.CO2 ?? 0)).toFixed(3)} mmol CO2; the limewater's bubbles ${r.containers.lime.bubbles_mL_s?.toFixed(2)} mL/s`);
  assert((r.containers.acid.gas_released_mol?.CO2 ?? 0) > 0, 'the acid tube released CO2');
  assert((r.containers.lime.bubbles_mL_s ?? 0) > 0 || (r.containers.lime.solids_mg.CaCO3 ?? 0) > 0, 'the gas reached the limewater');
  r = await waitReport(page, (x) => (x.containers.lime.solids_mg.CaCO3 ?? 0) > 8, 90000);
  assert((r.containers.lime.solids_mg.CaCO3 ?? 0) > 8, `CaCO3 in the limewater (${r.containers.lime.solids_mg.CaCO3} mg at ${r.time_s} s)`);
  await page.waitForTimeout(1000);
  r = await report(page);
  await page.screenshot({ path: join(artifacts, 'gases-limewater.png') });
  const lime = r.containers.lime;
  console.log(`     at ${r.time_s.toFixed(1)} s: CaCO3 ${lime.solids_mg.CaCO3?.toFixed(1)} mg, turbidity ${lime.turbidity.toFixed(2)}, colour ${lime.color}; gas in the air ${(1e3 * (r.gas_mol.CO2 ?? 0)).toFixed(3)} mmol`);
  assert(lime.turbidity > 0.5, `the limewater turned milky (turbidity ${lime.turbidity})`);
  assert(Math.abs(r.totals.drift_mL) < 1e-6, `volume conserved (drift ${r.totals.drift_mL} mL)`);
}
