// The pH meter and its glass electrode (docs/model.md "Instruments"). The probe's tip
// sits at a local offset and height in one glass; the electrode's pH follows the pH of the
// local mixture there (local-mixture.ts) as a first-order lag, dpH_e/dt = (pH_local − pH_e)/τ,
// τ = 2 s (a combination electrode's t90 of about 5 s). An electrode is never perfect: the
// meter reads raw = 7 + s·(pH_e − 7) + δ, with an offset δ (±0.15…0.6 pH) and a slope s
// (0.90…0.99 of Nernstian) drawn from a seed, so an uncalibrated meter is off. A two-point
// calibration in buffers (e.g. 4.01 and 6.86) records (raw, buffer) pairs: with one point the
// meter corrects the offset, with two the line through both (offset and slope). The tip out
// of the liquid keeps its last pH (the electrode is wet). Units: pH, s, m.

import * as pm from '../../liquid/math/portable';
import { seededUnit } from './seeded';

/** the electrode's time constant, s */
export const PH_ELECTRODE_TAU_S = 2;
/** how often the local pH at the tip is re-solved, steps (the lag runs every step) */
export const PH_SAMPLE_STEPS = 6;
/** two calibration buffers closer than this (in raw pH) give no slope: the second is refused */
export const MIN_CALIBRATION_SPAN = 1;

export interface CalibrationPoint {
  /** what the electrode read, pH */
  raw: number;
  /** the buffer's pH */
  buffer: number;
}

export class PhMeter {
  /** the glass the probe is in, or null (in its holder) */
  in: string | null = null;
  /** the glass the probe was in last (now or before it went back to its holder), or null */
  lastIn: string | null = null;
  /** the tip's offset from the glass's axis along the interior plane, m */
  x = 0;
  /** the tip's height above the glass's inside bottom, m */
  h = 0;
  /** the electrode's own pH (the lagged local pH) */
  electrode = 7;
  /** the local pH at the tip at the last sample (kept when the probe is taken out), or null (none yet, or no liquid there) */
  local: number | null = null;
  /** calibration points, at most two, oldest first */
  points: CalibrationPoint[] = [];
  /** the electrode's offset δ and slope s (from the seed) */
  readonly offset: number;
  readonly slope: number;
  /** steps until the next local sample */
  sampleIn = 0;
  private readonly k: number;

  constructor(
    readonly id: string,
    seed: number,
    dt: number,
  ) {
    const u = seededUnit(id, seed, 2);
    const sign = u[0] < 0.5 ? -1 : 1;
    this.offset = sign * (0.15 + 0.45 * (2 * Math.abs(u[0] - 0.5)));
    this.slope = 0.9 + 0.09 * u[1];
    this.k = 1 - pm.exp(-dt / PH_ELECTRODE_TAU_S);
  }

  /** The uncorrected reading of the electrode, pH. */
  get raw(): number {
    return 7 + this.slope * (this.electrode - 7) + this.offset;
  }

  /** What the display shows (pH, unrounded): the raw reading through the calibration. */
  get reading(): number {
    const r = this.raw;
    const p = this.points;
    if (p.length === 0) return r;
    if (p.length === 1) return r + (p[0].buffer - p[0].raw);
    return p[0].buffer + ((r - p[0].raw) * (p[1].buffer - p[0].buffer)) / (p[1].raw - p[0].raw);
  }

  /** One step: the electrode moves toward the local pH (when the tip is in liquid). */
  advance(): void {
    if (this.in !== null && this.local !== null) this.electrode += (this.local - this.electrode) * this.k;
  }

  /**
   * Calibrates against a buffer of pH `buffer` at the electrode's present reading; a third
   * buffer starts a fresh calibration. Returns false (and changes nothing) for a second buffer
   * whose raw reading is within MIN_CALIBRATION_SPAN of the first.
   */
  calibrate(buffer: number): boolean {
    const pt = { raw: this.raw, buffer };
    if (this.points.length === 1 && Math.abs(pt.raw - this.points[0].raw) < MIN_CALIBRATION_SPAN) return false;
    if (this.points.length >= 2) this.points = [];
    this.points.push(pt);
    return true;
  }
}
