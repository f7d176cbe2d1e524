#!/usr/bin/env node
// `npm run fuzz -- --minutes M --seed N [--rate R] [--mode desktop|xr|both] [--gl=…]`:
// runs the built app under ?fuzz&ea in headless Chromium (the production CSP, as the browser
// tests do), desktop input first and then the emulated Quest 3 (IWER) for the rest of the time.
// Fails (exit 1) on a broken invariant or any console error, printing the seed and writing the
// action log to artifacts/fuzz-<seed>-<mode>.json. At the end of each phase the log is written
// too and replayed headless (`meniscus replay`), which must hold every invariant and give the
// browser's totals (bit for bit as a rule; within 1e-12 of all the liquid, see replay.ts).

import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { ensureBuild, glArgs, launch, repo, requireChromium, serveDist } from './browser-env.mjs';

const { values } = parseArgs({
  options: { minutes: { type: 'string', default: '2' }, seed: { type: 'string' }, rate: { type: 'string', default: '30' }, mode: { type: 'string', default: 'both' }, gl: { type: 'string', default: 'auto' } },
});
const minutes = Number(values.minutes);
const seed = values.seed === undefined ? Math.floor(Math.random() * 2 ** 31) : Number(values.seed);
const rate = Number(values.rate);
if (!(minutes > 0 && minutes <= 24 * 60) || !Number.isInteger(seed) || seed < 0 || seed > 0xffffffff || !(rate >= 0.1 && rate <= 500) || !['desktop', 'xr', 'both'].includes(values.mode)) {
  console.error('usage: npm run fuzz -- [--minutes M (0 < M ≤ 1440)] [--seed N (0 … 2^32−1)] [--rate EVENTS_PER_S] [--mode desktop|xr|both] [--gl=swiftshader|llvmpipe]');
  process.exit(2);
}

requireChromium();
ensureBuild();
const artifacts = join(repo, 'artifacts');
mkdirSync(artifacts, { recursive: true });
const { server, url } = await serveDist();
const browser = await launch(glArgs(values.gl === 'llvmpipe' ? 'mesa' : values.gl));
const phases = values.mode === 'both' ? [['desktop', 2 / 3], ['xr', 1 / 3]] : [[values.mode, 1]];
console.log(`fuzz: seed ${seed}, ${minutes} min, ${rate} events/s, ${phases.map(([m]) => m).join(' then ')}`);

let failed = false;
for (const [mode, share] of phases) {
  if (failed) break;
  failed = !(await phase(mode, minutes * share * 60_000));
}
await browser.close();
server.close();
console.log(failed ? `fuzz: FAILED (seed ${seed})` : `fuzz: passed (seed ${seed}, ${minutes} min)`);
process.exit(failed ? 1 : 0);

async function phase(mode, ms) {
  const page = await browser.context.newPage();
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  const q = `?fuzz&ea&autosave=off&seed=${seed}&fuzzRate=${rate}${mode === 'xr' ? '&xr=emulate' : ''}`;
  await page.goto(url + q);
  try {
    await page.waitForFunction(() => window.meniscus !== undefined && window.meniscusDebug !== undefined, null, { timeout: 30_000 });
    await page.evaluate(() => window.meniscus.ready);
  } catch (e) {
    console.log(`  FAIL ${mode}: the lab did not start under ?fuzz&ea: ${e.message}\n    ${errors.join('\n    ')}`);
    return false;
  }
  const t0 = Date.now();
  let status;
  while (Date.now() - t0 < ms && !errors.length) {
    await page.waitForTimeout(Math.min(5000, ms - (Date.now() - t0)));
    status = await page.evaluate(() => window.meniscusDebug.status());
    if (status.failure) break;
  }
  await page.evaluate(() => window.meniscusDebug.stopFuzz());
  await page.waitForTimeout(500);
  // one evaluate, so the status, the log and the report are of the same step: the lab keeps
  // stepping between two evaluates, and a step count printed from an earlier one disagrees with
  // the log's (71 925 printed for a log of 71 934 steps)
  const seen = await page.evaluate(async () => ({ ...(await window.meniscusDebug.capture()), thread: window.meniscus.modelThread() }));
  status = seen.status;
  const { log, report } = seen;
  const file = join(artifacts, `fuzz-${seed}-${mode}.json`);
  writeFileSync(file, JSON.stringify(log));
  await page.close();
  const t = report.totals;
  console.log(
    `  ${mode} (the model on the ${seen.thread === 'worker' ? 'worker' : "page's"} thread): ${((Date.now() - t0) / 60_000).toFixed(1)} min, ${status.events} events, ${status.frames} steps (${report.time_s.toFixed(1)} s simulated), ${status.checks} checks (${status.gpuChecks} of GPU buffers); ` +
      `${t.in_containers_mL.toFixed(2)} mL in glass, ${t.spilled_mL.toFixed(2)} spilled, ${(t.drained_mL ?? 0).toFixed(2)} drained, drift ${t.drift_mL.toExponential(1)} mL; log ${file}`,
  );
  if (status.failure || errors.length) {
    console.log(`  FAIL ${mode} (seed ${seed}): ${status.failure ? `invariant ${status.failure.invariant} at step ${status.failure.frame}: ${status.failure.message}` : ''}`);
    for (const e of errors.slice(0, 20)) console.log(`    console error: ${e.slice(0, 2000)}`);
    console.log(`  action log: ${file}\n  replay it headless: npx meniscus replay ${file}\n  rerun: npm run fuzz -- --seed ${seed} --mode ${mode}`);
    return false;
  }
  // the log must replay headless: every invariant holding and the browser's totals, bit for bit
  let out;
  try {
    out = execFileSync(process.execPath, [join(repo, 'bin', 'meniscus.mjs'), 'replay', file, '--json'], { cwd: repo, encoding: 'utf8', maxBuffer: 1 << 26 });
  } catch (e) {
    console.log(`  FAIL ${mode} (seed ${seed}): the headless replay disagrees with the browser:\n${e.stdout ?? ''}${e.stderr ?? ''}`);
    return false;
  }
  const r = JSON.parse(out);
  console.log(`  replayed headless: ${r.steps} steps, totals match the browser ${r.bit_identical ? 'bit for bit' : `within 1e-12 of all the liquid (not bit for bit: ${JSON.stringify(r.totals_mL)})`}, every invariant held`);
  return true;
}
