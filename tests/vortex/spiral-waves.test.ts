// Spiral waves (MODEL.md §4 part 1): the arms trail the way you stir, a rod bump winds into a
// spiral arc, the resampled field adds no volume, and the waves die away without stirring.
import { describe, expect, it } from 'vitest';
import { SpiralWaves } from '../../src/liquid/vortex/spiral-waves';
import { discMask } from '../colour/helpers';

const R = 0.035;
const A = 0.012;

/** the lab-frame angle of the m-armed pattern's crest on the ring at radius r */
function crestAngle(w: SpiralWaves, r: number, m: number): number {
  let re = 0;
  let im = 0;
  for (let j = 0; j < 360; j++) {
    const th = (j / 360) * 2 * Math.PI;
    const h = w.sample(r, th);
    re += h * Math.cos(m * th);
    im += h * Math.sin(m * th);
  }
  return Math.atan2(im, re) / m;
}

function wrapPi(a: number): number {
  return a - 2 * Math.PI * Math.round(a / (2 * Math.PI));
}

describe('spiral waves', () => {
  it('the arms trail: seen from above, outer crests lag behind the core in the stirring direction', () => {
    for (const sign of [1, -1]) {
      const w = new SpiralWaves({ radius: R });
      for (let i = 0; i < 4 * 90; i++) w.step(1 / 90, sign * 12, A);
      const core = crestAngle(w, 0.006, 3);
      const outer = crestAngle(w, 0.03, 3);
      // the lag is measured in the turning direction (+θ is counter-clockwise from above)
      const lag = wrapPi(3 * (outer - core)) / 3;
      expect(sign * lag).toBeLessThan(-0.1);
    }
  });

  it('the pattern turns with the stirring: ccw advances the crest angle, cw retreats it', () => {
    for (const sign of [1, -1]) {
      const w = new SpiralWaves({ radius: R });
      for (let i = 0; i < 3 * 90; i++) w.step(1 / 90, sign * 12, A);
      const a0 = crestAngle(w, 0.005, 3);
      for (let i = 0; i < 3; i++) w.step(1 / 90, sign * 12, A);
      const a1 = crestAngle(w, 0.005, 3);
      expect(sign * wrapPi(3 * (a1 - a0))).toBeGreaterThan(0);
    }
  });

  it('a rod bump across the core edge winds into an arc: the inner part runs ahead', () => {
    const w = new SpiralWaves({ radius: R, rings: 24, sectors: 128 });
    w.excite(0.012, 0, 0.002, 0.008);
    const Omega = 6;
    for (let i = 0; i < 45; i++) w.step(1 / 90, 2 * Omega, A);
    const peak = (r: number): number => {
      let best = -1;
      let at = 0;
      for (let j = 0; j < 720; j++) {
        const th = (j / 720) * 2 * Math.PI;
        const h = w.sample(r, th);
        if (h > best) {
          best = h;
          at = th;
        }
      }
      return at;
    };
    // 0.5 s at Ω = 6 rad/s: the core (r < a) turned 3 rad; at r = 2a, Ωa²/r² = Ω/4
    expect(wrapPi(peak(0.006) - 3)).toBeCloseTo(0, 1);
    expect(wrapPi(peak(0.02) - 3 * (A / 0.02) ** 2)).toBeCloseTo(0, 1);
  });

  it('resampled onto the surface grid it adds no volume, and it dies away once stirring stops', () => {
    const n = 40;
    const d = (2 * R) / n;
    const mask = discMask(n, d, R);
    const w = new SpiralWaves({ radius: R });
    for (let i = 0; i < 180; i++) w.step(1 / 90, 15, A);
    const out = new Float64Array(n * n);
    w.resampleOnto(mask, n, n, d, R, R, out);
    let s = 0;
    let c = 0;
    let amp = 0;
    for (let i = 0; i < n * n; i++) {
      if (!mask[i]) {
        expect(out[i]).toBe(0);
        continue;
      }
      s += out[i];
      amp = Math.max(amp, Math.abs(out[i]));
      c++;
    }
    expect(Math.abs(s / c)).toBeLessThan(1e-18);
    expect(amp).toBeGreaterThan(1e-5);
    for (let i = 0; i < 90 * 20; i++) w.step(1 / 90, 0, A);
    let left = 0;
    for (const h of w.heights) left = Math.max(left, Math.abs(h));
    expect(left).toBeLessThan(amp * 1e-3);
  });

  it('stays finite under absurd input', () => {
    const w = new SpiralWaves({ radius: R });
    w.step(1e9, 1e6, A);
    w.step(1 / 90, Number.NaN, Number.NaN);
    w.excite(Number.NaN, 0, 1, 0.01);
    w.excite(0.01, 0, 1e9, 0.01);
    for (const h of w.heights) expect(Number.isFinite(h)).toBe(true);
    expect(Number.isFinite(w.sample(Number.NaN, 1))).toBe(true);
  });
});
