/**
 * Dense linear solve A x = b by Gaussian elimination with partial pivoting, in place,
 * on preallocated row-major Float64Arrays (n ≤ stride). No allocation per call.
 * Returns false when a pivot falls below `pivotTol` (rows should be scaled to O(1)).
 */
export function solveInPlace(A: Float64Array, b: Float64Array, n: number, stride: number, pivotTol = 1e-300): boolean {
  for (let k = 0; k < n; k++) {
    let p = k;
    let best = Math.abs(A[k * stride + k]);
    for (let i = k + 1; i < n; i++) {
      const v = Math.abs(A[i * stride + k]);
      if (v > best) {
        best = v;
        p = i;
      }
    }
    if (!(best > pivotTol)) return false;
    if (p !== k) {
      for (let j = k; j < n; j++) {
        const t = A[k * stride + j];
        A[k * stride + j] = A[p * stride + j];
        A[p * stride + j] = t;
      }
      const t = b[k];
      b[k] = b[p];
      b[p] = t;
    }
    const inv = 1 / A[k * stride + k];
    for (let i = k + 1; i < n; i++) {
      const f = A[i * stride + k] * inv;
      if (f === 0) continue;
      for (let j = k + 1; j < n; j++) A[i * stride + j] -= f * A[k * stride + j];
      b[i] -= f * b[k];
    }
  }
  for (let i = n - 1; i >= 0; i--) {
    let s = b[i];
    for (let j = i + 1; j < n; j++) s -= A[i * stride + j] * b[j];
    b[i] = s / A[i * stride + i];
    if (!Number.isFinite(b[i])) return false;
  }
  return true;
}
