import { join } from 'node:path';
import { readPng } from './png.mjs';
import { assert, openLab, report } from './harness.mjs';

export async function loadsUnderCspAndShowsLiquidColours({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  const r = await report(page);
  assert(r.containers['beaker-100'].pH < 5, `the 100 mL beaker is acidic (pH ${r.containers['beaker-100'].pH})`);
  assert(r.containers['beaker-250'] && Math.abs(r.containers['beaker-250'].volume_mL - 150) < 0.5, 'beaker-250 holds 150 mL');
  const csp = await page.evaluate(async () => (await fetch('./')).headers.get('content-security-policy'));
  assert(csp && !csp.includes('unsafe-eval') && !csp.includes('unsafe-inline'), `strict CSP served: ${csp}`);
  await page.waitForTimeout(500);
  const file = join(artifacts, 'lab.png');
  await page.screenshot({ path: file });
  console.log(`     renderer: ${await page.evaluate(() => window.meniscus.renderer())}`);
  const png = readPng(file);
  // the middle of each liquid column, a little below its surface (levels from the report)
  const probe = async (id) => {
    const lv = (await report(page)).containers[id].level_mm / 1000;
    const p = await page.evaluate(([i, h]) => window.meniscus.clientPoint(i, h), [id, lv * 0.5 + 0.002]);
    return png.mean(p.x, p.y, 3);
  };
  // colours from the chemistry: CuSO₄ cyan-blue, FeCl₃ yellow, acidic phenolphthalein colourless
  const blue = await probe('beaker-250');
  const clear = await probe('beaker-100');
  const yellow = await probe('flask');
  console.log(`     pixels: 250 mL CuSO4 ${blue.map(Math.round)}, 100 mL HCl+php ${clear.map(Math.round)}, flask FeCl3 ${yellow.map(Math.round)}`);
  // cyan-blue: the measured CuSO₄ spectrum absorbs the red only, so green and blue both pass
  // (the model's 0.5 M through the beaker is #00d4d4); the old deep blue came from a too-wide band
  assert(blue[2] > blue[0] + 40 && blue[1] > blue[0] + 30 && blue[0] < clear[0] - 30, `the 250 mL beaker shows its cyan-blue copper sulfate (${blue})`);
  assert(yellow[0] > yellow[2] + 50 && yellow[1] > yellow[2] + 40, `the flask shows its yellow iron(III) chloride (${yellow})`);
  assert(Math.abs(clear[0] - clear[1]) < 30, `the acidic phenolphthalein is not pink (${clear})`);
}
