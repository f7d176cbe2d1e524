// The sounds' captions (src/app/sound/captions.ts, fed by LabSound.follow and the kinds'
// sounds): a sound is captioned from the report it is heard in until 1.5 s after the last, in
// a fixed order; the report's pour, stir, fizz, set-down and spill are heard with sound off too
// (a deaf learner turns sound off and still reads them).

import { describe, expect, it } from 'vitest';
import { SoundCaptions } from '../../src/app/sound/captions';
import { LabSound } from '../../src/app/sound/lab-sound';
import type { LabReport } from '../../src/lab/report';

/** the spec's hold: a caption stays 1.5 s after its sound */
const CAPTION_HOLD_MS = 1500;

type C = { volume_mL: number; position_mm: number[]; bubbles_mL_s?: number; omega?: number };
function rep(time_s: number, cs: Record<string, C>, spilled_mL = 0): LabReport {
  const containers = Object.fromEntries(
    Object.entries(cs).map(([id, c]) => [id, { capacity_mL: 250, bubbles_mL_s: 0, vortex: { direction: c.omega ? 'ccw' : null, omega: c.omega ?? 0 }, ...c }]),
  );
  return { time_s, containers, totals: { spilled_mL } } as unknown as LabReport;
}

describe('captions of sounds', () => {
  it('holds each sound for a moment after it was last heard, in a fixed order', () => {
    let now = 0;
    const c = new SoundCaptions(() => now);
    expect(c.current()).toEqual([]);
    c.heard('tap');
    c.heard('drop');
    expect(c.current()).toEqual(['drop', 'tap']);
    now = CAPTION_HOLD_MS - 1;
    c.heard('tap');
    now = CAPTION_HOLD_MS + 1;
    expect(c.current()).toEqual(['tap']);
    now = 2 * CAPTION_HOLD_MS;
    expect(c.current()).toEqual([]);
  });

  it('hears the report: a pour, stirring, fizzing, a glass set down and a spill, with sound off', () => {
    const prefs = { get: () => ({ sound: false, volume: 0.5 }), subscribe: () => () => undefined };
    const s = new LabSound(prefs as never);
    expect(s.active).toBe(false);
    s.follow(rep(0, { a: { volume_mL: 30, position_mm: [0, 0, 0] }, b: { volume_mL: 100, position_mm: [100, 0, 0] } }));
    expect(s.captions.current()).toEqual([]);
    // 5 mL in 0.25 s into a, b lifted 20 mm
    s.follow(rep(0.25, { a: { volume_mL: 35, position_mm: [0, 0, 0] }, b: { volume_mL: 95, position_mm: [100, 20, 0] } }));
    expect(s.captions.current()).toEqual(['pour']);
    // b set down again, a stirred and fizzing, 1 mL spilled
    s.follow(rep(0.5, { a: { volume_mL: 35, position_mm: [0, 0, 0], bubbles_mL_s: 0.4, omega: 6 }, b: { volume_mL: 95, position_mm: [100, 0, 0] } }, 1));
    expect(s.captions.current()).toEqual(['pour', 'fizz', 'stir', 'clink', 'spill']);
    // a drop that fell, a stopcock turned: told by their own calls
    s.drop();
    s.stopcock();
    expect(s.captions.current()).toEqual(expect.arrayContaining(['drop', 'stopcock']));
  });
});
