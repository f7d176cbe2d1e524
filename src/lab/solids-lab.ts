// The solids and the hot plates' stirrers live with their kinds of apparatus
// (apparatus/solids/solids.ts, apparatus/hotplate/stirrers.ts); this path is kept for the view's,
// the input's and the tests' imports.

export * from './apparatus/hotplate/stirrers';
export * from './apparatus/solids/solids';
