import { join } from 'node:path';
import { assert, openLab, report } from './harness.mjs';

export async function loadsUnderCsp({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  const r = await report(page);
  assert(r.containers['beaker-250'] && Math.abs(r.containers['beaker-250'].volume_mL - 150) < 0.5, 'beaker-250 holds 150 mL');
  const csp = await page.evaluate(async () => (await fetch('./')).headers.get('content-security-policy'));
  assert(csp && !csp.includes('unsafe-eval') && !csp.includes('unsafe-inline'), `strict CSP served: ${csp}`);
  await page.waitForTimeout(500);
  await page.screenshot({ path: join(artifacts, 'lab.png') });
  console.log(`     renderer: ${await page.evaluate(() => window.meniscus.renderer())}`);
}
