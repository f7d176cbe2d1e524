// Seeded draws for an instrument's imperfections: FNV-1a of the instrument's id mixed
// with a seed, then mulberry32 — integer arithmetic only, so Node and every browser draw the same
// numbers. Returns n numbers in [0, 1).

export function seededUnit(id: string, seed: number, n: number): number[] {
  let h = 0x811c9dc5 ^ (seed | 0);
  for (let i = 0; i < id.length; i++) h = Math.imul(h ^ id.charCodeAt(i), 0x01000193);
  const out: number[] = [];
  let a = h >>> 0;
  for (let i = 0; i < n; i++) {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    out.push(((t ^ (t >>> 14)) >>> 0) / 4294967296);
  }
  return out;
}
