// Volumetric glassware in the browser: the burette's meniscus under the desktop
// loupe (a screenshot, the loupe's square differs from the frame without it), and a burette
// titration done with the mouse: the wheel on the stopcock opens it to a stream, then a quick
// drip, then single drops (Shift+wheel opens a little, a drag down on the handle closes), to the
// phenolphthalein end point, within 0.1 mL of the equivalence volume worked out
// from the flask's moles of sodium hydroxide.
import { copyFileSync } from 'node:fs';
import { join } from 'node:path';
import { assert, openLab, report } from './harness.mjs';
import { readPng } from './png.mjs';

/** The drag that brings the camera level with the burette's meniscus at its initial reading, px. */
const EYE_LEVEL_DRAG_PX = Number(process.env.EYE_DRAG ?? 97);

/** The client point of the burette's meniscus, at the front of the glass. */
async function meniscusPoint(page) {
  const r = await report(page);
  const b = r.containers.burette;
  const [x, y, z] = b.position_mm.map((v) => v / 1000);
  return page.evaluate(([x, y, z]) => window.meniscus.clientOf(x, y, z), [x, y + 0.00125 + b.level_mm / 1000, z + 0.007]);
}

/** Steps back (the wheel over the floor zooms out) so the whole burette is in view. */
async function stepBack(page) {
  await page.mouse.move(200, 600);
  for (let i = 0; i < 12; i++) await page.mouse.wheel(0, 100);
  await page.waitForTimeout(300);
}

export async function buretteMeniscusAtTheLoupe({ context, url, artifacts }) {
  const { page } = await openLab(context, url, '?lesson=acid-base-titration&lang=en');
  await stepBack(page);
  // orbit down (a drag up over the floor) until the eye is about level with the meniscus: no parallax
  await page.mouse.move(200, 600);
  await page.mouse.down();
  await page.mouse.move(200, 600 - EYE_LEVEL_DRAG_PX, { steps: 6 });
  await page.mouse.up();
  await page.waitForTimeout(200);
  const p = await meniscusPoint(page);
  // where the loupe draws: to the left of the pointer, level with it (src/view/loupe.ts)
  const clip = { x: Math.round(Math.max(3, p.x - 240 - 32)), y: Math.round(Math.max(3, p.y - 120)), width: 240, height: 240 };
  await page.mouse.move(5, 5);
  await page.waitForTimeout(300);
  const before = join(artifacts, 'meniscus-no-loupe.png');
  await page.screenshot({ path: before, clip });
  await page.mouse.move(p.x, p.y, { steps: 4 });
  await page.waitForTimeout(400);
  const after = join(artifacts, 'meniscus-loupe.png');
  await page.screenshot({ path: after, clip });
  await page.screenshot({ path: join(artifacts, 'meniscus-loupe-page.png') });
  const a = readPng(before);
  const b = readPng(after);
  let diff = 0;
  let n = 0;
  for (let j = 0; j < a.height; j += 4) {
    for (let i = 0; i < a.width; i += 4) {
      const p0 = a.mean(i, j, 0);
      const p1 = b.mean(i, j, 0);
      n++;
      if (Math.abs(p0[0] - p1[0]) + Math.abs(p0[1] - p1[1]) + Math.abs(p0[2] - p1[2]) > 30) diff++;
    }
  }
  console.log(`       the loupe at (${p.x.toFixed(0)}, ${p.y.toFixed(0)}): ${diff} of ${n} sampled pixels changed`);
  assert(diff > 0.3 * n, 'the loupe shows a magnified view beside the pointer');
  if (process.env.MENISCUS_DOC_IMG) copyFileSync(after, process.env.MENISCUS_DOC_IMG);
  await page.close();
}

export async function buretteTitrationWithTheMouse({ context, url }) {
  const { page } = await openLab(context, url, '?lesson=acid-base-titration&lang=en&speed=3');
  await stepBack(page);
  const r0 = await report(page);
  const f = r0.containers.flask;
  // moles of NaOH in the flask: [Na+] × volume; the equivalence volume of 0.100 M HCl
  const V_eq = ((f.species_mol_L['Na+'] * f.volume_mL) / 0.1);
  const initial = r0.containers.burette.reading_mL;
  const b = r0.containers.burette;
  const [x, y, z] = b.position_mm.map((v) => v / 1000);
  // the stopcock's handle: 19 mm to the right of the axis, 15 mm below the cavity
  const h = await page.evaluate(([x, y, z]) => window.meniscus.clientOf(x, y, z), [x + 0.019, y + 0.00125 - 0.015, z]);
  await page.mouse.move(h.x, h.y);
  const wheel = async (notches, fine) => {
    if (fine) await page.keyboard.down('Shift');
    for (let i = 0; i < Math.abs(notches); i++) await page.mouse.wheel(0, notches > 0 ? -100 : 100);
    if (fine) await page.keyboard.up('Shift');
  };
  const pH = async () => (await report(page)).containers.flask.pH;
  // a drag down on the handle closes the stopcock at once
  const close = async () => {
    await page.mouse.down();
    await page.mouse.move(h.x, h.y + 260);
    await page.mouse.up();
    await page.mouse.move(h.x, h.y);
  };
  const t0 = Date.now();
  await wheel(25, false); // half open: a stream
  while ((await pH()) > 12.3 && Date.now() - t0 < 60_000) await page.waitForTimeout(30);
  await close();
  await wheel(7, false); // 0.14: a quick drip
  while ((await pH()) > 11.0 && Date.now() - t0 < 120_000) await page.waitForTimeout(30);
  await close();
  await page.waitForTimeout(1500);
  let drops = 0;
  while ((await pH()) > 8.2 && Date.now() - t0 < 150_000) {
    // one drop at a time: open a little until the burette's volume falls, close, let it mix
    const v0 = (await report(page)).containers.burette.volume_mL;
    await wheel(3, true);
    const t1 = Date.now();
    while ((await report(page)).containers.burette.volume_mL > v0 - 0.02 && Date.now() - t1 < 10_000) await page.waitForTimeout(30);
    await close();
    drops++;
    await page.waitForTimeout(700);
  }
  const r = await report(page);
  const delivered = r.containers.burette.reading_mL - initial;
  console.log(`       stream, then ${drops} drops: delivered ${delivered.toFixed(3)} mL, equivalence ${V_eq.toFixed(3)} mL, pH ${r.containers.flask.pH.toFixed(2)}`);
  assert(r.containers.flask.pH <= 8.2, 'the end point was reached with the mouse');
  assert(Math.abs(delivered - V_eq) < 0.1, `within 0.1 mL of equivalence (${delivered.toFixed(3)} vs ${V_eq.toFixed(3)})`);
  await page.close();
}
