#!/usr/bin/env node
// Browser benchmark: loads the lab in headless Chromium, runs a scripted pour (mouse drag +
// wheel tilt) and a stir (the rod dragged in circles in the 250 mL beaker), then reports
// sim+JS ms per frame (median, p95: performance.now() around input → world.advance → view
// sync in the page), frame time, time to first frame and the gzipped JS size.
//   node scripts/bench-browser.mjs [--json] [--gl=auto|swiftshader|llvmpipe|both] [--particles] [--quality=low,medium,high] [--viewport=WxH] [--cpu-throttle=N]
// The pour and stir on the 90 Hz frame clock runs twice: at this machine's speed and with the
// page's CPU throttled N× (CDP Emulation.setCPUThrottlingRate, default 3: a standalone headset's
// CPU is about 3× slower than a desktop core), reporting per frame main_js_ms (everything the
// page's main thread does for a frame: input, the model's steps while they run in the page,
// view sync, HUD, access, the worker's messages) and model_ms (the model's own time per frame: on
// its worker, or its steps while it runs in the page). CDP's throttle slows the page's main
// thread; a dedicated worker's thread is a separate target it does not reach, so the throttled
// run also opens the lab with ?modelslow=N: the worker busy-waits after each frame until the
// frame's work has taken N times as long, as a core N times slower would.
// Each run is made at each quality level (the preference is set before the load) and
// adds: quality, draw_calls and triangles (renderer.info, the most seen during the pour), and
// stream_js_ms_median (the stream's own JS per frame, StreamMesh.sync, with
// the tap at 12 000 particles/s, about 2600 in flight; bench/stream.ts measures 5000 in Node).
// CPU renderers (SwiftShader, llvmpipe): frame rates here are not a headset's.

import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { pourAndStir, setQuality } from './bench-script.mjs';
import { distDir, ensureBuild, glArgs, launch, requireChromium, serveDist } from './browser-env.mjs';

const argv = process.argv.slice(2);
const json = argv.includes('--json');
const glOpt = argv.find((a) => a.startsWith('--gl='))?.slice(5) ?? 'auto';
const qualities = (argv.find((a) => a.startsWith('--quality='))?.slice(10) ?? 'low,medium,high').split(',');
// --viewport=WxH (default 1280x720): a small one shows how much of the JS time here is the CPU
// rasterizer's threads competing with the page for this machine's cores
const [vw, vh] = (argv.find((a) => a.startsWith('--viewport='))?.slice(11) ?? '1280x720').split('x').map(Number);
const throttle = Number(argv.find((a) => a.startsWith('--cpu-throttle='))?.slice(15) ?? 3);
if (!(throttle >= 1)) {
  console.error(`bench-browser: --cpu-throttle: expected a number ≥ 1, got ${argv.find((a) => a.startsWith('--cpu-throttle='))?.slice(15)}`);
  process.exit(2);
}
const log = (...a) => json || console.log(...a);

requireChromium();
ensureBuild();

function jsSize() {
  const dir = join(distDir, 'assets');
  let all = 0;
  let initial = 0;
  // what the lab page loads up front: the scripts index.html names (entry and modulepreloads);
  // IWER (?xr=emulate), the VR models, the glTF loader and RoomEnvironment load later
  const first = new Set([...readFileSync(join(distDir, 'index.html'), 'utf8').matchAll(/assets\/([^"]+\.js)/g)].map((m) => m[1]));
  for (const f of readdirSync(dir).filter((x) => x.endsWith('.js'))) {
    const gz = gzipSync(readFileSync(join(dir, f)), { level: 9 }).length;
    all += gz;
    if (first.has(f)) initial += gz;
  }
  return { js_gzip_kB: +(initial / 1024).toFixed(1), js_gzip_with_iwer_kB: +(all / 1024).toFixed(1) }; // the second: every chunk
}

/** The most draw calls and triangles over a few frames now. */
async function drawLoad(page, into) {
  for (let i = 0; i < 4; i++) {
    const q = await page.evaluate(() => window.meniscus.quality());
    into.draw_calls = Math.max(into.draw_calls, q.draw_calls);
    into.triangles = Math.max(into.triangles, q.triangles);
    into.level = q.level;
    await page.waitForTimeout(60);
  }
}

/**
 * Runs `fn` under a performance trace and returns each thread's own CPU time per frame, ms,
 * from the lab's marks (?marks: src/app/trace-marks.ts): on the page's main thread, a frame's
 * work plus the worker's messages handled since the frame before; on the model's worker, each
 * frame's work. The trace's thread clock leaves out the time the thread was not running: on this
 * machine, mostly llvmpipe's raster threads and the other thread taking its two cores.
 */
async function cpuPerFrame(page, fn) {
  const cdp = await page.context().newCDPSession(page);
  const events = [];
  cdp.on('Tracing.dataCollected', (e) => {
    for (const ev of e.value) if (ev.name === 'TimeStamp' && ev.args?.data?.message?.startsWith('meniscus:')) events.push(ev);
  });
  const complete = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
  await cdp.send('Tracing.start', { traceConfig: { includedCategories: ['devtools.timeline'] }, transferMode: 'ReportEvents' });
  await fn();
  await cdp.send('Tracing.end');
  await complete;
  await cdp.detach();
  events.sort((a, b) => a.ts - b.ts);
  const main = [];
  const model = [];
  const open = new Map();
  let messages = 0;
  for (const e of events) {
    const name = e.args.data.message;
    const key = `${e.tid}:${name.replace(/-end$/, '')}`;
    if (!name.endsWith('-end')) {
      open.set(key, e.tts);
      continue;
    }
    const from = open.get(key);
    open.delete(key);
    if (from === undefined || e.tts === undefined) continue;
    const ms = (e.tts - from) / 1000;
    if (name === 'meniscus:message-end') messages += ms;
    else if (name === 'meniscus:frame-end') {
      main.push(ms + messages);
      messages = 0;
    } else if (name === 'meniscus:model-end') model.push(ms);
  }
  const q = (v, p) => {
    const s = [...v].sort((a, b) => a - b);
    return s.length ? +s[Math.min(s.length - 1, Math.floor(p * s.length))].toFixed(2) : null;
  };
  return { main_median: q(main, 0.5), main_p95: q(main, 0.95), model_median: q(model, 0.5), model_p95: q(model, 0.95), frames: main.length };
}

/** One run's per-frame figures, `prefix`ed: each thread's CPU time (cpuPerFrame) and its wall clock (the page's stats). */
function perFrame(prefix, cpu, wall) {
  return {
    [`${prefix}main_js_ms_median`]: cpu.main_median,
    [`${prefix}main_js_ms_p95`]: cpu.main_p95,
    [`${prefix}model_ms_median`]: cpu.model_median,
    [`${prefix}model_ms_p95`]: cpu.model_p95,
    [`${prefix}main_js_wall_ms_median`]: +wall.js_ms_median.toFixed(2),
    [`${prefix}main_js_wall_ms_p95`]: +wall.js_ms_p95.toFixed(2),
    [`${prefix}model_wall_ms_median`]: +wall.model_ms_median.toFixed(2),
    [`${prefix}model_wall_ms_p95`]: +wall.model_ms_p95.toFixed(2),
  };
}

async function run(kind, quality) {
  const { server, url } = await serveDist();
  const browser = await launch(glArgs(kind === 'llvmpipe' ? 'mesa' : kind));
  try {
    const page = await browser.context.newPage();
    await page.setViewportSize({ width: vw, height: vh });
    await setQuality(page, url, quality);
    const load = { draw_calls: 0, triangles: 0, level: '' };
    const t0 = Date.now();
    await page.goto(`${url}?autosave=off`);
    await page.waitForFunction(() => window.meniscus !== undefined);
    await page.evaluate(() => window.meniscus.ready);
    const loadToFirstFrame = Date.now() - t0;
    const renderer = await page.evaluate(() => window.meniscus.renderer());
    // idle 2 s
    await page.waitForTimeout(2000);
    const idle = await page.evaluate(() => window.meniscus.stats());
    await pourAndStir(page, (p) => drawLoad(p, load));
    const stats = await page.evaluate(() => window.meniscus.stats());
    const rep = await page.evaluate(() => window.meniscus.report());
    // the same pour and stir on a 90 Hz frame clock (?frameclock=90: each frame advances 1/90 s
    // whatever this renderer's frame rate), so sim+JS per frame is measured at a headset's rate
    await page.goto(`${url}?autosave=off&frameclock=90&marks`);
    await page.waitForFunction(() => window.meniscus !== undefined);
    await page.evaluate(() => window.meniscus.ready);
    await page.waitForTimeout(1000);
    const cpu = await cpuPerFrame(page, () => pourAndStir(page));
    const at90 = await page.evaluate(() => window.meniscus.stats());
    const modelThread = await page.evaluate(() => window.meniscus.modelThread());
    const rep90 = await page.evaluate(() => window.meniscus.report());
    // the same again with the page's CPU throttled (the throttle holds across navigations)
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: throttle });
    await page.goto(`${url}?autosave=off&frameclock=90&marks&modelslow=${throttle}`);
    await page.waitForFunction(() => window.meniscus !== undefined);
    await page.evaluate(() => window.meniscus.ready);
    await page.waitForTimeout(1000);
    const slowCpu = await cpuPerFrame(page, () => pourAndStir(page));
    const slow = await page.evaluate(() => window.meniscus.stats());
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
    // the stream at ~5000 particles in flight: the tap at 12 000 particles/s into the sink (the most ?stress allows)
    await page.goto(`${url}?stress=12000&autosave=off`);
    await page.waitForFunction(() => window.meniscus !== undefined);
    await page.evaluate(() => window.meniscus.ready);
    await page.waitForTimeout(5000);
    const st = await page.evaluate(() => window.meniscus.stream(0));
    const inFlight = await page.evaluate(() => window.meniscus.particles());
    const budget = quality === 'low' ? { draw_calls: 60, triangles: 100_000 } : { draw_calls: 150, triangles: 300_000 };
    return {
      quality,
      quality_in_effect: load.level,
      draw_calls: load.draw_calls,
      triangles: load.triangles,
      draw_budget_met: load.draw_calls <= budget.draw_calls && load.triangles <= budget.triangles,
      stream_js_ms_median: +st.js_ms_median.toFixed(3),
      stream_js_ms_p95: +st.js_ms_p95.toFixed(3),
      stream_particles: inFlight,
      renderer,
      viewport: `${vw}x${vh}`,
      idle_fps: +(1000 / Math.max(1, idle.frame_ms_median)).toFixed(1),
      sim_js_ms_median: +stats.js_ms_median.toFixed(2),
      sim_js_ms_p95: +stats.js_ms_p95.toFixed(2),
      // the split: the app's own JS (input, view sync, HUD) and the model's fixed steps
      app_js_ms_median: +stats.view_ms_median.toFixed(2),
      app_js_ms_p95: +stats.view_ms_p95.toFixed(2),
      world_steps_per_frame_median: stats.steps_per_frame_median,
      world_step_ms_median: +rep.diagnostics.step_ms_median.toFixed(2),
      // sim+JS for a 60 Hz display (one frame = 2 steps of 1/120 s)
      sim_js_ms_at_60hz_est: +(stats.view_ms_median + 2 * rep.diagnostics.step_ms_median).toFixed(2),
      // measured on the 90 Hz frame clock (the budget was 2 ms): median and p95 of sim+JS,
      // the app's share, and the model's steps per frame (4/3 on average)
      sim_js_ms_at_90hz_median: +at90.js_ms_median.toFixed(2),
      sim_js_ms_at_90hz_p95: +at90.js_ms_p95.toFixed(2),
      app_js_ms_at_90hz_median: +at90.view_ms_median.toFixed(2),
      world_step_ms_at_90hz_median: +rep90.diagnostics.step_ms_median.toFixed(2),
      // per 90 Hz frame: the page's main thread and the model's share, unthrottled and throttled
      // each thread's own CPU time (the trace's thread clock between the lab's marks), and
      // beside it the wall clock (performance.now() in the page and the worker), which also holds
      // the time the thread waited for a core while llvmpipe's raster threads had them
      model_thread: modelThread,
      traced_frames: cpu.frames,
      ...perFrame('', cpu, at90),
      cpu_throttle: throttle,
      ...perFrame('throttled_', slowCpu, slow),
      frame_ms_median: +stats.frame_ms_median.toFixed(1),
      frame_ms_p95: +stats.frame_ms_p95.toFixed(1),
      fps_median: +(1000 / Math.max(1, stats.frame_ms_median)).toFixed(1),
      // from the lab's construction, and from the page's navigation (the earlier budget: 2 s)
      first_frame_ms: Math.round(stats.first_frame_ms),
      first_frame_since_navigation_ms: Math.round(stats.first_frame_since_navigation_ms),
      load_to_first_frame_ms: loadToFirstFrame,
      frames: stats.frames,
      poured_mL: +(rep.containers['beaker-100'].volume_mL - 30).toFixed(1),
      drift_mL: rep.totals.drift_mL,
    };
  } finally {
    await browser.close();
    server.close();
  }
}

/** --particles: the faucet streams ~15 000 particles/s into the sink (about 4–5 k in flight);
 * compares one Points draw with an InstancedMesh of quads on the same renderer. */
async function particleRun(kind, renderer) {
  const { server, url } = await serveDist();
  const browser = await launch(glArgs(kind === 'llvmpipe' ? 'mesa' : kind));
  try {
    const page = await browser.context.newPage();
    await page.setViewportSize({ width: 1280, height: 720 });
    await page.goto(`${url}?stress=15000&particles=${renderer}&autosave=off`);
    await page.waitForFunction(() => window.meniscus !== undefined);
    await page.evaluate(() => window.meniscus.ready);
    await page.waitForTimeout(4000);
    const s = await page.evaluate(() => window.meniscus.stats());
    const n = await page.evaluate(() => window.meniscus.particles());
    return { gl: kind, particles_renderer: renderer, particles_in_flight: n, frame_ms_median: +s.frame_ms_median.toFixed(1), fps: +(1000 / s.frame_ms_median).toFixed(1), app_js_ms_median: +s.view_ms_median.toFixed(2) };
  } finally {
    await browser.close();
    server.close();
  }
}

const kinds = glOpt === 'both' ? ['swiftshader', 'llvmpipe'] : [glOpt];
if (argv.includes('--particles')) {
  const rows = [];
  for (const k of kinds) for (const r of ['points', 'instanced']) rows.push(await particleRun(k, r));
  console.log(json ? JSON.stringify(rows, null, 2) : rows.map((r) => JSON.stringify(r)).join('\n'));
  process.exit(0);
}
const results = [];
for (const k of kinds) {
  for (const q of qualities) {
    log(`running (${k}, quality ${q}) …`);
    results.push({ gl: k, ...(await run(k, q)) });
  }
}
const out = {
  ...jsSize(),
  targets: {
    main_js_ms: { median: 1.5, p95: 4 },
    throttled_main_js_ms: { median: 5, p95: 11 },
    throttled_model_ms: { median: 8 },
    first_frame_since_navigation_ms: 1500,
    js_gzip_kB: 400,
  },
  earlier_targets: { sim_js_ms: 2, first_frame_ms: 2000, js_gzip_kB: 450, stream_js_ms: 1, high: { draw_calls: 150, triangles: 300_000 }, low: { draw_calls: 60, triangles: 100_000 } },
  runs: results,
};
if (json) console.log(JSON.stringify(out, null, 2));
else {
  console.log(`JS ${out.js_gzip_kB} kB gzipped (${out.js_gzip_with_iwer_kB} kB with IWER)`);
  for (const r of results) {
    console.log(`${r.gl} (${r.quality}): ${r.renderer}\n  ${r.draw_calls} draw calls, ${r.triangles} triangles; stream JS ${r.stream_js_ms_median} ms at ${r.stream_particles} particles\n  sim+JS ${r.sim_js_ms_median} ms median, ${r.sim_js_ms_p95} ms p95 (app ${r.app_js_ms_median} ms + ${r.world_steps_per_frame_median} world steps of ${r.world_step_ms_median} ms); on a 90 Hz frame clock sim+JS ${r.sim_js_ms_at_90hz_median} ms median (app ${r.app_js_ms_at_90hz_median} ms), ${r.sim_js_ms_at_90hz_p95} ms p95; frame ${r.frame_ms_median} ms (${r.fps_median} fps, idle ${r.idle_fps} fps); first frame ${r.first_frame_since_navigation_ms} ms after navigation (${r.first_frame_ms} ms after the lab was built)\n  per 90 Hz frame, CPU time: main thread ${r.main_js_ms_median} ms median, ${r.main_js_ms_p95} ms p95 (the model ${r.model_ms_median} / ${r.model_ms_p95} ms, on the ${r.model_thread} thread); CPU throttled ${r.cpu_throttle}×: main thread ${r.throttled_main_js_ms_median} / ${r.throttled_main_js_ms_p95} ms, the model ${r.throttled_model_ms_median} / ${r.throttled_model_ms_p95} ms
  wall clock: main thread ${r.main_js_wall_ms_median} / ${r.main_js_wall_ms_p95} ms (the model ${r.model_wall_ms_median} / ${r.model_wall_ms_p95}); throttled ${r.throttled_main_js_wall_ms_median} / ${r.throttled_main_js_wall_ms_p95} ms (the model ${r.throttled_model_wall_ms_median} / ${r.throttled_model_wall_ms_p95})`);
  }
}
