// The browser's own logs replay headless bit for bit: two action logs recorded by the built app in
// headless Chromium under `npm run fuzz -- --minutes 10 --seed 20261225` (the desktop phase, with
// drops, the tap, the hot plate, a probe and a strip, and the emulated-headset phase), with every
// read the page made — the HUD's reports, access, colour reads — at times no log holds. The
// headless replay must give the browser's totals and step count exactly. When the liquid model's
// version is raised (src/liquid/version.ts) these logs are of the old physics: record them again
// with the same command and copy artifacts/fuzz-20261225-*.json here.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseActionLog, replay } from '../../src/lab/replay';

function load(mode: 'desktop' | 'xr') {
  return parseActionLog(readFileSync(new URL(`../fixtures/action-logs/browser-fuzz-20261225-${mode}.json`, import.meta.url), 'utf8'));
}

describe('a browser-recorded fuzz log', () => {
  for (const mode of ['desktop', 'xr'] as const) {
    it(`${mode}: replays headless to the browser's totals and steps bit for bit`, () => {
      const log = load(mode);
      const ops = new Set(log.frames.flatMap((f) => f.slice(1).map((op) => (op as number[])[0])));
      // the desktop phase worked the chemistry and the heat: drops, the hot plate, a probe
      if (mode === 'desktop') for (const op of [3, 9, 14]) expect(ops.has(op)).toBe(true);
      const r = replay(log);
      expect(r.violation).toBeNull();
      expect(r.compared).toBe(true);
      expect(r.mismatches).toEqual([]);
      expect(r.bitIdentical).toBe(true);
      expect(r.steps).toBe(log.steps);
    }, 180_000);
  }
});
