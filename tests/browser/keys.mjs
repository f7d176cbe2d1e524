// Keyboard helpers shared by the browser tests: Tab to a bench object, read the focused button,
// arrow the held object over a target, for keyboard-only use.

export const focusedObject = (page) => page.evaluate(() => document.activeElement?.dataset?.object ?? null);
export const focusedText = (page) => page.evaluate(() => document.activeElement?.textContent ?? '');

/** Tab (forwards) until the bench button of `id` has focus. */
export async function tabTo(page, id, max = 60) {
  for (let i = 0; i < max; i++) {
    if ((await focusedObject(page)) === id) return;
    await page.keyboard.press('Tab');
  }
  throw new Error(`Tab never reached the bench object ${id}`);
}

/** Arrow right until the held object's description says it is over `name`. */
export async function arrowOver(page, name, max = 20) {
  for (let i = 0; i < max; i++) {
    await page.keyboard.press('ArrowRight');
    await page.waitForTimeout(350);
    if ((await focusedText(page)).includes(`over ${name}`)) return;
  }
  throw new Error(`the arrows never brought it over ${name} (${await focusedText(page)})`);
}

/** Everything the live region says from now on (it is polled; each text stays until the next): call the result to read it. */
export async function recordLive(page) {
  await page.evaluate(() => {
    const region = document.getElementById('live-region');
    window.__said = [];
    new MutationObserver(() => {
      const t = region.textContent;
      if (t) window.__said.push(t);
    }).observe(region, { childList: true, characterData: true, subtree: true });
  });
  return () => page.evaluate(() => window.__said.slice());
}

/**
 * With glass `from` held over glass `into` (ids), E a step at a time until `into` starts to fill,
 * then waits until it has gained `mL` (or `ms` passes); returns the reports before and at the end.
 */
export async function tiltUntilGained(page, into, mL, ms = 15_000) {
  const read = () => page.evaluate(() => window.meniscus.report());
  const before = await read();
  const v0 = before.containers[into].volume_mL;
  let r = before;
  for (let i = 0; i < 18 && r.containers[into].volume_mL < v0 + 0.5; i++) {
    await page.keyboard.press('e');
    await page.waitForTimeout(300);
    r = await read();
  }
  const t0 = Date.now();
  while (r.containers[into].volume_mL < v0 + mL && Date.now() - t0 < ms) {
    await page.waitForTimeout(250);
    r = await read();
  }
  return { before, after: r };
}
