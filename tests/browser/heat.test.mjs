// The hot plate in the app: the free bench's plate is switched on from its HUD button by
// the keyboard (focus, Enter) and stepped up by the mouse (a click); the model's plate follows and
// its top heats; the 3-D view draws the heater (screenshot: the glowing disc and the display).
import { join } from 'node:path';
import { assert, openLab, report, waitReport } from './harness.mjs';

export async function hotplateByKeyboardAndMouse({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  const before = await report(page);
  assert(before.hotplates?.hotplate?.set_C === 'off', `the free bench's plate starts off (${JSON.stringify(before.hotplates)})`);
  await page.focus('#hotplate-hotplate');
  await page.keyboard.press('Enter');
  let r = await waitReport(page, (x) => x.hotplates.hotplate.set_C === 100, 3000);
  assert(r.hotplates.hotplate.set_C === 100, `Enter on the focused button: 100 °C (${r.hotplates.hotplate.set_C})`);
  await page.click('#hotplate-hotplate');
  await page.click('#hotplate-hotplate');
  // the top follows with τ 90 s of lab time (slower than the wall clock on a loaded machine)
  r = await waitReport(page, (x) => x.hotplates.hotplate.set_C === 300 && x.hotplates.hotplate.surface_C > 60, 40000);
  await page.screenshot({ path: join(artifacts, 'hotplate-on.png') });
  assert(r.hotplates.hotplate.set_C === 300, `two clicks: 300 °C (${r.hotplates.hotplate.set_C})`);
  assert(r.hotplates.hotplate.surface_C > 26, `the top heats (${r.hotplates.hotplate.surface_C} °C)`);
  const label = await page.evaluate(() => document.querySelector('#hotplate-hotplate').textContent);
  assert(/300 °C/.test(label), `the button says its setting (${label})`);
  console.log(`     hot plate: set ${r.hotplates.hotplate.set_C} °C, top ${r.hotplates.hotplate.surface_C} °C, button "${label}"`);
}
