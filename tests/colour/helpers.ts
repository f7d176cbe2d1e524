// Shared test fixtures: disc masks on a square grid centred on the axis.

/** a disc of radius R (m) on an n×n grid of cell d (m) centred on the axis; cell centres at (i + ½)d */
export function discMask(n: number, d: number, R: number): Uint8Array {
  const m = new Uint8Array(n * n);
  const c = (n * d) / 2;
  for (let iz = 0; iz < n; iz++) {
    for (let ix = 0; ix < n; ix++) {
      const x = (ix + 0.5) * d - c;
      const z = (iz + 0.5) * d - c;
      m[ix + n * iz] = x * x + z * z <= R * R ? 1 : 0;
    }
  }
  return m;
}

export function relErr(a: number, b: number): number {
  return Math.abs(a - b) / Math.max(Math.abs(b), 1e-300);
}
