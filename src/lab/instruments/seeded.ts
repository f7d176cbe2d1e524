// Seeded draws for an instrument's imperfections: FNV-1a of the instrument's id mixed
// with a seed, then the model's mulberry32 (src/liquid/math/rng.ts) — integer arithmetic only,
// so Node and every browser draw the same numbers. Returns n numbers in [0, 1).
import { Rng } from '../../liquid/math/rng';

export function seededUnit(id: string, seed: number, n: number): number[] {
  let h = 0x811c9dc5 ^ (seed | 0);
  for (let i = 0; i < id.length; i++) h = Math.imul(h ^ id.charCodeAt(i), 0x01000193);
  const rng = new Rng(h >>> 0);
  const out: number[] = [];
  for (let i = 0; i < n; i++) out.push(rng.next());
  return out;
}
