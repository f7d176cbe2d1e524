// Pixel checks of how the lab looks: the poured stream is one continuous band,
// spills leave a wet patch. Screenshots are decoded with png.mjs; the stream's particles are
// read from window.meniscus.stream() to know where to look.
import { join } from 'node:path';
import { assert, openLab, openLabAt, report, waitReport } from './harness.mjs';
import { readPng } from './png.mjs';

const GRAB_H = 0.095 * 0.6; // beaker-250's grab point above its base, m

/** Lifts the 250 mL beaker with the mouse to `dx` m left of the 100 mL one and returns the page helpers. */
async function liftOver(page, dx = 0.068, up = 0.12, target = 'beaker-100') {
  const grab = await page.evaluate((h) => window.meniscus.clientPoint('beaker-250', h), GRAB_H - 0.01);
  const b100 = await page.evaluate((id) => window.meniscus.worldPoint(id, 0), target);
  const to = await page.evaluate(([x, z, h]) => window.meniscus.clientOf(x, h, z), [b100.x - dx, b100.z + 0.5, up + GRAB_H]);
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  assert((await page.evaluate(() => window.meniscus.held())) === 'beaker-250', 'picked up the 250 mL beaker');
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(grab.x + ((to.x - grab.x) * i) / 10, grab.y + ((to.y - grab.y) * i) / 10);
    await page.waitForTimeout(30);
  }
  await page.waitForTimeout(300);
}

/** Tilts with the wheel until the beaker's lip stream carries at least `mLs` mL/s. */
async function tiltToFlow(page, mLs, maxSteps = 24, wheel = 40) {
  let s = await page.evaluate(() => window.meniscus.stream(0));
  for (let i = 0; i < maxSteps && !((s.flows_mL_s['0'] ?? 0) >= mLs); i++) {
    await page.mouse.wheel(0, wheel);
    await page.waitForTimeout(250);
    s = await page.evaluate(() => window.meniscus.stream(0));
  }
  return s.flows_mL_s['0'] ?? 0;
}

const diff = (a, b) => Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2]));

/**
 * Follows the stream row by row in a screenshot from where it leaves the lip to the rim of the
 * glass it lands in: a row is covered when a pixel near the particles' path differs from the
 * background either side of it. Returns the rows, the longest uncovered run and the median width.
 */
function followStream(png, pts, yTop, yBottom) {
  const byRow = [...pts].sort((a, b) => a.cy - b.cy);
  const xAt = (y) => {
    let best = byRow[0];
    for (const p of byRow) if (Math.abs(p.cy - y) < Math.abs(best.cy - y)) best = p;
    return best.cx;
  };
  let gap = 0;
  let run = 0;
  let covered = 0;
  const widths = [];
  for (let y = Math.ceil(yTop); y <= Math.floor(yBottom); y++) {
    const x0 = xAt(y);
    const bgL = png.mean(x0 - 22, y, 0);
    const bgR = png.mean(x0 + 22, y, 0);
    let w = 0;
    for (let x = Math.round(x0 - 12); x <= Math.round(x0 + 12); x++) {
      const c = png.mean(x, y, 0);
      if (diff(c, bgL) > 22 && diff(c, bgR) > 22) w++;
    }
    if (w > 0) {
      covered++;
      widths.push(w);
      run = 0;
    } else gap = Math.max(gap, ++run);
  }
  widths.sort((a, b) => a - b);
  return { rows: Math.floor(yBottom) - Math.ceil(yTop) + 1, covered, gap, width: widths[Math.floor(widths.length / 2)] ?? 0 };
}

/** Zooms the desktop camera in with the wheel over empty space (above the bench). */
async function zoomIn(page, clicks) {
  await page.mouse.move(512, 90);
  for (let i = 0; i < clicks; i++) {
    await page.mouse.wheel(0, -100);
    await page.waitForTimeout(40);
  }
  await page.waitForTimeout(200);
}

export async function streamIsContinuousBand({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  await zoomIn(page, 4);
  await liftOver(page);
  const flow = await tiltToFlow(page, 4);
  assert(flow >= 3, `the lip stream reached a few mL/s (${flow.toFixed(1)} mL/s)`);
  await page.waitForTimeout(400);
  const file = join(artifacts, 'stream.png');
  const s = await page.evaluate(() => window.meniscus.stream(2000));
  await page.screenshot({ path: file });
  const png = readPng(file);
  const r = await report(page);
  const b100 = r.containers['beaker-100'];
  const rimY = (b100.position_mm[1] + 70) / 1000; // above the 100 mL beaker's rim (its glass lies behind the stream below)
  const pts = s.points.filter((p) => p.origin >= 0 && p.y > rimY + 0.01);
  assert(pts.length > 20, `particles in the stream above the target (${pts.length})`);
  const ys = pts.map((p) => p.cy).sort((a, b) => a - b);
  const yTop = ys[Math.floor(ys.length * 0.03)] + 6;
  const yBottom = ys[ys.length - 1];
  const band = followStream(png, pts, yTop, yBottom);
  const rPx = Math.max(...pts.map((p) => p.r));
  console.log(`     stream ${s.flows_mL_s['0'].toFixed(1)} mL/s: rows ${yTop.toFixed(0)}–${yBottom.toFixed(0)}, covered ${band.covered}/${band.rows}, longest gap ${band.gap} px, median width ${band.width} px (r ≤ ${(rPx * 1000).toFixed(1)} mm), ${s.drawn} drawn`);
  assert(band.rows > 40, `the stream spans more than 40 rows (${band.rows})`);
  assert(band.gap <= Math.max(2, band.width), `no gap (${band.gap} px) larger than the stream's width (${band.width} px)`);
  assert(band.covered / band.rows > 0.95, `the band covers the path (${band.covered}/${band.rows})`);
  await page.mouse.up();
}

export async function tricklesBeadIntoDropsAndSpillsLeaveAWetPatch({ context, url, artifacts }) {
  try {
    await trickleOntoTheBench(context, url, artifacts);
  } finally {
    const { page } = await openLabAt(context, url, 'auto');
    await page.close();
  }
}

async function trickleOntoTheBench(context, url, artifacts) {
  // medium pinned, so that the programs made before the pour are all there are (auto could step down mid-pour)
  const { page } = await openLabAt(context, url, 'medium');
  await page.waitForFunction(() => window.meniscus.quality().environment, null, { timeout: 20_000 });
  await page.waitForTimeout(500);
  const programs = (await page.evaluate(() => window.meniscus.quality())).programs;
  // pour onto the bench, well away from every glass: the drops splash and leave a wet patch
  await liftOver(page, 0.3, 0.1);
  const before = await report(page);
  const flow = await tiltToFlow(page, 0.2, 30);
  await page.waitForTimeout(300);
  const s = await page.evaluate(() => window.meniscus.stream(2000));
  for (let i = 0; i < 20; i++) {
    await page.mouse.wheel(0, -120);
    await page.waitForTimeout(30);
  }
  const after = await waitReport(page, (x) => x.totals.in_flight_mL < 0.02 && x.totals.spilled_mL > before.totals.spilled_mL + 0.5, 8000);
  await page.mouse.up();
  await page.waitForTimeout(600);
  await page.screenshot({ path: join(artifacts, 'wet-patch.png') });
  const s2 = await page.evaluate(() => window.meniscus.stream(0));
  console.log(`     spilled ${(after.totals.spilled_mL - before.totals.spilled_mL).toFixed(2)} mL at ${flow.toFixed(1)} mL/s; splashes ${s2.splashes}; wet ${s2.wet_mL.toFixed(2)} mL`);
  assert(s.points.length > 0, 'particles were in flight');
  assert(s2.splashes > 0, 'drops splashed where they landed');
  assert(s2.wet_mL > 0.3 * (after.totals.spilled_mL - before.totals.spilled_mL), `the spill left a wet patch (${s2.wet_mL.toFixed(2)} mL of ${(after.totals.spilled_mL - before.totals.spilled_mL).toFixed(2)})`);
  // the stream, the splashes and the wet patch were compiled after the first frame (LabView.warmShaders), not mid-pour
  const programsAfter = (await page.evaluate(() => window.meniscus.quality())).programs;
  console.log(`     shader programs: ${programs} before the pour, ${programsAfter} after`);
  assert(programs > 10 && programsAfter === programs, `no shader program was made during the pour (${programs} → ${programsAfter})`);
  await page.close();
}

const lum = (c) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];

/** the mean colour at the centre of a glass's free surface, a little in (what the eye sees looking down into it) */
async function surfaceColour(page, file, id) {
  const r = await report(page);
  const c = r.containers[id];
  const p = await page.evaluate(([i, h]) => window.meniscus.clientPoint(i, h), [id, c.level_mm / 1000 + 0.0025]);
  await page.screenshot({ path: file });
  return { colour: readPng(file).mean(p.x, p.y, 2), level: c.level_mm };
}

export async function deepGlassIsDarkerThanShallow({ context, url, artifacts }) {
  const { page } = await openLab(context, url);
  await page.waitForTimeout(800); // the first colour solves
  const deep = await surfaceColour(page, join(artifacts, 'deep.png'), 'beaker-250');
  // pour most of the copper sulfate into the waste beaker, then set the beaker back in its place
  const home = await page.evaluate((h) => window.meniscus.clientPoint('beaker-250', h), GRAB_H - 0.01);
  await liftOver(page, -0.1, 0.12, 'waste');
  for (let i = 0; i < 30 && (await report(page)).containers['beaker-250'].volume_mL > 30; i++) {
    await page.mouse.wheel(0, 60);
    await page.waitForTimeout(300);
  }
  await waitReport(page, (x) => x.containers['beaker-250'].volume_mL < 30, 15_000);
  for (let i = 0; i < 30; i++) {
    await page.mouse.wheel(0, -120);
    await page.waitForTimeout(30);
  }
  await page.waitForTimeout(500);
  const at = await page.evaluate((h) => window.meniscus.clientPoint('beaker-250', h), GRAB_H - 0.01);
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(at.x + ((home.x - at.x) * i) / 10, at.y + ((home.y - at.y) * i) / 10);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
  await waitReport(page, (x) => x.totals.in_flight_mL < 0.02, 5000);
  await page.waitForTimeout(1500); // the surface settles
  const shallow = await surfaceColour(page, join(artifacts, 'shallow.png'), 'beaker-250');
  console.log(`     CuSO4 seen from above: ${deep.level.toFixed(0)} mm deep ${deep.colour.map(Math.round)} (luminance ${lum(deep.colour).toFixed(0)}), ${shallow.level.toFixed(0)} mm ${shallow.colour.map(Math.round)} (${lum(shallow.colour).toFixed(0)})`);
  assert(deep.level > 2 * shallow.level, `the glass was emptied to under half its depth (${deep.level} → ${shallow.level} mm)`);
  assert(lum(deep.colour) < lum(shallow.colour) - 12, 'the deep glass is darker than the shallow one of the same solution');
  assert(deep.colour[2] > deep.colour[0] + 40, `the deep one is still blue (${deep.colour})`);
}

/**
 * Across the silhouette of an empty glass: the largest colour difference between a pixel on
 * the glass near its edge and the background just outside it, along one screen row.
 */
function edgeContrast(png, xEdge, y, outward) {
  const bg = png.mean(xEdge + outward * 7, y, 1);
  let best = 0;
  for (let k = -5; k <= 1; k++) best = Math.max(best, diff(png.mean(xEdge + outward * k, y, 0), bg));
  return { best, bg };
}

export async function glassEdgeIsVisibleAgainstBenchAndWall({ context, url, artifacts }) {
  // at high the silhouette is traced through the wall (src/view/glass-material.ts); at medium and
  // low a dark line stands for it: either way the edge must stand out
  try {
    for (const level of ['high', 'medium']) await glassEdgesAt(context, url, artifacts, level);
  } finally {
    const { page } = await openLabAt(context, url, 'auto');
    await page.close();
  }
}

async function glassEdgesAt(context, url, artifacts, level) {
  const { page } = await openLabAt(context, url, level);
  await page.waitForTimeout(300);
  const file = join(artifacts, `glass-edges-${level}.png`);
  await page.screenshot({ path: file });
  const png = readPng(file);
  // empty glass against the bench (the waste beaker) and against the back wall (the cylinder above its water)
  const cases = [
    ['waste', 0.05, 0.0425 + 0.0018],
    ['cylinder', 0.17, 0.0135 + 0.0015],
  ];
  for (const [id, h, rOut] of cases) {
    const w = await page.evaluate(([i, y]) => window.meniscus.worldPoint(i, y), [id, h]);
    const c = await page.evaluate(([x, y, z]) => window.meniscus.clientOf(x, y, z), [w.x, w.y - 0.9, w.z + 0.5]);
    const right = await page.evaluate(([x, y, z]) => window.meniscus.clientOf(x, y, z), [w.x + rOut, w.y - 0.9, w.z + 0.5]);
    const left = await page.evaluate(([x, y, z]) => window.meniscus.clientOf(x, y, z), [w.x - rOut, w.y - 0.9, w.z + 0.5]);
    const er = edgeContrast(png, Math.round(right.x), Math.round(c.y), 1);
    const el = edgeContrast(png, Math.round(left.x), Math.round(c.y), -1);
    console.log(`     ${level}: ${id} edge at ${Math.round(c.y)} px: background ${er.bg.map(Math.round)}, contrast left ${el.best.toFixed(0)} right ${er.best.toFixed(0)}`);
    assert(Math.min(er.best, el.best) > 30, `at ${level} the edges of ${id} stand out from the background (${el.best.toFixed(0)}, ${er.best.toFixed(0)})`);
  }
  await page.close();
}

/**
 * Each quality level at the same fixed camera (the desktop's starting view), saved as artifacts/quality-<level>.png (docs/img/ holds the committed copies),
 * The draw-call and triangle budgets (≤ 150 / 300 k at high, ≤ 60 / 100 k at low) are reported
 * by `npm run bench:browser`, not asserted here; this checks that each level
 * takes effect and that low draws less than high.
 */
export async function qualityLevelsTakeEffect({ context, url, artifacts }) {
  const seen = {};
  for (const level of ['low', 'medium', 'high']) {
    const { page } = await openLabAt(context, url, level);
    await page.waitForTimeout(1500); // the colours and (medium, high) the environment
    const q = await page.evaluate(() => window.meniscus.quality());
    await page.screenshot({ path: join(artifacts, `quality-${level}.png`) });
    q.liquidAt = await page.evaluate(() => [0.012, 0.022, 0.032].map((h) => window.meniscus.clientPoint('beaker-250', h)));
    seen[level] = q;
    await page.close();
  }
  // leave the preference as the other tests expect it
  const { page } = await openLabAt(context, url, 'auto');
  await page.close();
  console.log(`     ${Object.entries(seen).map(([l, q]) => `${l}: ${q.draw_calls} draws, ${q.triangles} triangles, IBL ${q.environment}`).join('; ')}`);
  for (const l of ['low', 'medium', 'high']) assert(seen[l].level === l && !seen[l].auto, `${l} is in effect when chosen (${JSON.stringify(seen[l])})`);
  assert(seen.low.draw_calls < seen.high.draw_calls && seen.low.triangles < seen.high.triangles, `low draws less than high (${seen.low.draw_calls} < ${seen.high.draw_calls}, ${seen.low.triangles} < ${seen.high.triangles})`);
  assert(seen.low.environment === false && seen.high.environment === true, 'the IBL is on at high and off at low');
  // at high the liquid refracts what is behind it (src/view/backdrop.ts): the same camera sees a
  // different picture through the copper sulfate than at medium, while the bench in front of the
  // glassware, drawn the same way at both levels, is unchanged
  assert(seen.high.refraction === true && seen.medium.refraction === false, `refraction on at high only (${seen.high.refraction}, ${seen.medium.refraction})`);
  const hi = readPng(join(artifacts, 'quality-high.png'));
  const med = readPng(join(artifacts, 'quality-medium.png'));
  const through = seen.high.liquidAt.map((p) => diff(hi.mean(Math.round(p.x), Math.round(p.y), 1), med.mean(Math.round(p.x), Math.round(p.y), 1)));
  const bench = diff(hi.mean(512, 470, 3), med.mean(512, 470, 3));
  console.log(`     through the liquid high vs medium: ${through.map((d) => d.toFixed(0)).join(', ')}; the bench in front: ${bench.toFixed(0)}`);
  assert(Math.max(...through) > 25, `the refracting liquid shows a different picture from the blended one (${through.map((d) => d.toFixed(0))})`);
  assert(bench < 8, `the bench itself looks the same at both levels (${bench.toFixed(0)})`);
}
