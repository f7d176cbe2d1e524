// The funnel lives with its kind of apparatus (apparatus/funnel/funnel.ts); this path is kept for
// the view's, the input's and the tests' imports.

export * from './apparatus/funnel/funnel';
