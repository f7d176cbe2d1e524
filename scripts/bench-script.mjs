// The browser bench's scripted session, shared by scripts/bench-browser.mjs (timings) and
// scripts/profile-browser.mjs (where the time goes): the quality preference set before the
// load, and a pour (the 250 mL beaker tipped over the 100 mL one for 3 s by mouse drag and
// wheel) followed by a stir (the rod dragged in circles in the 250 mL beaker for 4 s).

/** Sets the quality preference in this origin's store (the app reads it at load). */
export async function setQuality(page, url, quality) {
  await page.goto(`${url}?autosave=off`);
  await page.waitForFunction(() => window.meniscus !== undefined);
  await page.evaluate((q) => {
    const k = 'meniscus.preferences';
    localStorage.setItem(k, JSON.stringify({ ...JSON.parse(localStorage.getItem(k) ?? '{}'), quality: q }));
  }, quality);
}

/** The pour and the stir; `duringPour(page)` runs while the glass is tipped (the bench reads renderer.info there). */
export async function pourAndStir(page, duringPour = async () => {}) {
  const at = (id, dy) => page.evaluate(([i, h]) => window.meniscus.clientPoint(i, h), [id, dy]);
  const model = (x, y, z) => page.evaluate(([a, b, c]) => window.meniscus.clientOf(a, b, c), [x, y, z]);
  const g = await at('beaker-250', 0.047);
  const b = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  const to = await model(b.x - 0.068, 0.177, b.z + 0.5);
  await page.mouse.move(g.x, g.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 10 });
  for (let i = 0; i < 7; i++) {
    await page.mouse.wheel(0, 100);
    await page.waitForTimeout(100);
  }
  await duringPour(page);
  await page.waitForTimeout(2500);
  await page.mouse.wheel(0, -2000);
  await page.waitForTimeout(500);
  await page.mouse.move(g.x, g.y, { steps: 5 });
  await page.mouse.up();
  const rod = await at('rod', 0.125);
  const c = await page.evaluate(() => window.meniscus.worldPoint('beaker-250', 0));
  await page.mouse.move(rod.x, rod.y);
  await page.mouse.down();
  const t1 = Date.now();
  for (let k = 0; Date.now() - t1 < 4000; k++) {
    const a = k * 0.5;
    const p = await model(c.x + 0.018 * Math.cos(a), 0.1, c.z + 0.5 + 0.018 * Math.sin(a));
    await page.mouse.move(p.x, p.y);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
}
