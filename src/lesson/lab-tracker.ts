// Keeps the event log the checks need beside the lab report: drops released,
// volume in and out of each container, seconds stirred, and writes the notebook's drops,
// volumes moved and pH readings. Feed it the same way headless and in the browser: `drop()`
// when a dropper releases a drop, `sample(report)` every so often (e.g. 4 times a second).

import type { Notebook } from './notebook';
import type { LabEvents, LabObservation, LabReportLike } from './observation';

export interface LabTrackerOptions {
  notebook?: Notebook;
  /** a container counts as stirred while its vortex turns faster than this, rad/s (default 0.5) */
  stirOmega?: number;
  /** volume changes below this are not logged as moved, mL (default 0.02) */
  moveEpsilon_mL?: number;
  /** a new pH reading once this much more has been added, mL (default 0.05) */
  pHStep_mL?: number;
}

export class LabTracker {
  // null-prototype tables keyed by container and dropper ids
  private readonly drops: Record<string, number> = Object.create(null);
  private readonly added: Record<string, number> = Object.create(null);
  private readonly removed: Record<string, number> = Object.create(null);
  private readonly stirred: Record<string, number> = Object.create(null);
  private readonly lastVolume = new Map<string, number>();
  private readonly lastLogged = new Map<string, number>();
  private readonly lastPHAt = new Map<string, number>();
  private lastTime: number | null = null;
  private readonly opts: Required<Omit<LabTrackerOptions, 'notebook'>> & { notebook?: Notebook };

  constructor(opts: LabTrackerOptions = {}) {
    this.opts = { stirOmega: 0.5, moveEpsilon_mL: 0.02, pHStep_mL: 0.05, ...opts };
  }

  get events(): LabEvents {
    return { drops: this.drops, added_mL: this.added, removed_mL: this.removed, stirred_s: this.stirred };
  }

  /** Forgets every event so far (the lesson starts again on a reset bench). */
  reset(): void {
    for (const t of [this.drops, this.added, this.removed, this.stirred]) for (const k of Object.keys(t)) delete t[k];
    this.lastVolume.clear();
    this.lastLogged.clear();
    this.lastPHAt.clear();
    this.lastTime = null;
  }

  drop(t_s: number, dropper: string, volume_mL: number): void {
    this.drops[dropper] = (this.drops[dropper] ?? 0) + 1;
    this.opts.notebook?.add({ t_s, kind: 'drop', dropper, volume_mL });
  }

  /** Reads volume changes and stirring since the last sample. */
  sample(report: LabReportLike): void {
    const t = report.time_s;
    const dt = this.lastTime === null ? 0 : Math.max(0, t - this.lastTime);
    this.lastTime = t;
    const nb = this.opts.notebook;
    for (const [id, c] of Object.entries(report.containers)) {
      const v = c.volume_mL;
      const prev = this.lastVolume.get(id);
      this.lastVolume.set(id, v);
      if (prev === undefined) {
        this.lastLogged.set(id, v);
        this.reading(id, c.pH, t, true);
        continue;
      }
      const dv = v - prev;
      if (dv > 0) this.added[id] = (this.added[id] ?? 0) + dv;
      else if (dv < 0) this.removed[id] = (this.removed[id] ?? 0) - dv;
      if ((c.vortex?.omega ?? 0) > this.opts.stirOmega) this.stirred[id] = (this.stirred[id] ?? 0) + dt;
      const logged = this.lastLogged.get(id) ?? v;
      if (nb && Math.abs(v - logged) >= this.opts.moveEpsilon_mL) {
        nb.add({ t_s: t, kind: 'moved', container: id, volume_mL: round(v - logged) });
        this.lastLogged.set(id, v);
      }
      this.reading(id, c.pH, t, false);
    }
  }

  private reading(id: string, pH: number | null | undefined, t: number, first: boolean): void {
    const nb = this.opts.notebook;
    if (!nb || typeof pH !== 'number' || !Number.isFinite(pH)) return;
    const added = this.added[id] ?? 0;
    const last = this.lastPHAt.get(id);
    if (!first && last !== undefined && added - last < this.opts.pHStep_mL) return;
    this.lastPHAt.set(id, added);
    nb.add({ t_s: t, kind: 'pH', container: id, pH: Math.round(pH * 1000) / 1000, added_mL: round(added) });
  }

  observe(report: LabReportLike): LabObservation {
    return { time_s: report.time_s, report, events: this.events };
  }
}

function round(x: number): number {
  return Math.round(x * 1000) / 1000;
}
