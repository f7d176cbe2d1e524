#!/usr/bin/env node
// `npm run soak -- [--minutes 30] [--warmup M] [--every S] [--gl=…]`: the built
// app in headless Chromium under ?ea, driven through a scripted loop with the real mouse and
// keyboard (pour the 250 mL beaker into the 100 mL one, stir with the rod, add drops, Reset and
// confirm), sampled every S seconds after a forced GC: the JS heap (CDP Runtime.getHeapUsage),
// DOM counters (Memory.getDOMCounters: nodes, JS event listeners), the app's listener count
// (?ea's counted addEventListener) and renderer.info.memory (geometries, textures). Prints the
// figures as JSON (also artifacts/soak.json). Fails if the heap (median of three samples) grows more than 5% after the
// warm-up, or listeners, geometries or textures grow (DOM nodes are reported: the notebook
// keeps a row per action).

import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { ensureBuild, glArgs, launch, repo, requireChromium, serveDist } from './browser-env.mjs';

const { values } = parseArgs({ options: { minutes: { type: 'string', default: '30' }, warmup: { type: 'string' }, every: { type: 'string', default: '30' }, gl: { type: 'string', default: 'auto' } } });
const minutes = Number(values.minutes);
const warmup = values.warmup === undefined ? Math.min(3, minutes / 5) : Number(values.warmup);
const every = Number(values.every);
if (!(minutes > 0) || !(warmup >= 0 && warmup < minutes) || !(every >= 5)) {
  console.error('usage: npm run soak -- [--minutes M] [--warmup M (< minutes)] [--every S (≥ 5)] [--gl=swiftshader|llvmpipe]');
  process.exit(2);
}
const HEAP_LIMIT = 0.05;
const GRAB_H = 0.095 * 0.6;

requireChromium();
ensureBuild();
const { server, url } = await serveDist();
const browser = await launch(glArgs(values.gl === 'llvmpipe' ? 'mesa' : values.gl));
const page = await browser.context.newPage();
const errors = [];
page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
await page.setViewportSize({ width: 1024, height: 640 });
await page.goto(`${url}?ea&autosave=off`);
await page.waitForFunction(() => window.meniscus !== undefined && window.meniscusDebug !== undefined, null, { timeout: 30_000 });
await page.evaluate(() => window.meniscus.ready);
const cdp = await browser.context.newCDPSession(page);
await cdp.send('HeapProfiler.enable');

const ev = (f, arg) => page.evaluate(f, arg);
async function drag(from, to, steps = 8) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps });
}
async function pour() {
  const grab = await ev((h) => window.meniscus.clientPoint('beaker-250', h), GRAB_H - 0.01);
  const b = await ev(() => window.meniscus.worldPoint('beaker-100', 0));
  const to = await ev(([x, z, h]) => window.meniscus.clientOf(x - 0.068, 0.12 + h, z), [b.x, b.z + 0.5, GRAB_H]);
  await drag(grab, to);
  for (let i = 0; i < 8; i++) {
    await page.mouse.wheel(0, 50);
    await page.waitForTimeout(150);
  }
  await page.waitForTimeout(1500);
  for (let i = 0; i < 10; i++) await page.mouse.wheel(0, -100);
  await page.waitForTimeout(600);
  await page.mouse.up();
}
async function stir() {
  const rod = await ev(() => window.meniscus.clientPoint('rod', 0));
  const c = await ev(() => window.meniscus.worldPoint('beaker-250', 0));
  const pt = (a) => ev(([x, z, t]) => window.meniscus.clientOf(x + 0.025 * Math.cos(t), 0.1, z + 0.025 * Math.sin(t)), [c.x, c.z + 0.5, a]);
  await drag(rod, await pt(0));
  for (let a = 0; a < 4 * Math.PI; a += 0.4) {
    const p = await pt(a);
    await page.mouse.move(p.x, p.y);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
}
async function drops() {
  const d = await ev(() => window.meniscus.clientPoint('dropper-naoh', 0.03));
  const b = await ev(() => window.meniscus.worldPoint('beaker-100', 0));
  const over = await ev(([x, z]) => window.meniscus.clientOf(x, 0.18, z), [b.x, b.z + 0.5]);
  await drag(d, over, 6);
  await page.mouse.up();
  const hang = await ev(() => window.meniscus.clientPoint('dropper-naoh', 0.03));
  for (let i = 0; i < 3; i++) {
    await page.mouse.click(hang.x, hang.y);
    await page.waitForTimeout(100);
  }
}
async function reset() {
  await page.keyboard.press('Backspace');
  await page.waitForSelector('#confirm-ok', { state: 'visible', timeout: 3000 });
  // the keyboard, not page.click: Playwright's click adds its own hit-test listeners to the page
  await page.keyboard.press('Tab');
  await page.keyboard.press('Enter');
  await page.waitForTimeout(300);
}

async function sample(phase) {
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  const heap = await cdp.send('Runtime.getHeapUsage');
  const dom = await cdp.send('Memory.getDOMCounters');
  const app = await ev(async () => ({ listeners: window.meniscusDebug.listeners().live, gpu: window.meniscusDebug.gpu(), particles: window.meniscus.particles(), t: window.meniscus.report().time_s, ea: await window.meniscusDebug.status() }));
  return { at_min: +((Date.now() - t0) / 60_000).toFixed(2), phase, heap_MB: +(heap.usedSize / 1048576).toFixed(3), dom_nodes: dom.nodes, js_listeners: dom.jsEventListeners, app_listeners: app.listeners, geometries: app.gpu.geometries, textures: app.gpu.textures, programs: app.gpu.programs, particles: app.particles, model_s: +app.t.toFixed(1), ea_failure: app.ea.failure };
}

const t0 = Date.now();
const samples = [];
let cycles = 0;
let nextSample = 0;
const steps = [pour, stir, drops, reset];
while (Date.now() - t0 < minutes * 60_000 && !errors.length) {
  for (const s of steps) {
    try {
      await s();
    } catch (e) {
      errors.push(`soak step ${s.name}: ${e.message}`);
      break;
    }
  }
  cycles++;
  if (Date.now() - t0 >= nextSample) {
    const sm = await sample(Date.now() - t0 < warmup * 60_000 ? 'warmup' : 'measure');
    samples.push(sm);
    console.log(`  ${sm.at_min.toFixed(1)} min (${sm.phase}): heap ${sm.heap_MB} MB, listeners ${sm.js_listeners} (app ${sm.app_listeners}), nodes ${sm.dom_nodes}, geometries ${sm.geometries}, textures ${sm.textures}, particles ${sm.particles}`);
    if (sm.ea_failure) errors.push(`?ea: ${JSON.stringify(sm.ea_failure)}`);
    nextSample = Date.now() - t0 + every * 1000;
  }
}
samples.push(await sample('measure'));
await browser.close();
server.close();

const measured = samples.filter((s) => s.phase === 'measure');
const base = measured[0];
const last = measured.slice(-3);
const medianOf = (list, k) => list.map((s) => s[k]).sort((a, b) => a - b)[Math.floor(list.length / 2)];
const median = (k) => medianOf(last, k);
// the heap is judged median against median: the first three samples after the warm-up, the last three
const heapBase = base ? medianOf(measured.slice(0, 3), 'heap_MB') : 0;
const growth = base ? (median('heap_MB') - heapBase) / heapBase : 0;
const grew = (k) => (base ? Math.max(...last.map((s) => s[k])) > base[k] : false);
const problems = [];
if (!base || measured.length < 2) problems.push('too short: fewer than two samples after the warm-up');
if (growth > HEAP_LIMIT) problems.push(`JS heap grew ${(growth * 100).toFixed(1)}% after the warm-up (limit ${HEAP_LIMIT * 100}%)`);
// DOM nodes are reported, not judged: the lab notebook keeps a row per action, by design
for (const k of ['js_listeners', 'app_listeners', 'geometries', 'textures']) if (grew(k)) problems.push(`${k} grew: ${base[k]} → ${Math.max(...last.map((s) => s[k]))}`);
problems.push(...errors);
const result = {
  minutes: +((Date.now() - t0) / 60_000).toFixed(2),
  warmup_min: warmup,
  cycles,
  heap_MB: { after_warmup_median: heapBase, end_median: median('heap_MB'), growth_pct: +(growth * 100).toFixed(2), max: Math.max(...samples.map((s) => s.heap_MB)) },
  listeners: { after_warmup: base?.js_listeners, end: last.at(-1)?.js_listeners, app_after_warmup: base?.app_listeners, app_end: last.at(-1)?.app_listeners },
  gpu: { geometries: [base?.geometries, last.at(-1)?.geometries], textures: [base?.textures, last.at(-1)?.textures], programs: [base?.programs, last.at(-1)?.programs] },
  dom_nodes: [base?.dom_nodes, last.at(-1)?.dom_nodes],
  passed: problems.length === 0,
  problems,
  samples,
};
mkdirSync(join(repo, 'artifacts'), { recursive: true });
writeFileSync(join(repo, 'artifacts', 'soak.json'), JSON.stringify(result, null, 2));
console.log(JSON.stringify({ ...result, samples: undefined }, null, 2));
process.exit(result.passed ? 0 : 1);
