// Index tables for a masked row-major grid (i = ix + nx·iz), shared by the colour lattices
// (MODEL.md §3) and the wave grid (§2): the list of active cells with their mirrored E/W/N/S
// neighbours (an inactive or out-of-range neighbour is the cell itself, so no flux crosses a
// wall), the faces between two active cells, and the nearest active cell of every cell (multi-
// source breadth-first search, 4-connected), and the active list cut into runs of cells away from
// the walls (whose neighbours are i ± 1, i ± nx) and cells at a wall, which the sub-steps of the
// lattices and the waves walk. Pure index arithmetic, no units. Writes into caller-provided
// arrays.

export interface TableCounts {
  active: number;
  xFaces: number;
  zFaces: number;
}

/** Fills active[], nbr[4·a + (E, W, N, S)], xFaces[] (left cells), zFaces[] (lower cells). */
export function buildNeighbourTables(
  mask: Uint8Array,
  nx: number,
  nz: number,
  active: Int32Array,
  nbr: Int32Array,
  xFaces: Int32Array,
  zFaces: Int32Array,
): TableCounts {
  let a = 0;
  let fx = 0;
  let fz = 0;
  for (let iz = 0; iz < nz; iz++) {
    for (let ix = 0; ix < nx; ix++) {
      const i = ix + nx * iz;
      if (!mask[i]) continue;
      active[a] = i;
      const e = ix + 1 < nx && mask[i + 1] ? i + 1 : i;
      const w = ix > 0 && mask[i - 1] ? i - 1 : i;
      const n = iz + 1 < nz && mask[i + nx] ? i + nx : i;
      const s = iz > 0 && mask[i - nx] ? i - nx : i;
      nbr[4 * a] = e;
      nbr[4 * a + 1] = w;
      nbr[4 * a + 2] = n;
      nbr[4 * a + 3] = s;
      if (e !== i) xFaces[fx++] = i;
      if (n !== i) zFaces[fz++] = i;
      a++;
    }
  }
  return { active: a, xFaces: fx, zFaces: fz };
}

/** nearest[i] = the closest active cell to i (itself when active; −1 everywhere when none).
 * Returns whether any cell is active. queue must hold nx·nz entries. */
export function nearestFrom(mask: ArrayLike<number>, nx: number, nz: number, nearest: Int32Array, queue: Int32Array): boolean {
  const n = nx * nz;
  let head = 0;
  let tail = 0;
  for (let i = 0; i < n; i++) {
    if (mask[i]) {
      nearest[i] = i;
      queue[tail++] = i;
    } else nearest[i] = -1;
  }
  if (tail === 0) return false;
  while (head < tail) {
    const i = queue[head++];
    const ix = i % nx;
    const src = nearest[i];
    if (ix + 1 < nx && nearest[i + 1] < 0) {
      nearest[i + 1] = src;
      queue[tail++] = i + 1;
    }
    if (ix > 0 && nearest[i - 1] < 0) {
      nearest[i - 1] = src;
      queue[tail++] = i - 1;
    }
    if (i + nx < n && nearest[i + nx] < 0) {
      nearest[i + nx] = src;
      queue[tail++] = i + nx;
    }
    if (i - nx >= 0 && nearest[i - nx] < 0) {
      nearest[i - nx] = src;
      queue[tail++] = i - nx;
    }
  }
  return true;
}


/**
 * Splits the active list (row-major, as buildNeighbourTables makes it) into segments, in the
 * same order: seg[3s], seg[3s + 1] = the range [a0, a1) of active indices, seg[3s + 2] = 1 when
 * those cells are consecutive in a row and every one has all four neighbours open (then its
 * neighbours are i ± 1 and i ± nx and a loop can index them directly), 0 for cells at a wall
 * (their neighbours come from nbr). seg must hold 3·(active count) entries. Returns the count.
 */
export function buildSegments(active: Int32Array, nbr: Int32Array, count: number, nx: number, seg: Int32Array): number {
  let n = 0;
  for (let a = 0; a < count; a++) {
    const i = active[a];
    const b = 4 * a;
    const inner = nbr[b] === i + 1 && nbr[b + 1] === i - 1 && nbr[b + 2] === i + nx && nbr[b + 3] === i - nx ? 1 : 0;
    const s = 3 * (n - 1);
    // extend the last segment when of the same kind and, for an inner run, the next cell in its row
    if (n > 0 && seg[s + 2] === inner && (inner === 0 || active[a - 1] === i - 1)) seg[s + 1] = a + 1;
    else {
      seg[3 * n] = a;
      seg[3 * n + 1] = a + 1;
      seg[3 * n + 2] = inner;
      n++;
    }
  }
  return n;
}
