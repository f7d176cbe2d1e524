// Autosave, through storage faults: a reload mid-pour restores what
// each glass holds; a corrupt save is set aside with a notice; a full quota is reported and the
// lab keeps running; Reset asks first, in the page.
import { assert, conserved, openLab, report, waitReport } from './harness.mjs';

const GRAB_H = 0.095 * 0.6;
const status = (page) => page.evaluate(() => window.meniscusAutosave.status());
const notice = (page) => page.evaluate(() => document.querySelector('[data-notice="autosave"]')?.textContent ?? null);

async function clearSaves(page) {
  await page.evaluate(
    () =>
      new Promise((resolve, reject) => {
        const r = indexedDB.open('meniscus', 1);
        r.onupgradeneeded = () => r.result.createObjectStore('kv');
        r.onsuccess = () => {
          const t = r.result.transaction('kv', 'readwrite');
          t.objectStore('kv').clear();
          t.oncomplete = () => {
            r.result.close();
            resolve();
          };
          t.onerror = () => reject(t.error);
        };
        r.onerror = () => reject(r.error);
      }),
  );
}

export async function reloadMidPourRestoresVolumes({ context, url }) {
  const { page, errors } = await openLab(context, url, '?autosave=on');
  await clearSaves(page);
  await page.reload();
  await page.waitForFunction(() => window.meniscus !== undefined);
  await page.evaluate(() => window.meniscus.ready);
  const before = await report(page);
  const grab = await page.evaluate((h) => window.meniscus.clientPoint('beaker-250', h), GRAB_H - 0.01);
  const b100 = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  const to = await page.evaluate(([x, z, h]) => window.meniscus.clientOf(x - 0.068, 0.12 + h, z), [b100.x, b100.z + 0.5, GRAB_H]);
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 10 });
  await page.waitForTimeout(400);
  let r = await report(page);
  for (let i = 0; i < 16 && r.containers['beaker-100'].volume_mL < before.containers['beaker-100'].volume_mL + 5; i++) {
    await page.mouse.wheel(0, 50);
    await page.waitForTimeout(200);
    r = await report(page);
  }
  await page.waitForTimeout(3500); // at least one periodic save while pouring
  const mid = await report(page);
  assert(mid.containers['beaker-100'].volume_mL > before.containers['beaker-100'].volume_mL + 3, `pouring (${mid.containers['beaker-100'].volume_mL} mL)`);
  await page.reload(); // mid-pour: the mouse is still down, liquid in flight
  await page.waitForFunction(() => window.meniscus !== undefined);
  await page.evaluate(() => window.meniscus.ready);
  const st = await status(page);
  const after = await report(page);
  const got = after.containers['beaker-100'].volume_mL;
  console.log(`     reload mid-pour: 100 mL beaker ${before.containers['beaker-100'].volume_mL.toFixed(1)} → ${mid.containers['beaker-100'].volume_mL.toFixed(1)} mL before the reload, ${got.toFixed(1)} mL after (${st.loaded}); total ${after.totals.in_containers_mL.toFixed(2)} + ${after.totals.in_flight_mL.toFixed(2)} in flight`);
  assert(st.loaded === 'restored', `the save was restored (${JSON.stringify(st)})`);
  assert(got > before.containers['beaker-100'].volume_mL + 3, `the poured liquid is still in the 100 mL beaker (${got} mL)`);
  assert(after.time_s > 3, `the lab's clock came back too (${after.time_s} s)`);
  const settled = await waitReport(page, (x) => x.totals.in_flight_mL < 1e-9, 8000);
  assert(conserved(settled, 1e-6), `conserved after the restore (drift ${settled.totals.drift_mL} mL)`);
  const t = settled.totals;
  const total = t.in_containers_mL + t.in_flight_mL + t.spilled_mL + t.on_glass_mL + (t.drained_mL ?? 0) - (t.sourced_mL ?? 0);
  assert(Math.abs(total - before.totals.in_containers_mL) < 1e-6, `no liquid appeared or vanished across the reload (${total} vs ${before.totals.in_containers_mL} mL: ${JSON.stringify(t)})`);
  assert(errors.length === 0, `no console errors: ${errors}`);
  await clearSaves(page);
}

export async function corruptAutosaveIsSetAside({ context, url }) {
  const { page, errors } = await openLab(context, url, '?autosave=on');
  // a damaged record: right envelope, nonsense inside
  await page.evaluate(
    () =>
      new Promise((resolve, reject) => {
        const r = indexedDB.open('meniscus', 1);
        r.onupgradeneeded = () => r.result.createObjectStore('kv');
        r.onsuccess = () => {
          const t = r.result.transaction('kv', 'readwrite');
          t.objectStore('kv').put({ app: 'meniscus', kind: 'lab-autosave', version: 1, savedAt: 'x', bench: 'explore', lab: { kind: 'meniscus-lab', bench: 'explore', world: { version: 1, time: -5 } } }, 'lab:autosave');
          t.oncomplete = () => {
            r.result.close();
            resolve();
          };
          t.onerror = () => reject(t.error);
        };
        r.onerror = () => reject(r.error);
      }),
  );
  await page.reload();
  await page.waitForFunction(() => window.meniscus !== undefined);
  await page.evaluate(() => window.meniscus.ready);
  const st = await status(page);
  const text = await notice(page);
  const r0 = await report(page);
  // the lab runs on: its clock moves (the model's worker reports a frame or two behind; the first frames compile shaders)
  const r1 = await waitReport(page, (r) => r.time_s > r0.time_s, 5000);
  const aside = await page.evaluate(
    (key) =>
      new Promise((resolve) => {
        const r = indexedDB.open('meniscus', 1);
        r.onsuccess = () => {
          const g = r.result.transaction('kv').objectStore('kv').get(key);
          g.onsuccess = () => resolve(g.result ?? null);
        };
      }),
    st.setAside,
  );
  console.log(`     corrupt save: ${st.loaded}, set aside as ${st.setAside} (${st.lastError}); notice "${text}"`);
  assert(st.loaded === 'corrupt', `detected (${JSON.stringify(st)})`);
  assert(aside?.problem && aside.record.lab.world.time === -5, 'the damaged record is kept aside, not destroyed');
  assert(text && text.length > 10, 'a notice tells the learner');
  assert(Math.abs(r0.containers['beaker-250'].volume_mL - 150) < 0.01, 'the lab starts fresh');
  assert(r1.time_s > r0.time_s, 'and runs');
  await clearSaves(page);
  assert(errors.length === 0, `no console errors (warnings only): ${errors}`);
}

export async function fullQuotaIsReported({ context, url }) {
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  await page.addInitScript(() => {
    IDBObjectStore.prototype.put = () => {
      throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    };
  });
  await page.goto(`${url}?autosave=on`);
  await page.waitForFunction(() => window.meniscus !== undefined);
  await page.evaluate(() => window.meniscus.ready);
  await page.waitForFunction(() => window.meniscusAutosave.status().failures > 0, null, { timeout: 10_000 });
  const st = await status(page);
  const text = await notice(page);
  const r0 = await report(page);
  await page.keyboard.press('t'); // the lab still answers
  await page.waitForTimeout(4000); // another save fails quietly
  const r1 = await report(page);
  const st1 = await status(page);
  console.log(`     full quota: ${st1.failures} failed saves (${st.lastError}); notice "${text}"; model ${r0.time_s.toFixed(1)} → ${r1.time_s.toFixed(1)} s`);
  assert(/Quota/.test(st.lastError ?? ''), 'the quota error was caught');
  assert(text && text.length > 10, 'a notice reports it');
  assert(r1.time_s > r0.time_s + 1 && r1.totals.sourced_mL > r0.totals.sourced_mL, 'the lab keeps running (the tap ran)');
  assert(errors.length === 0, `no console errors: ${errors}`);
  await page.close();
}

export async function resetAsksFirst({ context, url }) {
  const { page, errors } = await openLab(context, url);
  const d = await page.evaluate(() => window.meniscus.clientPoint('dropper-naoh', 0.03));
  const b = await page.evaluate(() => window.meniscus.worldPoint('beaker-100', 0));
  const over = await page.evaluate(([x, z]) => window.meniscus.clientOf(x, 0.18, z), [b.x, b.z + 0.5]);
  await page.mouse.move(d.x, d.y);
  await page.mouse.down();
  await page.mouse.move(over.x, over.y, { steps: 6 });
  await page.mouse.up();
  const hang = await page.evaluate(() => window.meniscus.clientPoint('dropper-naoh', 0.03));
  for (let i = 0; i < 4; i++) await page.mouse.click(hang.x, hang.y);
  const changed = await waitReport(page, (r) => r.totals.in_flight_mL < 1e-9 && r.totals.sourced_mL > 0.15, 8000);
  await page.click('#reset');
  await page.waitForSelector('.confirm-box', { state: 'visible', timeout: 3000 });
  await page.click('#confirm-cancel');
  await page.waitForTimeout(300);
  const kept = await report(page);
  assert(Math.abs(kept.containers['beaker-100'].volume_mL - changed.containers['beaker-100'].volume_mL) < 0.01, 'Cancel keeps the bench as it is');
  await page.keyboard.press('Backspace');
  await page.waitForSelector('.confirm-box', { state: 'visible', timeout: 3000 });
  await page.click('#confirm-ok');
  await page.waitForTimeout(400);
  const reset = await report(page);
  console.log(`     reset: 100 mL beaker ${changed.containers['beaker-100'].volume_mL.toFixed(2)} mL → ${reset.containers['beaker-100'].volume_mL.toFixed(2)} mL after confirming`);
  assert(Math.abs(reset.containers['beaker-100'].volume_mL - 30) < 1e-6, 'confirmed, the bench goes back to its start');
  assert(!(await page.isVisible('.confirm-box')), 'the dialog closed');
  assert(errors.length === 0, `no console errors: ${errors}`);
}
