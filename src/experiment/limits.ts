// Limits that keep a hostile or mistaken experiment file cheap to reject (bad input).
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

/** Object ids: letters, digits, '_', '-', '.' (at most maxIdLength). */
export const ID_PATTERN = /^[A-Za-z0-9_.-]+$/;
/** Stockroom, species and solid ids: also '(', ')', '+' (e.g. "Pb(NO3)2", "Cu(NH3)4+2"). */
export const CHEM_ID_PATTERN = /^[A-Za-z0-9()+_.-]+$/;

/** The smallest inner radius of any glass, mm: a capillary tube. Below it the surface grid's
 * cells would be so small that the waves need unbounded sub-steps. */
export const MIN_GLASS_RADIUS_MM = 2;
/** The lowest inner height of a glass (or an Erlenmeyer's cone), mm. */
export const MIN_GLASS_HEIGHT_MM = 5;

/**
 * Names every JavaScript object inherits (Object.prototype's own property names, and
 * `prototype`): refused as ids, so that no id can read or replace a prototype in a keyed
 * table. The tables in src are Maps or null-prototype objects as well.
 */
export const RESERVED_IDS: ReadonlySet<string> = new Set([
  '__proto__', 'constructor', 'prototype', 'hasOwnProperty', 'isPrototypeOf', 'propertyIsEnumerable',
  'toString', 'toLocaleString', 'valueOf', '__defineGetter__', '__defineSetter__', '__lookupGetter__',
  '__lookupSetter__',
]);

/** Keys that could pollute an object's prototype if the data were ever merged into one. */
export const FORBIDDEN_KEYS: ReadonlySet<string> = new Set(['__proto__', 'constructor', 'prototype']);
