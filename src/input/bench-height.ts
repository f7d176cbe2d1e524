// The heights a VR rig can put the bench top at, above the learner's floor, m. The scene's own
// bench top stands at 0.9 m; the preferences store validates the learner's choice against this
// range and XRComfort clamps to it, so both read it here.

/** the bench top's height above the floor, m (the lab's own is 0.9) */
export const BENCH_HEIGHT = { min: 0.6, max: 1.2, default: 0.9 } as const;

/** What the VR comfort follows of the learner's preferences. */
export interface ComfortPrefs {
  seatedVR: boolean;
  benchHeight_m: number;
}

/** The preferences as the input layer sees them: the values now and each change (the app's store fits). */
export interface ComfortSource {
  get(): Readonly<ComfortPrefs>;
  subscribe(fn: (now: Readonly<ComfortPrefs>) => void): unknown;
}
