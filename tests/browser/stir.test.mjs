// Stirring with the mouse: the glass rod dragged in circles inside the 250 mL beaker makes a
// vortex turning the same way (MODEL.md §4), read through window.meniscus.vortex().
import { join } from 'node:path';
import { assert, conserved, openLab, report } from './harness.mjs';

async function stir(page, sign, seconds) {
  const c = await page.evaluate(() => window.meniscus.worldPoint('beaker-250', 0));
  const t0 = Date.now();
  for (let k = 0; Date.now() - t0 < seconds * 1000; k++) {
    const a = sign * k * 0.45;
    const p = await page.evaluate(([x, z]) => window.meniscus.clientOf(x, 0.1, z), [c.x + 0.02 * Math.cos(a), c.z + 0.5 + 0.02 * Math.sin(a)]);
    await page.mouse.move(p.x, p.y);
    await page.waitForTimeout(25);
  }
}

export async function mouseStirMakesVortex({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  const rod = await page.evaluate(() => window.meniscus.clientPoint('rod', 0.125));
  await page.mouse.move(rod.x, rod.y);
  await page.mouse.down();
  assert((await page.evaluate(() => window.meniscus.held())) === 'rod', 'picked up the glass rod');
  // x = cos a, z = sin a with a rising: +x toward +z, which is clockwise seen from above (y up)
  await stir(page, +1, 5);
  const v1 = await page.evaluate(() => window.meniscus.vortex('beaker-250'));
  await page.screenshot({ path: join(artifacts, 'stir.png') });
  console.log(`     stir one way: ${JSON.stringify(v1)}`);
  assert(v1 && v1.direction === 'cw' && v1.omega > 0.3, `clockwise stirring gives a clockwise vortex (${JSON.stringify(v1)})`);
  await stir(page, -1, 6);
  const v2 = await page.evaluate(() => window.meniscus.vortex('beaker-250'));
  console.log(`     then the other way: ${JSON.stringify(v2)}`);
  assert(v2 && v2.direction === 'ccw', `stirring the other way reverses it (${JSON.stringify(v2)})`);
  await page.mouse.up();
  const r = await report(page);
  assert(conserved(r), `totals conserved (drift ${r.totals.drift_mL} mL)`);
}
