// What a completion check sees (issue 6): the lab report (the same object the CLI prints and
// the browser test hook returns) and a small event log kept beside it. The headless runner and
// the browser both build one with a LabTracker, so the same checks run in both.

/** The part of a container's report the checks read. Chemistry fields are those of issue 5. */
export interface ContainerObservation {
  volume_mL: number;
  mixedness?: number;
  pH?: number;
  species_mol_L?: Readonly<Record<string, number>>;
  solids_mg?: Readonly<Record<string, number>>;
  turbidity?: number;
  [extra: string]: unknown;
}

export interface LabReportLike {
  time_s: number;
  containers: Readonly<Record<string, ContainerObservation & { vortex?: { omega: number } }>>;
  totals: { spilled_mL: number; in_flight_mL?: number };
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
