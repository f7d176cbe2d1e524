// The volumetric pipette lives with its kind of apparatus (apparatus/pipette/pipette.ts); this path is kept for
// the view's, the input's and the tests' imports.

export * from './apparatus/pipette/pipette';
