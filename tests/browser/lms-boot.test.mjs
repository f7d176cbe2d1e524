// The LMS layer is loaded only when an LMS launched the page: the plain lab — also a
// lesson without an LMS — never downloads its code; a page asked for SCORM with no LMS around
// it, or given a broken cmi5 launch, says so in the page and the lab keeps working.
import { assert, report } from './harness.mjs';

export async function plainLabDownloadsNoLmsCode({ context, url }) {
  const page = await context.newPage();
  const scripts = [];
  page.on('request', (r) => {
    if (r.resourceType() === 'script') scripts.push(new URL(r.url()).pathname);
  });
  for (const q of ['?autosave=off', '?lesson=precipitation&lang=en&autosave=off']) {
    await page.goto(url + q);
    await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
    await page.evaluate(() => window.meniscus.ready);
  }
  console.log(`     scripts loaded: ${[...new Set(scripts)].join(', ')}`);
  assert(scripts.length > 0, 'the scripts were seen');
  assert(!scripts.some((s) => /\/assets\/lms-/.test(s)), 'no LMS chunk was downloaded');
  await page.close();
}

export async function lmsLaunchWithoutAnLmsSaysSoAndTheLabRuns({ context, url }) {
  for (const [q, expect] of [
    ['?lesson=precipitation&lms=scorm12&lang=en', 'SCORM 1.2 API'],
    ['?lesson=precipitation&lang=en&endpoint=https%3A%2F%2Flrs.example%2F&fetch=https%3A%2F%2Flms.example%2Ff&registration=not-a-uuid&actor=%7B%7D&activityId=x', 'actor'],
  ]) {
    const page = await context.newPage();
    const scripts = [];
    page.on('request', (r) => r.resourceType() === 'script' && scripts.push(new URL(r.url()).pathname));
    await page.goto(`${url}${q}&autosave=off`);
    await page.waitForFunction(() => window.meniscus !== undefined, null, { timeout: 30_000 });
    await page.evaluate(() => window.meniscus.ready);
    assert(scripts.some((s) => /\/assets\/lms-/.test(s)), `an LMS launch loads the LMS chunk (${scripts.join(', ')})`);
    const notices = await page.locator('.notice').allTextContents();
    assert(notices.some((n) => n.includes('launch link is not valid') && n.includes(expect)), `the learner is told (${notices.join(' / ')})`);
    const t0 = (await report(page)).time_s;
    await page.waitForTimeout(600);
    assert((await report(page)).time_s > t0, 'the lab keeps running');
    assert((await page.evaluate(() => window.meniscus.lesson()))?.lessonId === 'precipitation', 'the lesson is there');
    await page.close();
  }
}
