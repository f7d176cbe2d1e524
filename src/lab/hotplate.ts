// The hot plates' heaters lives with its kind of apparatus (apparatus/hotplate/hotplate.ts); this path is kept for
// the view's, the input's and the tests' imports.

export * from './apparatus/hotplate/hotplate';
