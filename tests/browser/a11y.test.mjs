// Accessibility checks in the browser: axe-core (a dev dependency; its source is
// evaluated in the page, as the strict CSP refuses an injected script tag) finds no serious or
// critical violation on the free bench, on a lesson with Help open, and with the preferences
// dialog open; at 200% zoom (half the CSS viewport) every control is still on screen and not
// covered, and nothing needs sideways scrolling. axe cannot see into the canvas: the keyboard
// and live-region tests (keyboard.test.mjs) cover the 3-D bench.
import { readFileSync } from 'node:fs';
import { assert, openLab } from './harness.mjs';

const AXE = readFileSync(new URL('../../node_modules/axe-core/axe.min.js', import.meta.url), 'utf8');

/** axe's serious and critical violations on the page as it is now. */
async function axeViolations(page) {
  if (!(await page.evaluate(() => typeof window.axe === 'object'))) await page.evaluate(AXE);
  const all = await page.evaluate(async () => {
    const r = await window.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, targets: v.nodes.slice(0, 4).map((n) => n.target.join(' ')) }));
  });
  return { all, bad: all.filter((v) => v.impact === 'serious' || v.impact === 'critical') };
}

function report(where, { all, bad }) {
  console.log(`     axe, ${where}: ${all.length} violations (${all.map((v) => `${v.id}:${v.impact}`).join(', ') || 'none'})`);
  assert(bad.length === 0, `${where}: serious/critical axe violations: ${JSON.stringify(bad)}`);
}

export async function axeOnTheLab({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lang=en');
  // the bench's parallel DOM is there for axe to check: one button per object
  assert((await page.locator('.bench-object').count()) >= 8, 'the bench list has a button per object');
  report('the free bench', await axeViolations(page));
  // Tab goes through the bench left to right
  await page.focus('.bench-object');
  const order = [];
  for (let i = 0; i < 40; i++) {
    const id = await page.evaluate(() => document.activeElement?.dataset?.object ?? null);
    if (!id) break;
    order.push(id);
    await page.keyboard.press('Tab');
  }
  // the solids are left out: a cube on the bench creeps (docs/model.md, Contact), the list keeps their places
  const fixed = order.filter((id) => !/^(ice-|marble-chip|zinc-granule|stir-bar|iron-nail)/.test(id));
  const xs = await page.evaluate((ids) => ids.map((id) => window.meniscus.worldPoint(id, 0).x), fixed);
  assert(order.length >= 8 && xs.every((x, i) => i === 0 || x >= xs[i - 1] - 1e-9), `Tab follows the bench from left to right (${fixed.join(', ')})`);
  // a bench button focused (its caption shows)
  await page.focus('.bench-object');
  report('a bench object focused', await axeViolations(page));
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}

export async function axeOnALesson({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=acid-base-titration&lang=en');
  report('the titration lesson', await axeViolations(page));
  await page.click('#help');
  report('the lesson with Help open', await axeViolations(page));
  const ja = await openLab(context, url, '?lesson=acid-base-titration&lang=ja');
  report('the lesson in Japanese', await axeViolations(ja.page));
  assert(errors.length === 0 && ja.errors.length === 0, `no console errors: ${[...errors, ...ja.errors].join(' | ')}`);
}

export async function axeWithPreferencesOpen({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=acid-base-titration&lang=en');
  await page.click('#preferences');
  assert(await page.isVisible('#preferences-dialog'), 'the Preferences button opened the dialog');
  report('the preferences dialog', await axeViolations(page));
  // every field is labelled and the store keeps what is set
  const labels = await page.$$eval('#preferences-dialog input, #preferences-dialog select', (xs) => xs.map((x) => x.labels?.[0]?.textContent ?? ''));
  assert(labels.length >= 10 && labels.every((l) => l.length > 2), `every preference has a label (${labels.join(' | ')})`);
  await page.selectOption('#pref-quality', 'low');
  await page.keyboard.press('Escape');
  assert(!(await page.isVisible('#preferences-dialog')), 'Escape closes it');
  assert(await page.evaluate(() => document.activeElement?.id === 'preferences'), 'focus went back to the Preferences button');
  const saved = await page.evaluate(() => JSON.parse(localStorage.getItem('meniscus.preferences')));
  assert(saved.quality === 'low', `the choice was saved (${JSON.stringify(saved)})`);
  await page.click('#preferences');
  await page.selectOption('#pref-quality', 'auto');
  await page.keyboard.press('Escape');
  assert(errors.length === 0, `no console errors: ${errors.join(' | ')}`);
}

/** Every control that should be reachable: on screen (after scrolling its panel to it) and not covered by anything. */
async function controlsUsable(page, where) {
  const problems = await page.evaluate(() => {
    const out = [];
    const sel = '.hud-toolbar button, .side-panel button, .side-panel input, .side-panel select, .side-panel a, .side-panel summary';
    for (const el of document.querySelectorAll(sel)) {
      if (el.closest('.hidden, [hidden], .collapsed') || el.offsetParent === null) continue;
      el.scrollIntoView({ block: 'nearest', inline: 'nearest' });
      const r = el.getBoundingClientRect();
      const name = `${el.tagName.toLowerCase()}.${el.className || el.id}: ${(el.textContent || el.getAttribute('aria-label') || '').slice(0, 30)}`;
      if (r.width < 1 || r.height < 1) continue;
      if (r.left < 0 || r.top < 0 || r.right > innerWidth + 0.5 || r.bottom > innerHeight + 0.5) {
        out.push(`${name} off screen (${Math.round(r.left)},${Math.round(r.top)} ${Math.round(r.width)}×${Math.round(r.height)})`);
        continue;
      }
      const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
      if (hit !== el && !el.contains(hit) && !(hit && el.labels && [...el.labels].some((l) => l.contains(hit)))) out.push(`${name} covered by ${hit?.tagName}.${hit?.className}`);
    }
    if (document.documentElement.scrollWidth > innerWidth + 1) out.push(`the page scrolls sideways (${document.documentElement.scrollWidth} > ${innerWidth})`);
    return out;
  });
  assert(problems.length === 0, `${where}: ${problems.join('; ')}`);
}

export async function zoom200KeepsControls({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=acid-base-titration&lang=en');
  // 200% zoom of the tests' 1024×640 window: the page lays itself out in 512×320 CSS pixels
  await page.setViewportSize({ width: 512, height: 320 });
  await page.waitForTimeout(500);
  await controlsUsable(page, 'the lesson at 200%');
  await page.click('#preferences');
  const dialogOk = await page.evaluate(() => {
    const r = document.getElementById('preferences-dialog').getBoundingClientRect();
    return r.left >= 0 && r.right <= innerWidth && r.top >= 0 && r.bottom <= innerHeight;
  });
  assert(dialogOk, 'the preferences dialog fits the zoomed window (it scrolls inside)');
  await page.keyboard.press('Escape');
  await page.click('#help');
  const helpOk = await page.evaluate(() => {
    const r = document.getElementById('help-panel').getBoundingClientRect();
    return r.left >= 0 && r.right <= innerWidth + 0.5 && r.top >= 0 && r.bottom <= innerHeight + 0.5;
  });
  assert(helpOk, 'Help fits the zoomed window');
  await page.click('#help');
  const free = await openLab(context, url, '?lang=ja');
  await free.page.setViewportSize({ width: 512, height: 320 });
  await free.page.waitForTimeout(500);
  await controlsUsable(free.page, 'the free bench in Japanese at 200%');
  assert(errors.length === 0 && free.errors.length === 0, `no console errors: ${[...errors, ...free.errors].join(' | ')}`);
}
