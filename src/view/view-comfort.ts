// The view's share of the learner's comfort preferences: how much of the model's
// wave displacement the surface meshes draw (reduced motion draws calmer waves; the model's
// heightfield is unchanged). The app sets it from the preferences store; SurfaceMesh reads it
// on each upload. View-only: nothing here reaches the model.

export const viewComfort = {
  /** the share of each surface cell's height drawn, 0..1 (1: as the model has it) */
  waveScale: 1,
};

/** the share reduced motion draws */
export const REDUCED_MOTION_WAVE_SCALE = 0.3;
