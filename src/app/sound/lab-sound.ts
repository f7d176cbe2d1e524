// The lab's sound: Web Audio synthesis, no samples. Pouring is filtered noise
// whose loudness follows the flow into the receiving glass and whose pitch rises as that
// glass fills (a real glass's air column shortens); a drop is a short falling blip; a glass
// set down on the bench clinks; a burette's stopcock ticks when it turns; stirring is a soft
// swish at the rod's pace; gas bubbling out of a liquid fizzes. The audio context is made only after a user gesture (a key or a
// pointer press), so it never starts on its own; it stays silent while sound is off in the
// preferences, and in automated tests (navigator.webdriver). Everything it follows comes
// from the lab's report and the model's state. What it plays, or would play with sound off,
// is also told to its captions (captions.ts).

import type { LabReport } from '../../lab/report';
import type { PreferencesStore } from '../preferences';
import { SoundCaptions } from './captions';
import { SoundEngine } from './sound-engine';

/** a flow into a glass this fast is a pour to caption, mL/s (drops are told on their own) */
const POUR_CAPTION_ML_S = 1;
/** gas bubbling out this fast fizzes, mL/s */
const FIZZ_CAPTION_ML_S = 0.05;
/** a spill this large since the last report is captioned, mL */
const SPILL_CAPTION_ML = 0.2;

/** a glass lifted above this is "in the air"; back below `DOWN_MM` it was set down, mm */
const LIFTED_MM = 8;
const DOWN_MM = 1.5;

export class LabSound {
  private engine: SoundEngine | null = null;
  private readonly lifted = new Map<string, boolean>();
  /** each glass's resting height (a test tube stands in its rack), mm */
  private readonly base = new Map<string, number>();
  private readonly volumes = new Map<string, number>();
  private time = -1;
  private spilled = -1;
  /** what is heard, for the captions: told whether or not sound is on */
  readonly captions = new SoundCaptions();
  /** sounds are never made under automation (the browser tests) */
  private readonly automated = typeof navigator !== 'undefined' && navigator.webdriver === true;

  constructor(private readonly prefs: PreferencesStore) {
    if (typeof window === 'undefined') return;
    const start = () => {
      if (this.engine || this.automated || !this.enabled) return;
      this.engine = SoundEngine.create();
      this.engine?.setVolume(this.prefs.get().volume);
    };
    window.addEventListener('pointerdown', start, { capture: true });
    window.addEventListener('keydown', start, { capture: true });
    prefs.subscribe((p) => {
      this.engine?.setVolume(p.sound ? p.volume : 0);
      if (!p.sound) this.engine?.silence();
    });
  }

  private get enabled(): boolean {
    return this.prefs.get().sound;
  }

  /** whether sound is being made (a gesture came, sound on, not under automation) */
  get active(): boolean {
    return this.engine !== null && this.enabled;
  }

  drop(): void {
    this.captions.heard('drop');
    if (this.active) this.engine?.drop();
  }

  /** a burette's stopcock was turned (by any input) */
  stopcock(): void {
    this.captions.heard('stopcock');
    if (this.active) this.engine?.tick();
  }


  /** From a new report: the pour's flow and fill, set-downs, stirring. */
  follow(r: LabReport): void {
    const dt = this.time < 0 ? 0 : r.time_s - this.time;
    this.time = r.time_s;
    let flow = 0;
    let fill = 0;
    let stir = 0;
    let fizz = 0;
    for (const [id, c] of Object.entries(r.containers)) {
      fizz += c.bubbles_mL_s ?? 0;
      const before = this.volumes.get(id) ?? c.volume_mL;
      this.volumes.set(id, c.volume_mL);
      const gain = dt > 0 ? (c.volume_mL - before) / dt : 0;
      if (gain > flow) {
        flow = gain;
        fill = c.capacity_mL > 0 ? c.volume_mL / c.capacity_mL : 0;
      }
      const base = Math.min(this.base.get(id) ?? c.position_mm[1], c.position_mm[1]);
      this.base.set(id, base);
      const y = c.position_mm[1] - base;
      const was = this.lifted.get(id) ?? false;
      if (y > LIFTED_MM) this.lifted.set(id, true);
      else if (was && y < DOWN_MM) {
        this.lifted.set(id, false);
        this.captions.heard('clink');
        if (this.active) this.engine?.clink(c.capacity_mL);
      }
      if (c.vortex.direction) stir = Math.max(stir, Math.abs(c.vortex.omega));
    }
    if (flow > POUR_CAPTION_ML_S) this.captions.heard('pour');
    if (stir > 0) this.captions.heard('stir');
    if (fizz > FIZZ_CAPTION_ML_S) this.captions.heard('fizz');
    const spilled = r.totals.spilled_mL;
    if (this.spilled >= 0 && spilled - this.spilled > SPILL_CAPTION_ML) this.captions.heard('spill');
    this.spilled = spilled;
    if (!this.active) return;
    this.engine?.pour(flow, fill);
    this.engine?.stir(stir);
    this.engine?.fizz(fizz, dt);
  }
}
