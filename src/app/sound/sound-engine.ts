// Web Audio synthesis for the lab's sounds: a looping noise buffer through a
// band-pass filter for pouring (gain from flow, centre frequency from the glass's fill) and
// a low-pass for stirring, a high-pass crackle for a fizz (gas bubbling: gain from the
// gas's flow, with random pops of bursting bubbles); short oscillator envelopes for a drop, a
// glass clink and the stopcock's tick. No
// samples, no network; made only from a user gesture (LabSound).

const POUR_FULL_ML_S = 30;
/** gas bubbling at this many mL/s or more fizzes at full loudness */
const FIZZ_FULL_ML_S = 10;

export class SoundEngine {
  private readonly master: GainNode;
  private readonly pourGain: GainNode;
  private readonly pourFilter: BiquadFilterNode;
  private readonly stirGain: GainNode;
  private readonly fizzGain: GainNode;
  private popSeed = 987654321;

  private constructor(private readonly ctx: AudioContext) {
    this.master = ctx.createGain();
    this.master.connect(ctx.destination);
    const noise = ctx.createBuffer(1, ctx.sampleRate, ctx.sampleRate);
    const data = noise.getChannelData(0);
    let seed = 12345;
    for (let i = 0; i < data.length; i++) {
      seed = (seed * 1103515245 + 12345) & 0x7fffffff;
      data[i] = (seed / 0x7fffffff) * 2 - 1;
    }
    const source = (): AudioBufferSourceNode => {
      const s = ctx.createBufferSource();
      s.buffer = noise;
      s.loop = true;
      s.start();
      return s;
    };
    this.pourFilter = ctx.createBiquadFilter();
    this.pourFilter.type = 'bandpass';
    this.pourFilter.Q.value = 3;
    this.pourGain = ctx.createGain();
    this.pourGain.gain.value = 0;
    source().connect(this.pourFilter).connect(this.pourGain).connect(this.master);
    const stirFilter = ctx.createBiquadFilter();
    stirFilter.type = 'lowpass';
    stirFilter.frequency.value = 700;
    this.stirGain = ctx.createGain();
    this.stirGain.gain.value = 0;
    source().connect(stirFilter).connect(this.stirGain).connect(this.master);
    const fizzFilter = ctx.createBiquadFilter();
    fizzFilter.type = 'highpass';
    fizzFilter.frequency.value = 3500;
    this.fizzGain = ctx.createGain();
    this.fizzGain.gain.value = 0;
    source().connect(fizzFilter).connect(this.fizzGain).connect(this.master);
  }

  /** A running engine, or null where Web Audio is missing or refused. */
  static create(): SoundEngine | null {
    try {
      const Ctx = globalThis.AudioContext;
      if (typeof Ctx !== 'function') return null;
      return new SoundEngine(new Ctx());
    } catch {
      return null;
    }
  }

  setVolume(v: number): void {
    this.master.gain.setTargetAtTime(Math.max(0, Math.min(1, v)), this.ctx.currentTime, 0.05);
  }

  silence(): void {
    this.pour(0, 0);
    this.stir(0);
    this.fizz(0, 0);
  }

  /** gas bubbling out of the liquids, mL/s, over `dt` s since the last call: a hiss and the pops of bursting bubbles */
  fizz(mL_s: number, dt: number): void {
    const level = Math.min(1, Math.max(0, mL_s) / FIZZ_FULL_ML_S);
    this.fizzGain.gain.setTargetAtTime(level > 0.005 ? 0.03 + 0.12 * level : 0, this.ctx.currentTime, 0.1);
    // pops: about 30 per second at full fizz
    const pops = 30 * level * Math.max(0, Math.min(dt, 0.2));
    this.popSeed = (Math.imul(this.popSeed, 1103515245) + 12345) | 0;
    if (((this.popSeed >>> 8) & 0xffff) / 0x10000 < pops) {
      const f = 2500 + 3000 * (((this.popSeed >>> 4) & 0xff) / 0xff);
      this.blip(f, f * 0.7, 0.02, 0.05 + 0.1 * level);
    }
  }

  /** flow into the receiving glass, mL/s; its fill 0–1 (higher pitch as it fills) */
  pour(flow_mL_s: number, fill: number): void {
    const now = this.ctx.currentTime;
    const level = Math.min(1, Math.max(0, flow_mL_s) / POUR_FULL_ML_S);
    this.pourGain.gain.setTargetAtTime(level > 0.01 ? 0.15 + 0.35 * level : 0, now, 0.08);
    this.pourFilter.frequency.setTargetAtTime(300 + 1500 * Math.min(1, Math.max(0, fill)), now, 0.1);
  }

  /** the stirring's angular speed, rad/s */
  stir(omega: number): void {
    const level = Math.min(1, omega / 20);
    this.stirGain.gain.setTargetAtTime(level > 0.02 ? 0.05 + 0.15 * level : 0, this.ctx.currentTime, 0.1);
  }

  drop(): void {
    this.blip(1400, 500, 0.12, 0.25);
  }

  /** a burette's stopcock turned: a short low tick */
  tick(): void {
    this.blip(520, 380, 0.05, 0.12);
  }

  /** a glass set down: a bigger glass rings lower */
  clink(capacity_mL: number): void {
    const f = 2600 * Math.sqrt(100 / Math.max(10, capacity_mL));
    this.blip(f, f * 0.98, 0.25, 0.2);
    this.blip(f * 2.7, f * 2.7, 0.12, 0.08);
  }

  private blip(from: number, to: number, seconds: number, gain: number): void {
    const now = this.ctx.currentTime;
    const o = this.ctx.createOscillator();
    const g = this.ctx.createGain();
    o.frequency.setValueAtTime(from, now);
    o.frequency.exponentialRampToValueAtTime(Math.max(20, to), now + seconds);
    g.gain.setValueAtTime(gain, now);
    g.gain.exponentialRampToValueAtTime(0.001, now + seconds);
    o.connect(g).connect(this.master);
    o.start(now);
    o.stop(now + seconds + 0.02);
  }
}
