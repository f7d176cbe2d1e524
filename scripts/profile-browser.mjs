#!/usr/bin/env node
// Where the app's per-frame JS goes: loads the lab in headless Chromium, records a CPU profile
// (Chrome DevTools Protocol, 100 µs sampling) over the bench's scripted pour and stir, and
// prints the functions with the most self time, from an unminified build so the names read.
//   node scripts/profile-browser.mjs [--quality=low|medium|high] [--top=40] [--out=FILE.cpuprofile]
// Builds into $MENISCUS_DIST (default dist-profile/) with --minify false. Units: ms of samples.

import { execFileSync } from 'node:child_process';
import { existsSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';

const argv = process.argv.slice(2);
const opt = (k, d) => argv.find((a) => a.startsWith(`--${k}=`))?.slice(k.length + 3) ?? d;
const quality = opt('quality', 'low');
const top = Number(opt('top', '40'));
const out = opt('out', '');

process.env.MENISCUS_DIST ??= 'dist-profile';
const { glArgs, launch, repo, requireChromium, serveDist } = await import('./browser-env.mjs');
const { pourAndStir, setQuality } = await import('./bench-script.mjs');
requireChromium();
const dist = resolve(repo, process.env.MENISCUS_DIST);
if (!existsSync(join(dist, 'index.html')) || argv.includes('--rebuild'))
  execFileSync(process.execPath, [join(repo, 'node_modules', 'vite', 'bin', 'vite.js'), 'build', '--logLevel', 'warn', '--minify', 'false', '--outDir', dist, '--emptyOutDir'], { cwd: repo, stdio: 'inherit' });

const { server, url } = await serveDist();
const browser = await launch(glArgs());
try {
  const page = await browser.context.newPage();
  await page.setViewportSize({ width: 1280, height: 720 });
  await setQuality(page, url, quality);
  await page.goto(`${url}?autosave=off`);
  await page.waitForFunction(() => window.meniscus !== undefined);
  await page.evaluate(() => window.meniscus.ready);
  await page.waitForTimeout(2000);
  const cdp = await browser.context.newCDPSession(page);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
  await cdp.send('Profiler.start');
  await pourAndStir(page);
  const { profile } = await cdp.send('Profiler.stop');
  if (out) writeFileSync(out, JSON.stringify(profile));
  const dtById = new Map();
  for (let i = 0; i < profile.samples.length; i++) dtById.set(profile.samples[i], (dtById.get(profile.samples[i]) ?? 0) + profile.timeDeltas[i] / 1000);
  const self = new Map();
  let total = 0;
  for (const n of profile.nodes) {
    const ms = dtById.get(n.id) ?? 0;
    total += ms;
    const f = n.callFrame;
    const key = `${f.functionName || '(anonymous)'}  ${f.url.split('/').pop()}:${f.lineNumber + 1}`;
    self.set(key, (self.get(key) ?? 0) + ms);
  }
  const rows = [...self].sort((a, b) => b[1] - a[1]).slice(0, top);
  console.log(`quality ${quality}: ${total.toFixed(0)} ms sampled`);
  for (const [k, ms] of rows) console.log(`${ms.toFixed(1).padStart(8)} ms ${((100 * ms) / total).toFixed(1).padStart(5)} %  ${k}`);
} finally {
  await browser.close();
  server.close();
}
