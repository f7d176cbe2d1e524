// The burette's stopcock by touch (src/input/stopcock-control.ts): one finger on the
// handle dragged up opens it (200 px from closed to fully open, so 60 px is 0.3), dragged down
// closes it, and the finger on the handle neither picks up the burette nor orbits the camera;
// the burette runs into the flask while it is open. CDP touch events → pointer events.
import { assert, openLab, report, waitReport } from './harness.mjs';

async function stepBack(page) {
  await page.mouse.move(200, 600);
  for (let i = 0; i < 12; i++) await page.mouse.wheel(0, 100);
  await page.waitForTimeout(300);
}

export async function touchDragTurnsTheStopcock({ context, url }) {
  const { page, errors } = await openLab(context, url, '?lesson=acid-base-titration&lang=en');
  await stepBack(page);
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
  const r0 = await report(page);
  const b = r0.containers.burette;
  const [x, y, z] = b.position_mm.map((v) => v / 1000);
  // the handle: 19 mm right of the axis, 15 mm below the cavity (as the mouse test finds it)
  const h = await page.evaluate(([x, y, z]) => window.meniscus.clientOf(x, y, z), [x + 0.019, y + 0.00125 - 0.015, z]);
  const open = async () => (await page.evaluate(() => window.meniscus.tools())).stopcocks.burette.open;
  await touch('touchStart', [[h.x, h.y]]);
  for (let i = 1; i <= 6; i++) {
    await touch('touchMove', [[h.x, h.y - i * 10]]);
    await page.waitForTimeout(40);
  }
  await touch('touchEnd', []);
  const opened = await open();
  console.log(`     a 60 px drag up: open ${opened.toFixed(3)}, held ${await page.evaluate(() => window.meniscus.held())}`);
  assert(Math.abs(opened - 0.3) < 0.02, `60 px up opens it to 0.3 (${opened})`);
  assert((await page.evaluate(() => window.meniscus.held())) === null, 'the finger on the handle does not pick up the burette');
  const r1 = await waitReport(page, (r) => r.containers.burette.reading_mL > r0.containers.burette.reading_mL + 0.5, 20_000);
  assert(r1.containers.burette.reading_mL > r0.containers.burette.reading_mL + 0.5 && r1.containers.flask.volume_mL > r0.containers.flask.volume_mL, 'it runs into the flask');
  // a drag down closes it
  await touch('touchStart', [[h.x, h.y]]);
  for (let i = 1; i <= 8; i++) {
    await touch('touchMove', [[h.x, h.y + i * 10]]);
    await page.waitForTimeout(40);
  }
  await touch('touchEnd', []);
  assert((await open()) === 0, 'a drag down closes it');
  assert(errors.length === 0, `no console errors (${errors.join(' | ')})`);
}
