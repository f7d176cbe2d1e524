// Descriptions of the bench from the lab's typed report: an object's label and
// state ("Beaker 250 mL, 150 mL, blue, pH 4.4"), the scene summary, and the ReportWatcher,
// which turns changes between reports into short responses for the live region — "poured
// 42 mL into Beaker 100 mL", "the solution turned pink", "a yellow precipitate forms",
// "pH 8.3" — one per change, not one per frame (a pour is said as it starts and when it ends). What is particular
// to a kind of apparatus (a stopcock, a solid, a funnel's seat) is said by its module in
// src/ui/apparatus/.

import { SOLIDS } from '../chem/index';
import type { LabContainerReport, LabReport } from '../lab/report';
import { colourWords } from './colour-names';
import { fmtVolume } from './volume-text';

// a solid body's state is the solids kind's description (src/ui/apparatus/solids.ts)
export { solidState } from './apparatus/solids';

export type Translate = (key: string, values?: Record<string, string | number>) => string;

export interface Response {
  text: string;
  /** a newer response with the same key replaces an unsaid one */
  key: string;
}

/** below this a glass counts as empty, mL */
const EMPTY_ML = 0.05;
/** a precipitate is there from this much solid, mg */
const SOLID_MG = 0.3;
/** a gain this large is a pour (drops are said on their own), mL */
const POUR_ML = 1;
/** a pour has ended after this long without a gain, lab s */
const POUR_END_S = 0.8;
/** a colour is said once it has held this long, lab s */
const COLOUR_HOLD_S = 0.5;
const PH_STEP = 0.5;

function totalSolids(c: LabContainerReport): number {
  let s = 0;
  for (const v of Object.values(c.solids_mg)) s += v;
  return s;
}

/** The colour of the main precipitate in words, or null. */
function solidColour(c: LabContainerReport, t: Translate): string | null {
  let best: string | null = null;
  let mg = 0;
  for (const [id, v] of Object.entries(c.solids_mg))
    if (v > mg) {
      mg = v;
      best = id;
    }
  const hex = best ? SOLIDS.find((s) => s.id === best)?.colour : undefined;
  return hex ? colourWords(hex, t, true) : null;
}

/** A glass's label and state: name, volume, colour, pH, precipitate. */
export function containerState(name: string, c: LabContainerReport, t: Translate): string {
  return [name, containerContents(c, t)].join(t('a11y.separator'));
}

/** gas bubbling out faster than this, mL/s, is described as fizzing */
const FIZZ_ML_S = 0.05;

/** What a glass holds: volume, colour, pH, precipitate, a fizz, a smell (and its tilt). */
export function containerContents(c: LabContainerReport, t: Translate): string {
  const parts: string[] = [];
  if (c.volume_mL < EMPTY_ML) parts.push(t('a11y.empty'));
  else {
    // graduated glassware is read off its scale (a burette counts down from 0 at the top)
    parts.push(c.reading_mL !== null ? t('a11y.reads', { reading: c.reading_mL.toFixed(2) }) : t('a11y.volume', { volume: fmtVolume(c.volume_mL) }), colourWords(c.color, t));
    if (c.pH !== null && Number.isFinite(c.pH)) parts.push(t('a11y.pH', { pH: c.pH.toFixed(1) }));
    // the temperature only where it differs from the room's by a degree or more
    const T = c.temperature_C;
    if (T !== null && T !== undefined && Math.abs(T - 25) >= 1) parts.push(t(T > 25 ? 'a11y.warm' : 'a11y.cold', { T: T.toFixed(1) }));
    const sc = totalSolids(c) >= SOLID_MG ? solidColour(c, t) : null;
    if (sc) parts.push(t('a11y.withPrecipitate', { colour: sc }));
    // gas bubbling out, and a smell over the glass (docs/kinetics.md)
    if ((c.bubbles_mL_s ?? 0) > FIZZ_ML_S) parts.push(t('a11y.fizzing'));
    if (c.smell?.includes('ammonia')) parts.push(t('a11y.smellAmmonia'));
  }
  if (c.tilt_deg > 20) parts.push(t('a11y.tiltedState', { deg: Math.round(c.tilt_deg) }));
  return parts.join(t('a11y.separator'));
}

interface Seen {
  volume: number;
  gainFrom: number | null;
  gainTo: number;
  gainAt: number;
  /** this gain has been said to be a pour (it passed POUR_ML) */
  pourSaid: boolean;
  colour: string;
  colourCandidate: string;
  colourSince: number;
  solid: boolean;
  pH: number | null;
}

export class ReportWatcher {
  private readonly seen = new Map<string, Seen>();
  private time = -1;
  private spilledSaid = 0;

  constructor(
    private readonly t: Translate,
    private readonly nameOf: (id: string) => string,
  ) {}

  /** Forgets what it has seen (after a reset); the next report is taken silently. */
  clear(): void {
    this.seen.clear();
    this.time = -1;
  }

  /** The responses to what changed since the previous report. */
  update(r: LabReport): Response[] {
    const t = this.t;
    const out: Response[] = [];
    const now = r.time_s;
    if (now < this.time) this.clear(); // the bench was reset or restored
    const first = this.time < 0;
    this.time = now;
    if (first) this.spilledSaid = r.totals.spilled_mL;
    for (const [id, c] of Object.entries(r.containers)) {
      const name = this.nameOf(id);
      const colour = c.volume_mL >= 0.5 ? colourWords(c.color, t) : '';
      const solid = c.volume_mL >= EMPTY_ML && totalSolids(c) >= SOLID_MG;
      const pH = c.volume_mL >= EMPTY_ML && c.pH !== null && Number.isFinite(c.pH) ? c.pH : null;
      const s = this.seen.get(id);
      if (!s) {
        this.seen.set(id, { volume: c.volume_mL, gainFrom: null, gainTo: c.volume_mL, gainAt: now, pourSaid: false, colour, colourCandidate: colour, colourSince: now, solid, pH });
        continue;
      }
      // a pour: gains one after another, said once they pass POUR_ML (drops never do) and when they stop
      if (c.volume_mL > s.volume + 0.01) {
        if (s.gainFrom === null) s.gainFrom = s.volume;
        s.gainTo = c.volume_mL;
        s.gainAt = now;
        if (!s.pourSaid && s.gainTo - s.gainFrom >= POUR_ML) {
          s.pourSaid = true;
          out.push({ key: `pour:${id}`, text: t('a11y.pouring', { name }) });
        }
      } else if (s.gainFrom !== null && now - s.gainAt >= POUR_END_S) {
        const gained = s.gainTo - s.gainFrom;
        if (gained >= POUR_ML) out.push({ key: `pour:${id}`, text: t('a11y.poured', { volume: fmtVolume(gained), name }) });
        s.gainFrom = null;
        s.pourSaid = false;
      }
      s.volume = c.volume_mL;
      // a colour change, once it has held
      if (colour !== s.colourCandidate) {
        s.colourCandidate = colour;
        s.colourSince = now;
      } else if (colour !== s.colour && now - s.colourSince >= COLOUR_HOLD_S) {
        if (colour && s.colour) out.push({ key: `colour:${id}`, text: t('a11y.turned', { name, colour }) });
        s.colour = colour;
      }
      if (solid && !s.solid) {
        const sc = solidColour(c, t) ?? '';
        const an = /^[aeiou]/i.test(sc) ? 'a11y.precipitateAn' : 'a11y.precipitate';
        out.push({ key: `solid:${id}`, text: t(an, { name, colour: sc }) });
      }
      s.solid = solid;
      if (pH !== null && (s.pH === null || Math.abs(pH - s.pH) >= PH_STEP)) {
        if (s.pH !== null) out.push({ key: `pH:${id}`, text: t('a11y.pHNow', { name, pH: pH.toFixed(1) }) });
        s.pH = pH;
      } else if (pH === null) s.pH = null;
    }
    const spilled = r.totals.spilled_mL - this.spilledSaid;
    if (spilled >= POUR_ML) {
      out.push({ key: 'spill', text: t('a11y.spilled', { volume: fmtVolume(spilled) }) });
      this.spilledSaid = r.totals.spilled_mL;
    }
    return out;
  }
}
