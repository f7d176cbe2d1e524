// Shared helpers for the browser tests: open the lab, wait for it, read the hook.

export async function openLab(context, url, query = '') {
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  await page.setViewportSize({ width: 1024, height: 640 });
  // every test starts from the bench layout, not from the previous test's autosave
  let q = query.includes('autosave') ? query : `${query}${query.includes('?') ? '&' : '?'}autosave=off`;
  // the learner's seed fixed (else each browser profile draws its own unknowns), so runs repeat
  if (!/[?&]seed=/.test(q)) q += '&seed=guest';
  await page.goto(url + q);
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  return { page, errors };
}

/** Opens the lab with the quality preference set to `level` ('low' | 'medium' | 'high' | 'auto'),
 * which this browser profile then keeps: a test that pins a level sets 'auto' again at its end. */
export async function openLabAt(context, url, level, query = '') {
  const { page, errors } = await openLab(context, url, query);
  await page.evaluate((q) => {
    const k = 'meniscus.preferences';
    localStorage.setItem(k, JSON.stringify({ ...JSON.parse(localStorage.getItem(k) ?? '{}'), quality: q }));
  }, level);
  await page.reload();
  await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
  await page.evaluate(() => window.meniscus.ready);
  return { page, errors };
}

export const report = (page) => page.evaluate(() => window.meniscus.report());

export function assert(cond, msg) {
  if (!cond) throw new Error(msg);
}

/** Waits until `pred(report)` holds or `ms` passes; returns the last report. */
export async function waitReport(page, pred, ms) {
  const t0 = Date.now();
  let r = await report(page);
  while (!pred(r) && Date.now() - t0 < ms) {
    await page.waitForTimeout(250);
    r = await report(page);
  }
  return r;
}

export function conserved(r, tol = 0.05) {
  const t = r.totals;
  return Math.abs(t.drift_mL) < tol;
}
