// What a completion check sees: the lab report (the same object the CLI prints and
// the browser test hook returns) and a small event log kept beside it. The headless runner and
// the browser both build one with a LabTracker, so the same checks run in both.

import type { LabContainerReport, LabReport } from '../lab/report';

/**
 * The part of a container's report the checks read: fields of the lab's typed report
 * (src/lab/report.ts), picked by name, so renaming a report field breaks the build here.
 * Chemistry fields are optional so a check can be tried on a hand-made report.
 */
export type ContainerObservation = Pick<LabContainerReport, 'volume_mL'> &
  Partial<Pick<LabContainerReport, 'mixedness' | 'pH' | 'species_mol_L' | 'solids_mg' | 'turbidity' | 'reading_mL' | 'gas_released_mol' | 'temperature_C' | 'stands_in'>> & { vortex?: Pick<LabContainerReport['vortex'], 'omega'> };

/** The part of the lab's report (LabReport) the tracker and the checks read. */
export interface LabReportLike {
  time_s: LabReport['time_s'];
  containers: Readonly<Record<string, ContainerObservation>>;
  totals: Pick<LabReport['totals'], 'spilled_mL'> & Partial<Pick<LabReport['totals'], 'in_flight_mL'>>;
  /** the instruments; absent in observations made without them */
  instruments?: {
    ph_meters: Readonly<Record<string, Pick<LabReport['instruments']['ph_meters'][string], 'pH' | 'calibrated' | 'last_in'>>>;
    /** the probe thermometers: their glass and reading */
    thermometers?: Readonly<Record<string, LabReport['instruments']['thermometers'][string]>>;
    /** the pads of pH strips: the last strip's glass, its chart pH, strips used */
    ph_strips?: Readonly<Record<string, Pick<LabReport['instruments']['ph_strips'][string], 'in' | 'chart_pH' | 'used'>>>;
  };
}

/** Cumulative since the lesson started. */
export interface LabEvents {
  /** drops released, per dropper */
  drops: Readonly<Record<string, number>>;
  /** volume that flowed in, per container, mL */
  added_mL: Readonly<Record<string, number>>;
  /** volume that flowed out, per container, mL */
  removed_mL: Readonly<Record<string, number>>;
  /** seconds stirred, per container */
  stirred_s: Readonly<Record<string, number>>;
}

export interface LabObservation {
  time_s: number;
  report: LabReportLike;
  events: LabEvents;
}
