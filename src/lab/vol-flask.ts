// The volumetric flask lives with its kind of apparatus (apparatus/vol-flask/vol-flask.ts); this path is kept for
// the view's, the input's and the tests' imports.

export * from './apparatus/vol-flask/vol-flask';
