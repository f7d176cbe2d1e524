// @vitest-environment happy-dom
// The lab's sound against a stand-in AudioContext: nothing is made before a user
// gesture, under automation (navigator.webdriver) or while sound is off; a pour is louder with more flow and higher as the receiving
// glass fills; a drop and a glass set down on the bench make short tones.

import { describe, expect, it } from 'vitest';
import { PreferencesStore } from '../../src/app/preferences';
import { LabSound } from '../../src/app/sound/lab-sound';
import type { LabReport } from '../../src/lab/report';

class Param {
  value = 0;
  setTargetAtTime(v: number) {
    this.value = v;
  }
  setValueAtTime(v: number) {
    this.value = v;
  }
  exponentialRampToValueAtTime() {}
}
class Node_ {
  gain = new Param();
  frequency = new Param();
  Q = new Param();
  type = '';
  buffer: unknown = null;
  loop = false;
  connect<T>(n: T): T {
    return n;
  }
  start() {}
  stop() {}
}
class FakeContext {
  static made: FakeContext[] = [];
  currentTime = 0;
  sampleRate = 8000;
  destination = new Node_();
  gains: Node_[] = [];
  filters: Node_[] = [];
  oscillators = 0;
  constructor() {
    FakeContext.made.push(this);
  }
  createGain() {
    const n = new Node_();
    this.gains.push(n);
    return n;
  }
  createBiquadFilter() {
    const n = new Node_();
    this.filters.push(n);
    return n;
  }
  createBufferSource() {
    return new Node_();
  }
  createOscillator() {
    this.oscillators++;
    return new Node_();
  }
  createBuffer(_c: number, n: number) {
    const d = new Float32Array(n);
    return { getChannelData: () => d };
  }
}
(globalThis as { AudioContext?: unknown }).AudioContext = FakeContext;

function rep(t: number, vol: number, y_mm = 0, capacity = 100): LabReport {
  return { time_s: t, containers: { b: { volume_mL: vol, capacity_mL: capacity, position_mm: [0, y_mm, 0], vortex: { direction: null, omega: 0, a_mm: 0, dip_mm: 0 } } }, totals: { spilled_mL: 0 } } as unknown as LabReport;
}

function store(sound: boolean) {
  const s = new PreferencesStore({ storage: null });
  s.set({ sound });
  return s;
}

describe('LabSound', () => {
  it('makes no audio under automation (as in the browser tests), before a gesture, or while sound is off', () => {
    FakeContext.made = [];
    expect(navigator.webdriver).toBe(true); // happy-dom, like Playwright, says it is automated
    const automated = new LabSound(store(true));
    window.dispatchEvent(new KeyboardEvent('keydown', { key: 'a' }));
    expect(FakeContext.made).toHaveLength(0);
    expect(automated.active).toBe(false);
    Object.defineProperty(navigator, 'webdriver', { value: false, configurable: true });
    const off = new LabSound(store(false));
    window.dispatchEvent(new KeyboardEvent('keydown', { key: 'a' }));
    off.drop();
    expect(FakeContext.made).toHaveLength(0);
    expect(off.active).toBe(false);
  });

  it('pours louder with more flow and higher as the glass fills; drops and set-downs make tones', () => {
    FakeContext.made = [];
    Object.defineProperty(navigator, 'webdriver', { value: false, configurable: true });
    const s = new LabSound(store(true));
    s.follow(rep(0, 20));
    expect(FakeContext.made).toHaveLength(0); // no gesture yet
    window.dispatchEvent(new PointerEvent('pointerdown'));
    const ctx = FakeContext.made.at(-1)!;
    expect(s.active).toBe(true);
    const pourGain = ctx.gains[1];
    const pourFilter = ctx.filters.find((f) => f.type === 'bandpass')!;
    s.follow(rep(0.25, 20));
    expect(pourGain.gain.value).toBe(0); // nothing flows
    s.follow(rep(0.5, 21)); // 4 mL/s into a fifth-full glass
    const slow = pourGain.gain.value;
    const low = pourFilter.frequency.value;
    s.follow(rep(0.75, 26)); // 20 mL/s
    expect(slow).toBeGreaterThan(0);
    expect(pourGain.gain.value).toBeGreaterThan(slow);
    s.follow(rep(1, 80)); // nearly full
    expect(pourFilter.frequency.value).toBeGreaterThan(low);
    const before = ctx.oscillators;
    s.drop();
    expect(ctx.oscillators).toBe(before + 1);
    s.follow(rep(1.25, 80, 60)); // lifted
    s.follow(rep(1.5, 80, 0)); // set down: a clink (two partials)
    expect(ctx.oscillators).toBe(before + 3);
  });
});
