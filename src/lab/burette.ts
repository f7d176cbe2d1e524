// The burette lives with its kind of apparatus (apparatus/burette/burette.ts); this path is kept for
// the view's, the input's and the tests' imports.

export * from './apparatus/burette/burette';
