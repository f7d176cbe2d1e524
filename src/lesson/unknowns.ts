// Hidden unknowns: the teacher fixes a range, each learner draws a value from a
// seed (e.g. the LMS registration or the learner's id). The draw is a pure function of
// (seed, lesson id, unknown id), so it is reproducible, and different seeds give different
// values. PRNG: mulberry32 seeded with a 32-bit FNV-1a hash.

import { Rng } from '../liquid/math/rng';
import type { UnknownData } from './schema';

/** 32-bit FNV-1a of a string's UTF-16 code units. */
export function hash32(s: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) {
    h ^= s.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

/** mulberry32: a small, fast, well-mixed 32-bit PRNG; returns [0, 1). */
export function mulberry32(seed: number): () => number {
  const rng = new Rng(seed);
  return () => rng.next();
}

/** One learner's value of one unknown: uniform in [min, max], rounded to its decimals. */
export function drawUnknown(u: UnknownData, seed: string, lessonId: string): number {
  const rand = mulberry32(hash32(`${seed}\u0000${lessonId}\u0000${u.id}`));
  rand();
  const x = u.min + rand() * (u.max - u.min);
  const f = 10 ** (u.decimals ?? 3);
  return Math.min(u.max, Math.max(u.min, Math.round(x * f) / f));
}

export function drawUnknowns(unknowns: readonly UnknownData[], seed: string, lessonId: string): Record<string, number> {
  // null prototype: no id reads or replaces an inherited property
  const out: Record<string, number> = Object.create(null);
  for (const u of unknowns) out[u.id] = drawUnknown(u, seed, lessonId);
  return out;
}
