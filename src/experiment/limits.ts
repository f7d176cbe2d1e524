// Limits that keep a hostile or mistaken experiment file cheap to reject (issue 7, bad input).
// The cheap structural ones are checked by guard.ts before zod sees the data; the rest are
// in the schema. All of them are documented in docs/experiment-format.md.

export const LIMITS = {
  /** the largest file accepted, in UTF-16 code units (about bytes for ASCII JSON) */
  maxTextLength: 2 * 1024 * 1024,
  /** the deepest nesting of arrays and objects (a valid file needs 6) */
  maxDepth: 32,
  /** the longest string anywhere in the file */
  maxStringLength: 1000,
  /** the most entries in any one array (keyframes are the longest legitimate arrays) */
  maxArrayLength: 10_000,
  /** the most keys in any one object */
  maxObjectKeys: 64,
  /** the most values in the whole file */
  maxNodes: 400_000,
  maxContainers: 32,
  maxDroppers: 32,
  maxRods: 8,
  maxActions: 2000,
  maxKeyframes: 10_000,
  maxMixParts: 16,
  maxDrops: 1000,
  /** the longest experiment, s */
  maxTime_s: 3600,
  /** how far from the origin any position may be, mm */
  maxCoord_mm: 5000,
  maxIdLength: 64,
} as const;

/** Keys that could pollute an object's prototype if the data were ever merged into one. */
export const FORBIDDEN_KEYS: ReadonlySet<string> = new Set(['__proto__', 'constructor', 'prototype']);
