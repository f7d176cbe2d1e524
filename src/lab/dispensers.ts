// The dispensers lives with its kind of apparatus (apparatus/dispensers/dispensers.ts); this path is kept for
// the view's, the input's and the tests' imports.

export * from './apparatus/dispensers/dispensers';
